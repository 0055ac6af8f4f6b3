//! Command-line interface. Errors are reported once, here, with what failed and where.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};

use crate::episode::{EpisodeOptions, run_episode};

mod flags;
mod prompt_cmd;

use flags::{EndpointFlags, EpisodeFlags};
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
    /// Evaluate a suite: worker processes, shards, resume, tables, ablations.
    Eval(eval_cmd::EvalArgs),
    /// Join shard outputs of `eval`.
    Merge(eval_cmd::MergeArgs),
    /// Re-score recorded trajectories truncated at a step cap.
    Rescore(eval_cmd::RescoreArgs),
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
}

#[derive(Args, Clone)]
pub struct RunArgs {
    /// Scenario YAML file.
    pub scenario: PathBuf,
    /// Run folder (default runs/<run-id>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// heuristic | llm | replay
    #[arg(long)]
    pub planner: Option<String>,
    #[command(flatten)]
    pub endpoint: EndpointFlags,
    /// Recorded run to replay (with --planner replay).
    #[arg(long)]
    pub from: Option<PathBuf>,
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
    /// Scripts folder to use instead of the project's scripts/.
    #[arg(long)]
    pub scripts: Option<PathBuf>,
}

impl RunArgs {
    pub fn options(&self) -> EpisodeOptions {
        EpisodeOptions {
            out_dir: self.out.clone(),
            planner: self.planner.clone(),
            base_url: self.endpoint.base_url.clone(),
            model: self.endpoint.model.clone(),
            api_key_env: self.endpoint.api_key_env.clone(),
            replay_from: self.from.clone(),
            memory: self.episode.memory,
            graph: self.episode.graph,
            stop_validation: self.episode.stop_validation,
            profile: self.episode.profile.clone(),
            max_steps: self.episode.max_steps,
            seed: self.episode.seed,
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
        eprintln!("harnessvln: {e}");
        return ExitCode::from(2);
    }
    match dispatch(cli.command) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("harnessvln: error: {e:#}");
            ExitCode::from(2)
        }
    }
}

fn dispatch(command: Command) -> Result<ExitCode> {
    match command {
        Command::Run(args) => run(&args),
        Command::Doctor => doctor(),
        Command::Metrics { file } => {
            let report = crate::score::metrics_file_json(&file)?;
            println!("{}", serde_json::to_string_pretty(&report)?);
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
                None => crate::harness::builtin_registry(),
            };
            println!(
                "{}",
                serde_json::to_string_pretty(&registry.openai_tools())?
            );
            Ok(ExitCode::SUCCESS)
        }
        Command::Bench { which } => bench(which),
        Command::Prompt(args) => {
            run_prompt(&args)?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Generate(a) => eval_cmd::run_generate(&a).map(|()| ExitCode::SUCCESS),
        Command::Eval(a) => eval_cmd::run_eval_cmd(&a).map(|()| ExitCode::SUCCESS),
        Command::Merge(a) => eval_cmd::run_merge(&a).map(|()| ExitCode::SUCCESS),
        Command::Rescore(a) => eval_cmd::run_rescore(&a).map(|()| ExitCode::SUCCESS),
        Command::Report { dir } => {
            let out = crate::report::write_report(&dir)?;
            println!("{}", out.display());
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn run(args: &RunArgs) -> Result<ExitCode> {
    let outcome = run_episode(&args.scenario, &args.options())
        .with_context(|| format!("running {}", args.scenario.display()))?;
    if args.gif {
        let mut frames: Vec<PathBuf> = std::fs::read_dir(outcome.run_dir.join("dashboard"))
            .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
            .unwrap_or_default();
        frames.sort();
        crate::report::write_gif(&frames, &outcome.run_dir.join("dashboard.gif"))?;
    }
    let m = &outcome.metrics;
    let summary = serde_json::json!({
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
    println!("{}", serde_json::to_string_pretty(&summary)?);
    println!("run folder: {}", outcome.run_dir.display());
    Ok(ExitCode::SUCCESS)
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
        Ok(ExitCode::SUCCESS)
    } else {
        eprintln!(
            "missing: {}. fix: run `make demo` (it creates .venv from python_tools/requirements.txt)",
            missing.join(", ")
        );
        Ok(ExitCode::from(1))
    }
}

fn bench(which: BenchCommand) -> Result<ExitCode> {
    match which {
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
    }
}

pub mod eval_cmd;
