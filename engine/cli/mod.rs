//! Command-line interface. Errors are reported once, here, with what failed and where; a
//! command's result goes to stdout (one JSON document with `--json`), everything else to
//! stderr.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result, anyhow};
use clap::{Args, Parser, Subcommand};

use crate::episode::{EpisodeOptions, EpisodeOutcome, RunError, run_episode};

mod flags;
mod import_cmd;
mod output;
mod prompt_cmd;
mod run_cmd;

use flags::{EndpointFlags, EpisodeFlags, LlmRateFlags};
pub use prompt_cmd::{PromptArgs, PromptError, resolve_run, run_prompt};

#[derive(Parser)]
#[command(
    name = "harnessvln",
    version,
    about = "Agent Harness runtime for training-free embodied navigation"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

// Parsed once per process; boxing the large variant buys nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Subcommand)]
enum Command {
    /// Run one episode from a scenario file and write its run folder.
    Run(RunArgs),
    /// Check the embedded Python: interpreter, sys.path, numpy / pybullet / opencv.
    Doctor,
    /// Compute metrics offline from a JSON list of episodes.
    Metrics { file: PathBuf },
    /// Print the JSON Schema of scenario files.
    Schema,
    /// Print the tool registry (built-ins + a scenario's `tools:`) as OpenAI function definitions.
    Tools { scenario: Option<PathBuf> },
    /// Benchmarks that print figures and ratios.
    Bench {
        #[command(subcommand)]
        which: BenchCommand,
    },
    /// Write the episode viewer (a run folder), the evaluation report (an eval folder) or the ablation report (an `eval --ablate` folder).
    Report { dir: PathBuf },
    /// Render what the current prompt flow would send at a recorded decision (--send: and send it).
    Prompt(PromptArgs),
    /// Generate a deterministic benchmark of procedural houses and episodes.
    Generate(eval_cmd::GenerateArgs),
    /// Import benchmark episode files (VLN-CE R2R/RxR, ObjectNav, OVON) on scene meshes as a suite.
    Import {
        #[command(subcommand)]
        which: import_cmd::ImportCommand,
    },
    /// Evaluate a suite: worker processes, shards, resume, tables, ablations.
    Eval(eval_cmd::EvalArgs),
    /// Join shard outputs of `eval`.
    Merge(eval_cmd::MergeArgs),
    /// Re-score recorded trajectories truncated at a step cap.
    Rescore(eval_cmd::RescoreArgs),
    /// What changed between two runs (two episode run folders or two eval folders):
    /// outcome changes, SR/SPL deltas, the first decision where they part; for two eval
    /// folders the exact McNemar p on success and paired-bootstrap 95% intervals.
    Compare(eval_cmd::CompareArgs),
}

#[derive(Subcommand)]
enum BenchCommand {
    /// ST-graph consolidation and retrieval at 1k, 10k and 100k places.
    Retrieval {
        #[arg(long, value_delimiter = ',', default_value = "1000,10000,100000")]
        sizes: Vec<usize>,
    },
    /// Our FMM against scikit-fmm on the same grid.
    Fmm {
        #[arg(long, default_value_t = 400)]
        size: usize,
    },
    /// Rendering speed: TinyRenderer and EGL, observation and map depth frames, side by side
    /// on one world; with --triangles also milliseconds per frame of scene meshes (the test
    /// house tessellated to each triangle count; 0 = as built).
    Render {
        /// The scenario whose world is rendered (default: a generated val house).
        #[arg(long)]
        scenario: Option<PathBuf>,
        /// Frames timed per renderer and frame kind, and per mesh size.
        #[arg(long, alias = "views", default_value_t = 20)]
        frames: usize,
        /// Scene-mesh sizes to time (triangles, comma-separated), e.g. 0,100000,1000000.
        #[arg(long, value_delimiter = ',')]
        triangles: Vec<usize>,
    },
    /// The real detector (NanoDet) against the sensor model on rendered views of a suite's
    /// houses, furnished with library models: per class recall by distance, precision,
    /// look-alike rate, structure false positives, score quantiles, measured next to the
    /// `noisy` and `calibrated` profiles.
    Detector {
        /// A suite: a folder of scenario files or a suite.yaml.
        suite: PathBuf,
        /// Fit the `calibrated` profile on these frames and write it into
        /// python_tools/perception_profiles.json (the other profiles stay byte for byte).
        #[arg(long)]
        fit: bool,
        /// A second suite whose frames check the calibrated rates (within 30 % of measured).
        #[arg(long, value_name = "SUITE2")]
        check: Option<PathBuf>,
        /// Views sampled per object (cycling distance bins 0.5-1.5, 1.5-3, 3-5 m), besides
        /// the episode start views.
        #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(1..=6))]
        frames_per_object: u32,
        /// Also write the statistics, tables and fitted profile as JSON.
        #[arg(long, value_name = "FILE")]
        json: Option<PathBuf>,
    },
}

#[derive(Args, Clone)]
pub struct RunArgs {
    /// Scenario YAML file.
    pub scenario: PathBuf,
    /// Run folder (default runs/<run-id>). Must be new, empty, or a run folder with --force.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// With --out: replace the run folder already there (never a folder that is not one).
    #[arg(long)]
    pub force: bool,
    /// Wall-clock limit of the episode in seconds; past it the episode is killed and
    /// recorded as an error.
    #[arg(long, value_name = "SECS", default_value_t = crate::limits::DEFAULT_RUN_TIMEOUT.as_secs_f64(), value_parser = run_cmd::parse_timeout)]
    pub timeout: f64,
    /// heuristic | llm | replay
    #[arg(long, hide_possible_values = true)]
    pub planner: Option<crate::scenario::PlannerKind>,
    #[command(flatten)]
    pub endpoint: EndpointFlags,
    /// Recorded run to replay (with --planner replay).
    #[arg(long)]
    pub from: Option<PathBuf>,
    /// With --planner llm: a recorded run folder (runs/<id>) whose calls answer this run's.
    /// Every request byte-identical to the recorded call at the same position (same request
    /// hash) gets the recorded reply, with no request sent; from the first request that
    /// differs on, every call goes to the endpoint (prefix reuse: after a difference nothing
    /// is reused). The summary shows the calls reused and, with prices, the money saved.
    #[arg(long, value_name = "RUN_DIR", conflicts_with = "from")]
    pub reuse: Option<PathBuf>,
    #[command(flatten)]
    pub pricing: flags::PriceFlags,
    #[command(flatten)]
    pub rate: LlmRateFlags,
    /// Folder shared by the processes under --llm-concurrency/--llm-rpm (default: one
    /// private to this run).
    #[arg(long, value_name = "DIR")]
    pub llm_gate: Option<PathBuf>,
    #[command(flatten)]
    pub episode: EpisodeFlags,
    /// Write a dashboard PNG per decision (dashboard/step-NNNN.png).
    #[arg(long)]
    pub dashboard: bool,
    /// With --dashboard: also write dashboard.gif.
    #[arg(long)]
    pub gif: bool,
    /// Reload changed scripts between decisions.
    #[arg(long)]
    pub watch: bool,
    /// No progress output.
    #[arg(long)]
    pub quiet: bool,
    /// Print the result as one JSON document on stdout (with `run_dir`); all else on stderr.
    #[arg(long)]
    pub json: bool,
    /// Scripts folder to use instead of the project's scripts/.
    #[arg(long)]
    pub scripts: Option<PathBuf>,
}

impl RunArgs {
    pub fn options(&self) -> EpisodeOptions {
        EpisodeOptions {
            out_dir: self.out.clone(),
            force: self.force,
            overrides: flags::run_overrides(
                &self.episode,
                self.planner,
                &self.endpoint,
                &self.rate,
                self.from.as_deref(),
                self.reuse.as_deref(),
            ),
            llm_gate_dir: self.llm_gate.clone(),
            dashboard: self.dashboard || self.gif,
            watch: self.watch,
            quiet: self.quiet,
            scripts_dir: self.scripts.clone(),
            capture: None,
        }
    }
}

pub fn main() -> ExitCode {
    let cli = Cli::parse();
    if let Err(e) = crate::supervise::arm_from_env() {
        output::print_error(&anyhow!(e));
        return ExitCode::from(2);
    }
    match dispatch(cli.command) {
        Ok(code) => code,
        Err(e) => {
            output::print_error(&e);
            ExitCode::from(2)
        }
    }
}

fn dispatch(command: Command) -> Result<ExitCode> {
    match command {
        Command::Run(args) => run_cmd::run(&args),
        Command::Doctor => doctor(),
        Command::Metrics { file } => {
            let report = crate::score::metrics_file_json(&file)?;
            output::print_json(&report)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Schema => {
            println!(
                "{}",
                serde_json::to_string_pretty(&crate::scenario::json_schema())?
            );
            Ok(ExitCode::SUCCESS)
        }
        Command::Tools { scenario } => {
            let registry = match &scenario {
                Some(path) => {
                    let s = crate::scenario::load(path)?;
                    crate::episode::scenario_registry(path, &s)
                        .with_context(|| format!("tools of {}", path.display()))?
                }
                None => crate::tools::builtin_registry(),
            };
            output::print_json(&registry.openai_tools())?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Bench { which } => bench(which),
        Command::Prompt(args) => {
            run_prompt(&args)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Generate(a) => eval_cmd::run_generate(&a).map(|()| ExitCode::SUCCESS),
        Command::Eval(a) => eval_cmd::run_eval_cmd(&a),
        Command::Merge(a) => eval_cmd::run_merge(&a),
        Command::Import { which } => import_cmd::run_import(&which).map(|()| ExitCode::SUCCESS),
        Command::Rescore(a) => eval_cmd::run_rescore(&a).map(|()| ExitCode::SUCCESS),
        Command::Compare(a) => eval_cmd::run_compare(&a).map(|()| ExitCode::SUCCESS),
        Command::Report { dir } => {
            let out = crate::report::write_report(&dir)?;
            output::say(&out.display().to_string());
            Ok(ExitCode::SUCCESS)
        }
    }
}

/// An episode that failed after its run folder was started leaves a metrics.json with the
/// error itself (the supervisor would only know the exit status), so the reason is printed
/// once, by us, and recorded.
fn record_worker_error(args: &RunArgs, error: &RunError) {
    let Some(dir) = &args.out else { return };
    if !dir.join(crate::record::RUN_FILE).is_file()
        || dir.join(crate::record::METRICS_FILE).exists()
    {
        return;
    }
    let Ok(scenario) = crate::scenario::load(&args.scenario) else {
        return;
    };
    let mut m = crate::supervise::error_metrics(
        &scenario.name,
        scenario.task.kind.as_str(),
        &error.to_string(),
    );
    let last = crate::supervise::last_decision(&dir.join("events.jsonl"));
    if let Some(obj) = m.as_object_mut() {
        obj.insert(
            "last_decision".into(),
            last.map_or(serde_json::Value::Null, |l| l.decision.into()),
        );
        obj.insert(
            "last_step".into(),
            last.map_or(serde_json::Value::Null, |l| l.step.into()),
        );
    }
    let run_dir = crate::record::RunDir { root: dir.clone() };
    let _ = run_dir.write_json(crate::record::METRICS_FILE, &m);
}

/// The episode of `run`, in this process (`run_cmd::run` decides where it runs).
fn run_in_process(args: &RunArgs) -> Result<ExitCode> {
    let outcome = match run_episode(&args.scenario, &args.options()) {
        Ok(o) => o,
        // A scenario error already names the file (and line, and field).
        Err(e @ RunError::Scenario(_)) => return Err(e.into()),
        Err(e) => {
            record_worker_error(args, &e);
            return Err(anyhow!(e).context(format!("running {}", args.scenario.display())));
        }
    };
    if args.gif {
        let mut frames: Vec<PathBuf> = std::fs::read_dir(outcome.run_dir.join("dashboard"))
            .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
            .unwrap_or_default();
        frames.sort();
        crate::report::write_gif(&frames, &outcome.run_dir.join("dashboard.gif"))?;
    }
    let prices = args.pricing.table()?;
    print_run_result(&outcome, args.json, prices.as_ref())?;
    if outcome.metrics["failure_category"] == "error" {
        // The episode ran to its end but in error (a script error): recorded, and said.
        let error = outcome.metrics["error"]
            .as_str()
            .unwrap_or("the episode ended in error");
        eprintln!(
            "harnessvln: error: {}; recorded as failure_category error in {}",
            crate::record::names::terminal_text(error),
            outcome.run_dir.join(crate::record::METRICS_FILE).display()
        );
        return Ok(ExitCode::from(1));
    }
    Ok(ExitCode::SUCCESS)
}

/// The episode's metrics summary on stdout; with `json` it also holds `run_dir` and is the
/// only thing on stdout, else the run folder is named on stderr.
fn print_run_result(
    outcome: &EpisodeOutcome,
    json: bool,
    prices: Option<&crate::planner::PriceTable>,
) -> Result<()> {
    let m = &outcome.metrics;
    let mut summary = serde_json::json!({
        "episode_id": m["episode_id"],
        "success": m["success"],
        "spl": m["spl"],
        "ne": m["ne"],
        "oracle_success": m["oracle_success"],
        "steps": m["steps"],
        "path_length": m["path_length"],
        "ndtw": m["ndtw"],
        "failure_category": m["failure_category"],
        "timing": m["timing"],
    });
    run_cmd::add_usage_summary(&mut summary, m, prices);
    if json {
        summary["run_dir"] = outcome.run_dir.display().to_string().into();
    }
    output::print_json(&summary)?;
    if !json {
        if let Some(reuse) = summary.get("reuse") {
            output::note(&run_cmd::reuse_line(reuse));
        }
        output::note(&format!("run folder: {}", outcome.run_dir.display()));
    }
    Ok(())
}

fn doctor() -> Result<ExitCode> {
    let root = crate::python::project_root();
    println!("project root: {}", root.display());
    let info = match crate::python::python_info() {
        Ok(i) => i,
        Err(e) => {
            eprintln!(
                "embedded Python failed to start: {e}\n{}\nfix: run `make demo` (creates .venv from python_tools/requirements.txt)",
                e.traceback
            );
            return Ok(ExitCode::from(1));
        }
    };
    println!("interpreter: {}", info.executable);
    println!("built against: {}", info.build_interpreter);
    println!("version: {}", info.version.lines().next().unwrap_or(""));
    println!("sys.path:");
    for p in &info.sys_path {
        println!("  {p}");
    }
    let mut missing = Vec::new();
    for (name, version) in &info.packages {
        match version {
            Ok(v) => println!("{name}: {v}"),
            Err(e) => {
                println!("{name}: MISSING ({e})");
                missing.push(name.clone());
            }
        }
    }
    if missing.is_empty() {
        println!("ok: the embedded interpreter sees the project venv's packages");
        match crate::python::probe_renderer(crate::state::SimConfig::default().renderer) {
            Ok(status) => println!(
                "renderer: {} (asked for: {}) — {}",
                status.active, status.requested, status.reason
            ),
            Err(e) => println!("renderer: the probe world failed: {}", e.traceback),
        }
        print_assets();
        Ok(ExitCode::SUCCESS)
    } else {
        eprintln!(
            "missing: {}. fix: run `make demo` (it creates .venv from python_tools/requirements.txt)",
            missing.join(", ")
        );
        Ok(ExitCode::from(1))
    }
}

/// The real-pixel assets (furniture library, detector weights, texture support): each
/// ready, or what to install. Missing ones do not fail `doctor`: the box world and the
/// sensor model run without them.
fn print_assets() {
    match crate::python::asset_status() {
        Ok(assets) => {
            for a in assets {
                let state = if a.ready { "ready" } else { "NOT SET UP" };
                println!("{}: {state} — {}", a.name, a.detail);
                if let (false, Some(fix)) = (a.ready, &a.fix) {
                    println!("  fix: {fix}");
                }
            }
        }
        Err(e) => println!("assets: could not be checked: {e}\n{}", e.traceback),
    }
}

fn bench(which: BenchCommand) -> Result<ExitCode> {
    match which {
        BenchCommand::Detector {
            suite,
            fit,
            check,
            frames_per_object,
            json,
        } => {
            let args = crate::perf::detector::DetectorBenchArgs {
                suite,
                fit,
                check,
                frames_per_object: frames_per_object as usize,
                json,
            };
            let report = crate::perf::detector::run_detector_bench(&args)?;
            print!("{report}");
            Ok(ExitCode::SUCCESS)
        }
        BenchCommand::Retrieval { sizes } => {
            let rows = crate::perf::retrieval::run_retrieval_bench(&sizes)?;
            println!(
                "{:>8} {:>22} {:>14} {:>14}",
                "places", "consolidate us/place", "retrieve us", "rendered chars"
            );
            for r in &rows {
                println!(
                    "{:>8} {:>22.2} {:>14.1} {:>14}",
                    r.places, r.consolidate_us_per_place, r.retrieve_us, r.rendered_chars
                );
            }
            Ok(ExitCode::SUCCESS)
        }
        BenchCommand::Fmm { size } => {
            let report = crate::perf::run_fmm_bench(size)?;
            println!("{report}");
            Ok(ExitCode::SUCCESS)
        }
        BenchCommand::Render {
            scenario,
            frames,
            triangles,
        } => {
            let scenario = scenario.unwrap_or_else(|| {
                crate::python::project_root().join(crate::perf::render::DEFAULT_SCENARIO)
            });
            let report = crate::perf::render::run_render_bench(&scenario, frames)
                .with_context(|| format!("bench render on {}", scenario.display()))?;
            print!("{report}");
            if triangles.is_empty() {
                return Ok(ExitCode::SUCCESS);
            }
            let rows = crate::perf::render_mesh::run_render_bench(&triangles, frames)?;
            let base = rows.first().map_or(f64::NAN, |r| r.ms_per_frame);
            println!(
                "{:>10} {:>11} {:>9} {:>10} {:>9}",
                "triangles", "convert s", "load s", "ms/frame", "x first"
            );
            for r in &rows {
                println!(
                    "{:>10} {:>11.2} {:>9.2} {:>10.1} {:>9.2}",
                    r.triangles,
                    r.convert_s,
                    r.load_s,
                    r.ms_per_frame,
                    r.ms_per_frame / base
                );
            }
            println!(
                "640x480 RGB-D + segmentation, pybullet TinyRenderer on the CPU, {frames} frames per scene"
            );
            Ok(ExitCode::SUCCESS)
        }
    }
}

pub mod eval_cmd;

#[cfg(test)]
mod tests {
    use super::*;

    /// What `eval` forwards to each episode is what `run` accepts, and lands in the
    /// episode options.
    #[test]
    fn eval_forwards_the_llm_limits_to_run() {
        let overrides = crate::eval::RunOverrides {
            llm_timeout_s: Some(2.5),
            llm_max_failures: Some(4),
            planner: Some(crate::scenario::PlannerKind::Replay),
            profile: Some(crate::scenario::PerceptionProfile::Noisy),
            memory: Some(false),
            max_steps: Some(40),
            renderer: Some(crate::state::Renderer::Tiny),
            base_url: Some("http://127.0.0.1:9/v1".into()),
            model: Some("m".into()),
            api_key_env: Some("K".into()),
            llm_concurrency: Some(1),
            llm_rpm: Some(30),
            replay_from: Some(PathBuf::from("old-eval")),
            ..Default::default()
        };
        let mut argv = vec!["harnessvln".to_string(), "run".into(), "s.yaml".into()];
        argv.extend(overrides.args());
        argv.extend(overrides.episode_args(std::path::Path::new("out"), "ep-1"));
        let Command::Run(args) = Cli::try_parse_from(argv).expect("parses").command else {
            panic!("not a run");
        };
        let o = args.options();
        // One struct both ways: what eval forwards is what the episode gets, the replay
        // source being the episode's own recording.
        let expected = crate::eval::RunOverrides {
            replay_from: Some(PathBuf::from("old-eval").join("episodes").join("ep-1")),
            ..overrides
        };
        assert_eq!(o.overrides, expected);
        let gate = o.gate().expect("gate");
        assert_eq!(
            gate.dir,
            PathBuf::from("out").join(crate::eval::LLM_GATE_DIR)
        );
        assert_eq!((gate.concurrency, gate.rpm), (Some(1), Some(30)));
    }
}
