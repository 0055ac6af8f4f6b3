//! clap front-ends of the eval subsystem: `generate`, `eval`, `merge`, `rescore`. Each
//! `run_*` prints its report and returns an error for `main` to print; the library functions
//! they call are clap-free (`harnessvln::eval::{generate, run_eval, run_ablation, merge,
//! rescore}`). `eval` exits with status 1 when an episode ended in `error`, so a batch
//! scheduler sees the failure; its outputs are written all the same.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::Args;

use super::flags::run_overrides;
use super::output::{note, print_json, say};
use crate::bench::generate_with;
use crate::eval::{
    Completeness, EpisodeRecord, EvalOptions, RunOverrides, RunnerCommand, Shard, merge, rescore,
    run_ablation, run_eval,
};

#[derive(Debug, Args)]
pub struct GenerateArgs {
    /// Seed; the same seed gives byte-identical files.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Number of houses (four episodes each: ObjectNav, open-vocabulary ObjectNav, R2R-like, RxR-like).
    #[arg(long, default_value_t = 25)]
    pub houses: usize,
    /// Output folder for the scenario files and suite.yaml.
    #[arg(long)]
    pub out: PathBuf,
    /// primitives (coloured boxes and cylinders) | library (textured models from the
    /// furniture library, same houses and episodes).
    #[arg(long, default_value = "primitives")]
    pub furniture: crate::scenario::Furniture,
    /// The detector the suite's episodes name (`perception.detector`; a flag of `eval`
    /// still overrides it).
    #[arg(long, default_value = "sensor-model")]
    pub detector: crate::scenario::DetectorKind,
    /// 1 (one-storey houses) | 2 (two storeys joined by a straight or L-shaped staircase,
    /// episodes on both floors, about half of each family crossing them).
    #[arg(long, default_value_t = 1)]
    pub storeys: usize,
}

#[derive(Debug, Args)]
pub struct EvalArgs {
    /// A folder of scenario files (or holding suite.yaml), or a suite file listing them.
    pub suite: PathBuf,
    /// Output folder (default: runs/eval-<suite name>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Worker processes running episodes at once.
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// Run only slice i of N (sorted episode index mod N), e.g. 0/4; join with `merge`.
    #[arg(long)]
    pub shard: Option<String>,
    /// Continue an interrupted evaluation: keep finished episodes, re-run the rest.
    #[arg(long)]
    pub resume: bool,
    /// Run the cumulative ablation base, +Mem, +Graph, +Stop into OUT/<variant>/.
    #[arg(long)]
    pub ablate: bool,
    /// Overrides applied to every episode.
    #[command(flatten)]
    pub episode: super::flags::EpisodeFlags,
    /// heuristic | llm | replay (default: each scenario's `planner:`).
    #[arg(long, hide_possible_values = true)]
    pub planner: Option<crate::scenario::PlannerKind>,
    #[command(flatten)]
    pub endpoint: super::flags::EndpointFlags,
    /// With --planner replay: the evaluation folder to replay; each episode replays its own
    /// recorded calls (episodes/<id>/transcripts.jsonl), sending no request.
    #[arg(long, value_name = "EVAL_DIR")]
    pub from: Option<PathBuf>,
    /// With --planner llm: a previous evaluation folder whose recorded calls answer this
    /// one's, each episode from the folder of the same episode id: every request
    /// byte-identical to the recorded call at the same position gets the recorded reply; from
    /// an episode's first request that differs on, its calls go to the endpoint (prefix
    /// reuse). The summary shows the calls reused and, with prices, the money saved.
    #[arg(long, value_name = "EVAL_DIR", conflicts_with = "from")]
    pub reuse: Option<PathBuf>,
    #[command(flatten)]
    pub rate: super::flags::LlmRateFlags,
    #[command(flatten)]
    pub pricing: super::flags::PriceFlags,
    /// Wall-clock limit per episode in seconds; a runner still going is killed and the
    /// episode recorded as an error.
    #[arg(long, default_value_t = crate::eval::DEFAULT_EPISODE_TIMEOUT.as_secs(), value_parser = clap::value_parser!(u64).range(1..))]
    pub episode_timeout: u64,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Print the result as one JSON document on stdout (the summary, where it was written,
    /// the episodes that ended in error); tables and notes go to stderr.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Args)]
pub struct MergeArgs {
    /// Eval output folders (shards) to join.
    #[arg(required = true)]
    pub inputs: Vec<PathBuf>,
    #[arg(long)]
    pub out: PathBuf,
    /// Merge even when episodes of the suite are in no input (they are listed on stderr).
    #[arg(long)]
    pub allow_partial: bool,
}

#[derive(Debug, Args)]
pub struct RescoreArgs {
    /// An eval output folder or one run folder.
    pub run: PathBuf,
    /// Step cap to truncate the recorded trajectories at.
    #[arg(long)]
    pub max_steps: u64,
}

#[derive(Debug, Args)]
pub struct CompareArgs {
    /// The run before (an episode run folder or an eval folder).
    pub a: PathBuf,
    /// The run after (of the same kind).
    pub b: PathBuf,
    /// Print the comparison as one JSON document.
    #[arg(long)]
    pub json: bool,
}

pub fn run_compare(a: &CompareArgs) -> Result<()> {
    let c = crate::eval::compare(&a.a, &a.b)?;
    if a.json {
        print_json(&c)?;
    } else {
        say(c.text().trim_end());
    }
    Ok(())
}

pub fn run_generate(a: &GenerateArgs) -> Result<()> {
    let options = crate::bench::GenerateOptions {
        furniture: a.furniture,
        detector: a.detector,
        storeys: crate::bench::Storeys::from_count(a.storeys)?,
    };
    let report = generate_with(a.seed, a.houses, &a.out, options)?;
    say(&format!(
        "generated {} episodes ({} objectnav, {} instruction) in {} houses: {}",
        report.episodes.len(),
        report.count("objectnav"),
        report.count("instruction"),
        report.houses,
        report.suite_file.display()
    ));
    Ok(())
}

fn default_out(suite: &std::path::Path, shard: Option<Shard>) -> PathBuf {
    let stem = suite
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "suite".into());
    let stem = if stem == "suite" {
        suite
            .parent()
            .and_then(|p| p.file_name())
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or(stem)
    } else {
        stem
    };
    let shard = shard
        .map(|s| format!("-shard{}of{}", s.index, s.count))
        .unwrap_or_default();
    PathBuf::from("runs").join(format!("eval-{stem}{shard}"))
}

pub fn run_eval_cmd(a: &EvalArgs) -> Result<ExitCode> {
    let shard = a.shard.as_deref().map(Shard::parse).transpose()?;
    let opts = EvalOptions {
        suite: a.suite.clone(),
        out: a
            .out
            .clone()
            .unwrap_or_else(|| default_out(&a.suite, shard)),
        jobs: a.jobs,
        shard,
        resume: a.resume,
        overrides: RunOverrides {
            // Absolute, so every episode process finds it wherever it runs.
            planner_config: a
                .endpoint
                .planner_config
                .as_ref()
                .map(|p| std::path::absolute(p).unwrap_or_else(|_| p.clone())),
            ..run_overrides(
                &a.episode,
                a.planner,
                &a.endpoint,
                &a.rate,
                a.from.as_deref(),
                a.reuse.as_deref(),
            )
        },
        prices: a.pricing.table()?,
        runner: RunnerCommand::current_exe()?,
        progress: !a.quiet,
        episode_timeout: std::time::Duration::from_secs(a.episode_timeout),
    };
    // With --json the human report goes to stderr, so stdout holds the document alone.
    let human = |text: &str| if a.json { note(text) } else { say(text) };
    if a.ablate {
        let outcome = run_ablation(&opts)?;
        human(&outcome.table_md);
        human(&format!(
            "ablation written to {}",
            outcome.out.join("ablation.md").display()
        ));
        let mut errored = Vec::new();
        for (name, v) in &outcome.variants {
            errored.extend(errored_ids(&v.records).map(|id| format!("{name}/{id}")));
        }
        if a.json {
            let variants: serde_json::Map<String, serde_json::Value> = outcome
                .variants
                .iter()
                .map(|(name, v)| {
                    (
                        name.to_string(),
                        serde_json::json!({"out": v.out, "summary": v.summary}),
                    )
                })
                .collect();
            print_json(&serde_json::json!({
                "out": outcome.out,
                "variants": variants,
                "errored": errored,
            }))?;
        }
        return Ok(exit_for_errors(&errored, &outcome.out));
    }
    let outcome = run_eval(&opts)?;
    let table =
        std::fs::read_to_string(outcome.out.join("table.md")).context("reading table.md")?;
    human(&table);
    human(&format!(
        "{} episodes ({} run now, {} already done); harness share of wall time {}; results in {}",
        outcome.records.len(),
        outcome.ran,
        outcome.skipped,
        fmt_pct(outcome.summary.timing.harness_pct),
        outcome.out.display()
    ));
    if let Some(u) = &outcome.summary.usage {
        human(&crate::eval::tables::usage_line(u));
        if u.total.reused_calls > 0 {
            human(&reuse_line(u, a.reuse.as_deref()));
        }
    }
    let t = &outcome.summary.timing;
    let renderers: Vec<String> = t
        .renderers
        .iter()
        .map(|(name, n)| format!("{name} x{n}"))
        .collect();
    human(&format!(
        "time: render {}, other Python {}, planner {}, harness {}; frames per episode: {:.1} observation, {:.1} map depth; renderer: {}",
        fmt_pct(t.render_pct),
        fmt_pct(t.python_pct),
        fmt_pct(t.planner_pct),
        fmt_pct(t.harness_pct),
        t.frames_per_episode.observation,
        t.frames_per_episode.map_depth,
        if renderers.is_empty() {
            "not recorded".to_string()
        } else {
            renderers.join(", ")
        }
    ));
    let errored: Vec<String> = errored_ids(&outcome.records).collect();
    if a.json {
        print_json(&serde_json::json!({
            "out": outcome.out,
            "episodes": outcome.records.len(),
            "ran": outcome.ran,
            "skipped": outcome.skipped,
            "errored": errored,
            "summary": outcome.summary,
        }))?;
    }
    Ok(exit_for_errors(&errored, &outcome.out))
}

/// `eval --reuse`: the calls answered from the recorded evaluation and what they saved.
fn reuse_line(u: &crate::eval::summary::EvalUsage, from: Option<&std::path::Path>) -> String {
    let saved = u.total.reused_usage();
    let usd = match u.saved_usd {
        Some(v) => format!(", ${v:.4} saved"),
        None => String::new(),
    };
    format!(
        "reuse: {} of {} calls answered from {}; saved {} prompt + {} completion tokens{usd}",
        u.total.reused_calls,
        u.total.reused_calls + u.total.total.calls,
        from.map_or_else(|| "the recording".into(), |p| p.display().to_string()),
        saved.prompt_tokens,
        saved.completion_tokens,
    )
}

fn errored_ids(records: &[EpisodeRecord]) -> impl Iterator<Item = String> + '_ {
    records
        .iter()
        .filter(|r| r.failure_category == crate::eval::Category::Error.as_str())
        .map(|r| r.episode_id.clone())
}

/// Status 1 (and the episodes named on stderr) when any episode ended in `error`.
fn exit_for_errors(errored: &[String], out: &std::path::Path) -> ExitCode {
    if errored.is_empty() {
        return ExitCode::SUCCESS;
    }
    note(&format!(
        "harnessvln: {} episode(s) ended in error: {}; the reasons are in {}/episodes/<id>/metrics.json; \
         `eval --resume` with the same --out runs them again",
        errored.len(),
        errored.join(", "),
        out.display()
    ));
    ExitCode::from(1)
}

fn fmt_pct(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.2}%")
    } else {
        "n/a".into()
    }
}

pub fn run_merge(a: &MergeArgs) -> Result<ExitCode> {
    let completeness = if a.allow_partial {
        Completeness::AllowPartial
    } else {
        Completeness::Required
    };
    let outcome = merge(&a.inputs, &a.out, completeness)?;
    let table =
        std::fs::read_to_string(outcome.out.join("table.md")).context("reading table.md")?;
    say(&table);
    say(&format!(
        "merged {} episodes ({} duplicates with identical results) into {}",
        outcome.records.len(),
        outcome.duplicates,
        outcome.out.display()
    ));
    if !outcome.missing.is_empty() {
        note(&format!(
            "harnessvln: partial merge: {} of the suite's {} episodes are missing: {}",
            outcome.missing.len(),
            outcome.suite_episodes,
            outcome.missing.join(", ")
        ));
    }
    Ok(ExitCode::SUCCESS)
}

pub fn run_rescore(a: &RescoreArgs) -> Result<()> {
    let report = rescore(&a.run, a.max_steps)?;
    print_json(&report)?;
    eprintln!(
        "rescored {} episodes at {} steps ({} cut); observation rotations {} of {} steps ({})",
        report.episodes.len(),
        report.max_steps,
        report.episodes_cut,
        report.rotation_steps,
        report.steps,
        fmt_pct(report.rotation_share_pct)
    );
    Ok(())
}
