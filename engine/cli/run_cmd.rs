//! `harnessvln run` is supervised like `eval`: the episode runs in a worker process (this
//! binary again, told by the lifeline variable that it is supervised), so a crash, a signal,
//! `os._exit` in a user tool or the wall-clock limit still leaves the run folder with a
//! `metrics.json` of category `error` saying why, and a message. A worker (of `eval` or of
//! this command) runs its episode in-process.

use std::path::Path;
use std::process::{Command, ExitCode, Stdio};
use std::time::Duration;

use anyhow::{Context, Result};

use super::RunArgs;
use super::flags::FlagValueError;
use crate::planner::{PriceTable, UsageReport};
use crate::record::{Claimed, METRICS_FILE, RUN_FILE, RunDir};
use crate::supervise::{Ending, crash_metrics, is_worker, spawn_worker, wait_with_limit};

pub fn run(args: &RunArgs) -> Result<ExitCode> {
    // Refused before anything runs: a bad price table, a reuse source the run would write.
    args.pricing.table()?;
    crate::episode::check_reuse_target(args.reuse.as_deref(), args.out.as_deref())
        .map_err(|cause| crate::episode::RunError::Reuse {
            from: args.reuse.clone().unwrap_or_default(),
            cause,
        })
        .with_context(|| format!("running {}", args.scenario.display()))?;
    if is_worker() {
        return super::run_in_process(args);
    }
    supervise(args)
}

/// `--timeout`: seconds, above 0.
pub fn parse_timeout(text: &str) -> Result<f64, FlagValueError> {
    match text.parse::<f64>() {
        Ok(s) if s.is_finite() && s > 0.0 && s <= 1e9 => Ok(s),
        _ => Err(FlagValueError::new("a number of seconds above 0", text)),
    }
}

/// Whether the worker left a finished metrics.json (then it has said what went wrong).
fn has_metrics(dir: &Path) -> bool {
    std::fs::read(dir.join(METRICS_FILE))
        .ok()
        .and_then(|b| serde_json::from_slice::<serde_json::Value>(&b).ok())
        .is_some_and(|m| m.get("failure_category").is_some())
}

fn supervise(args: &RunArgs) -> Result<ExitCode> {
    let context = || format!("running {}", args.scenario.display());
    // The name gives the run id; a scenario that does not load is reported here, once (its
    // error already names the file, line and field).
    let scenario = crate::scenario::load(&args.scenario)?;
    crate::episode::check_replay_target(args.from.as_deref(), args.out.as_deref())
        .with_context(context)?;
    // The folder is claimed here, before the worker starts, so that the refusal of a folder
    // that is not a run folder happens before anything runs, and a unique id is minted once.
    let (run_dir, claimed) = match &args.out {
        Some(dir) => RunDir::claim(dir, args.force).with_context(context)?,
        None => {
            let runs = crate::python::project_root().join("runs");
            let dir = RunDir::create_unique(&runs, &scenario.name).with_context(context)?;
            (dir, Claimed::Created)
        }
    };
    let exe = std::env::current_exe().context("locating the harnessvln executable")?;
    let mut command = Command::new(exe);
    command.args(std::env::args_os().skip(1));
    if args.out.is_none() {
        command.arg("--out").arg(&run_dir.root);
    }
    // The worker shares our terminal (progress bar, JSON on stdout) but never our stdin.
    command.stdin(Stdio::null());
    let mut child = spawn_worker(&mut command).context("starting the episode worker")?;
    let limit = Duration::from_secs_f64(args.timeout);
    let ending = wait_with_limit(&mut child, limit).context("waiting for the episode worker")?;
    if ending.success() {
        return Ok(ExitCode::SUCCESS);
    }
    let root = &run_dir.root;
    if has_metrics(root) {
        return Ok(ExitCode::from(ending.exit_code()));
    }
    if ending == Ending::Exited(2) && !root.join(RUN_FILE).is_file() {
        // Refused before the episode began (a bad tool, script or planner setting); the
        // worker has printed why and written nothing.
        if claimed == Claimed::Created {
            let _ = std::fs::remove_dir(root);
        }
        return Ok(ExitCode::from(2));
    }
    let error = format!("episode worker: {}", ending.describe());
    let metrics = crash_metrics(
        &scenario.name,
        scenario.task.kind.as_str(),
        &ending,
        root,
        &error,
    );
    run_dir
        .write_json(METRICS_FILE, &metrics)
        .with_context(|| format!("recording the failed episode in {}", root.display()))?;
    let at = match metrics["last_decision"].as_u64() {
        Some(d) => format!("after decision {d}"),
        None => "before its first decision".to_string(),
    };
    eprintln!(
        "harnessvln: error: {error} {at}; recorded as failure_category error in {}",
        root.join(METRICS_FILE).display()
    );
    Ok(ExitCode::from(ending.exit_code()))
}

/// With `--reuse`, the end-of-run summary's `reuse`: what was answered from the recording,
/// where the run parted from it, and what the reused calls used when recorded (the saving;
/// in USD with prices, next to what the sent calls cost).
pub(super) fn add_usage_summary(
    summary: &mut serde_json::Value,
    metrics: &serde_json::Value,
    prices: Option<&PriceTable>,
) {
    let Some(reuse) = metrics.get("reuse").filter(|r| r.is_object()) else {
        return;
    };
    let usage: UsageReport = serde_json::from_value(metrics["usage"].clone()).unwrap_or_default();
    let saved = usage.reused_report();
    let priced = |u: &UsageReport| {
        prices
            .map(|p| p.cost(u))
            .filter(|c| c.unpriced_models.is_empty())
            .map(|c| c.usd)
    };
    let mut block = reuse.clone();
    block["saved"] = serde_json::json!({
        "calls": saved.total.calls,
        "prompt_tokens": saved.total.prompt_tokens,
        "completion_tokens": saved.total.completion_tokens,
        "cached_tokens": saved.total.cached_tokens,
        "wall_s": saved.total.wall_s,
    });
    block["saved_usd"] = priced(&saved).into();
    block["spent_usd"] = priced(&usage).into();
    summary["reuse"] = block;
}

/// The reuse summary as one line for the terminal.
pub(super) fn reuse_line(reuse: &serde_json::Value) -> String {
    let n = |k: &str| reuse[k].as_u64().unwrap_or(0);
    let parted = match reuse["parted_at_decision"].as_u64() {
        Some(d) => format!("parted from the recording at decision {d}"),
        None if n("sent_calls") == 0 => "every request matched the recording".to_string(),
        None => "parted from the recording".to_string(),
    };
    let saved = &reuse["saved"];
    let usd = match reuse["saved_usd"].as_f64() {
        Some(v) => format!(", ${v:.4} saved"),
        None => String::new(),
    };
    format!(
        "reuse: {} of {} calls answered from {} ({parted}); saved {} prompt + {} completion tokens{usd}",
        n("reused_calls"),
        n("reused_calls") + n("sent_calls"),
        reuse["from"].as_str().unwrap_or("the recording"),
        saved["prompt_tokens"].as_u64().unwrap_or(0),
        saved["completion_tokens"].as_u64().unwrap_or(0),
    )
}
