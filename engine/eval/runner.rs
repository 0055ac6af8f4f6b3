//! `harnessvln eval`: run a suite's episodes as child processes of the episode runner
//! (`harnessvln run`, one embedded interpreter each, docs/design.md §7), at most `jobs` at once.
//!
//! Crash safety: a child writes into a private `.partial-*` folder; only a finished episode is
//! renamed to `episodes/<id>/` (rename is atomic on one filesystem) and then appended to
//! `results.jsonl` (one line, flushed). `--resume` skips every episode whose folder holds a
//! complete `metrics.json` and re-runs the rest (partials and `error` results); at the end
//! `results.jsonl` is rebuilt from the folders, so a kill between rename and append can
//! neither lose nor duplicate an episode.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::error::{EvalError, Result, io};
use super::options::{
    EPISODES_DIR, EvalOptions, RESULTS_FILE, SUMMARY_FILE, episode_dir, episode_folder_name,
};
use super::provenance::Provenance;
use super::record::{self, EpisodeMeta, EpisodeRecord, METRICS_FILE};
use super::suite::{Suite, SuiteEntry};
use super::summary::EvalSummary;
use super::tables;
use super::taxonomy::Category;
use crate::planner::UsageReport;
use crate::record::names::{terminal_name, terminal_text};

const STDERR_TAIL_BYTES: usize = 4000;

#[derive(Debug)]
pub struct EvalOutcome {
    pub out: PathBuf,
    pub records: Vec<EpisodeRecord>,
    /// Episodes run by this invocation (the rest were already complete).
    pub ran: usize,
    pub skipped: usize,
    pub summary: EvalSummary,
}

fn meta(e: &SuiteEntry) -> EpisodeMeta<'_> {
    EpisodeMeta {
        id: &e.id,
        family: &e.family,
        task_kind: &e.task_kind,
        scenario: e.path.to_str().unwrap_or_default(),
        sha256: &e.sha256,
    }
}

/// A finished (non-error) episode folder that `--resume` may keep.
fn reusable(dir: &Path) -> bool {
    match record::read_metrics(dir) {
        Ok(m) => {
            m.get("failure_category").and_then(|v| v.as_str()) != Some(Category::Error.as_str())
        }
        Err(_) => false,
    }
}

fn tail(bytes: &[u8]) -> String {
    let start = bytes.len().saturating_sub(STDERR_TAIL_BYTES);
    String::from_utf8_lossy(&bytes[start..]).trim().to_string()
}

struct Shared<'a> {
    opts: &'a EvalOptions,
    episodes_dir: PathBuf,
    results: Mutex<std::fs::File>,
    bar: ProgressBar,
    planned: &'a Provenance,
    /// The planner usage of the episodes finished so far by this invocation.
    spent: Mutex<(UsageReport, usize)>,
    pending: usize,
}

impl Shared<'_> {
    /// Adds a finished episode's usage to the running total; returns the progress note
    /// (`$0.0123 so far, ~$0.0456 for the 3 left`), empty when no planner call was made.
    fn spend(&self, rec: &EpisodeRecord) -> String {
        let Ok(mut spent) = self.spent.lock() else {
            return String::new();
        };
        if let Some(u) = rec.usage() {
            spent.0.add(&u);
        }
        spent.1 += 1;
        let (total, done) = (&spent.0, spent.1);
        if total.is_empty() {
            return String::new();
        }
        let left = self.pending.saturating_sub(done);
        match super::summary::usage_cost(total, self.opts.prices.as_ref()).0 {
            Some(usd) => format!(
                " | {} so far, ~{} for the {left} left",
                tables::usd(usd),
                tables::usd(usd / done as f64 * left as f64)
            ),
            None => format!(
                " | {} calls, {} tokens so far",
                total.total.calls,
                total.total.prompt_tokens + total.total.completion_tokens
            ),
        }
    }

    fn run_one(&self, entry: &SuiteEntry) -> Result<EpisodeRecord> {
        let folder = episode_folder_name(&entry.id);
        let partial = self
            .episodes_dir
            .join(format!(".partial-{folder}-{}", std::process::id()));
        if partial.exists() {
            std::fs::remove_dir_all(&partial)
                .map_err(io("remove stale partial folder", &partial))?;
        }
        let runner = &self.opts.runner;
        // The runner's stderr goes to a file (not a pipe) so a long episode cannot block on
        // a full pipe while we wait for it with a time limit.
        let err_path = self
            .episodes_dir
            .join(format!(".stderr-{folder}-{}", std::process::id()));
        let err_file =
            std::fs::File::create(&err_path).map_err(io("create runner stderr file", &err_path))?;
        let spawn_err = |cause| EvalError::Spawn {
            program: runner.program.display().to_string(),
            cause,
        };
        let mut command = Command::new(&runner.program);
        command
            .args(&runner.args)
            .arg(&entry.path)
            .arg("--out")
            .arg(&partial)
            .args(self.opts.overrides.args())
            .args(self.opts.overrides.episode_args(&self.opts.out, &entry.id))
            .arg("--quiet")
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(err_file);
        // A worker must not outlive its eval (Ctrl-C, a Slurm pre-emption, kill -9), and,
        // supervised here, runs its episode in-process.
        let mut child = crate::supervise::spawn_worker(&mut command).map_err(spawn_err)?;
        let ending = crate::supervise::wait_with_limit(&mut child, self.opts.episode_timeout)
            .map_err(spawn_err)?;
        let stderr = std::fs::read(&err_path).unwrap_or_default();
        let _ = std::fs::remove_file(&err_path);
        if !record::is_complete(&partial) {
            let detail = format!("runner {}: {}", ending.describe(), tail(&stderr));
            std::fs::create_dir_all(&partial).map_err(io("create episode folder", &partial))?;
            let stderr_path = partial.join("eval-runner-stderr.txt");
            std::fs::write(&stderr_path, &stderr).map_err(io("write", &stderr_path))?;
            let m = crate::supervise::crash_metrics(
                &entry.id,
                &entry.task_kind,
                &ending,
                &partial,
                &detail,
            );
            let path = partial.join(METRICS_FILE);
            let text = serde_json::to_string_pretty(&m).map_err(|cause| EvalError::Json {
                path: path.clone(),
                cause,
            })?;
            std::fs::write(&path, text).map_err(io("write", &path))?;
        }
        let done = self.episodes_dir.join(&folder);
        if done.exists() {
            std::fs::remove_dir_all(&done).map_err(io("replace episode folder", &done))?;
        }
        std::fs::rename(&partial, &done).map_err(io("finish episode folder", &done))?;
        let rec =
            record::from_run_folder(&done, &meta(entry), self.planned.max_steps_for(&entry.id))?;
        let line = serde_json::to_string(&rec).map_err(|cause| EvalError::Json {
            path: done.clone(),
            cause,
        })?;
        let path = self.opts.out.join(RESULTS_FILE);
        let mut file = self
            .results
            .lock()
            .map_err(|_| EvalError::Invalid("results file lock poisoned".into()))?;
        writeln!(file, "{line}")
            .and_then(|_| file.flush())
            .map_err(io("append", &path))?;
        Ok(rec)
    }
}

fn clean_partials(dir: &Path) -> Result<()> {
    for item in std::fs::read_dir(dir).map_err(io("list", dir))? {
        let p = item.map_err(io("list", dir))?.path();
        let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if name.starts_with(".stderr-") {
            let _ = std::fs::remove_file(&p);
        } else if name.starts_with(".partial-") {
            // An orphaned child of a killed eval may still write here; it is never renamed,
            // so failing to remove it only leaves litter.
            let _ = std::fs::remove_dir_all(&p);
        }
    }
    Ok(())
}

/// Read every finished episode of `entries` from `out/episodes/`, in suite order.
pub fn collect_records(
    out: &Path,
    entries: &[SuiteEntry],
    planned: &Provenance,
) -> Result<Vec<EpisodeRecord>> {
    entries
        .iter()
        .filter(|e| record::is_complete(&episode_dir(out, &e.id)))
        .map(|e| {
            record::from_run_folder(
                &episode_dir(out, &e.id),
                &meta(e),
                planned.max_steps_for(&e.id),
            )
        })
        .collect()
}

/// Rewrite `results.jsonl` from records (atomically), one line per episode.
pub fn write_results(out: &Path, records: &[EpisodeRecord]) -> Result<()> {
    let path = out.join(RESULTS_FILE);
    let mut text = String::new();
    for r in records {
        let line = serde_json::to_string(r).map_err(|cause| EvalError::Json {
            path: path.clone(),
            cause,
        })?;
        text.push_str(&line);
        text.push('\n');
    }
    write_atomic(&path, text.as_bytes())
}

pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    // A fresh temp file renamed over the target: a symlink planted at the target or at a
    // fixed temp name is replaced, never written through.
    crate::record::untrusted::write_replacing(path, bytes).map_err(EvalError::from)
}

/// summary.json, table.md, table.csv for a set of records.
pub fn write_outputs(
    out: &Path,
    records: &[EpisodeRecord],
    provenance: Provenance,
) -> Result<EvalSummary> {
    let summary = EvalSummary::build(records, provenance);
    let path = out.join(SUMMARY_FILE);
    let text = serde_json::to_string_pretty(&summary).map_err(|cause| EvalError::Json {
        path: path.clone(),
        cause,
    })?;
    write_atomic(&path, format!("{text}\n").as_bytes())?;
    write_atomic(&out.join("table.md"), tables::markdown(&summary).as_bytes())?;
    write_atomic(&out.join("table.csv"), tables::csv(&summary).as_bytes())?;
    Ok(summary)
}

/// A `--planner-config` file is checked once, before any episode starts.
fn check_planner_config(opts: &EvalOptions) -> Result<()> {
    match &opts.overrides.planner_config {
        Some(path) => crate::scenario::load_planner_file(path)
            .map(|_| ())
            .map_err(|e| EvalError::Invalid(format!("eval: --planner-config: {e}"))),
        None => Ok(()),
    }
}

/// `--planner replay` needs `--from` (and `--from` needs replay), a source other than the
/// output, and a recording for every episode to run, so nothing starts that would fail.
fn check_replay(opts: &EvalOptions, entries: &[SuiteEntry]) -> Result<()> {
    let o = &opts.overrides;
    let replay = o.planner == Some(crate::scenario::PlannerKind::Replay);
    let from = match (&o.replay_from, replay) {
        (None, false) => return Ok(()),
        (None, true) => {
            return Err(EvalError::Invalid(
                "eval: --planner replay needs --from EVAL_DIR (an evaluation with recordings)"
                    .into(),
            ));
        }
        (Some(_), false) => {
            return Err(EvalError::Invalid(
                "eval: --from replays an evaluation; it goes with --planner replay".into(),
            ));
        }
        (Some(from), true) => from,
    };
    if crate::record::same_folder(from, &opts.out) {
        return Err(EvalError::Invalid(format!(
            "eval: the replayed evaluation {} and --out must be different folders",
            from.display()
        )));
    }
    let missing: Vec<&str> = entries
        .iter()
        .filter(|e| {
            !episode_dir(from, &e.id)
                .join(crate::planner::transcript::TRANSCRIPT_FILE)
                .is_file()
        })
        .map(|e| e.id.as_str())
        .collect();
    if !missing.is_empty() {
        return Err(EvalError::Invalid(format!(
            "eval: {} has no recorded planner calls (episodes/<id>/transcripts.jsonl) for {} of {} episodes: {}",
            from.display(),
            missing.len(),
            entries.len(),
            missing.join(", ")
        )));
    }
    Ok(())
}

pub fn run_eval(opts: &EvalOptions) -> Result<EvalOutcome> {
    if opts.jobs == 0 {
        return Err(EvalError::Invalid("eval: --jobs must be at least 1".into()));
    }
    let suite = Suite::load(&opts.suite)?;
    let entries = suite.shard(opts.shard);
    let episodes_dir = opts.out.join(EPISODES_DIR);
    let has_results = episodes_dir.is_dir()
        && std::fs::read_dir(&episodes_dir)
            .map_err(io("list", &episodes_dir))?
            .next()
            .is_some();
    if has_results && !opts.resume {
        return Err(EvalError::Invalid(format!(
            "eval: {} already holds episode results; pass --resume to continue it or choose another --out",
            opts.out.display()
        )));
    }
    check_replay(opts, &entries)?;
    super::reuse_check::check_reuse(opts, &entries)?;
    check_planner_config(opts)?;
    std::fs::create_dir_all(&episodes_dir).map_err(io("create directory", &episodes_dir))?;
    clean_partials(&episodes_dir)?;

    let planned = Provenance::planned(&suite, &entries, opts)?;
    if opts.progress {
        eprintln!("{}", terminal_text(&planned.header()));
    }
    let pending: Vec<&SuiteEntry> = entries
        .iter()
        .filter(|e| !(opts.resume && reusable(&episode_dir(&opts.out, &e.id))))
        .collect();
    let skipped = entries.len() - pending.len();

    let results_path = opts.out.join(RESULTS_FILE);
    let results = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&results_path)
        .map_err(io("open", &results_path))?;
    let bar = if opts.progress {
        ProgressBar::with_draw_target(Some(entries.len() as u64), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{bar:30}] {pos}/{len} episodes, eta {eta} {msg}",
        )
        .map_err(|e| EvalError::Invalid(format!("progress template: {e}")))?
        .progress_chars("=> "),
    );
    bar.set_position(skipped as u64);
    let shared = Shared {
        opts,
        episodes_dir,
        results: Mutex::new(results),
        bar,
        planned: &planned,
        spent: Mutex::new((UsageReport::default(), 0)),
        pending: pending.len(),
    };
    let next = AtomicUsize::new(0);
    let failures: Mutex<Vec<EvalError>> = Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..opts.jobs.min(pending.len().max(1)) {
            scope.spawn(|| {
                loop {
                    let k = next.fetch_add(1, Ordering::SeqCst);
                    let Some(entry) = pending.get(k) else { break };
                    match shared.run_one(entry) {
                        Ok(rec) => shared.bar.set_message(format!(
                            "{} {}{}",
                            terminal_name(&rec.episode_id),
                            rec.failure_category,
                            shared.spend(&rec)
                        )),
                        Err(e) => {
                            if let Ok(mut f) = failures.lock() {
                                f.push(e);
                            }
                        }
                    }
                    shared.bar.inc(1);
                }
            });
        }
    });
    shared.bar.finish();
    // The gate's lock files mean nothing once every worker is gone.
    let _ = std::fs::remove_dir_all(opts.out.join(super::options::LLM_GATE_DIR));
    if let Some(e) = failures
        .into_inner()
        .ok()
        .and_then(|mut f| (!f.is_empty()).then(|| f.remove(0)))
    {
        return Err(e);
    }
    let records = collect_records(&opts.out, &entries, &planned)?;
    write_results(&opts.out, &records)?;
    let provenance = planned.clone().with_runs(&opts.out, &records);
    let summary = write_outputs(&opts.out, &records, provenance)?;
    Ok(EvalOutcome {
        out: opts.out.clone(),
        records,
        ran: pending.len(),
        skipped,
        summary,
    })
}
