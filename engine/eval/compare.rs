//! `harnessvln compare RUN_A RUN_B`: what changed between two runs of the same episodes —
//! after a prompt or script edit, a model swap, a flag. Works on two episode run folders or
//! two eval folders: per episode the outcome change, the SR/SPL deltas, and the first
//! decision where the two runs part (decision lines of events.jsonl compared by tool, args
//! and feedback status). Two eval folders also get a paired test on success (exact
//! McNemar) and paired-bootstrap intervals of the SR and SPL differences (`uncertainty`).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Serialize;
use serde_json::Value;

use super::error::{EvalError, Result};
use super::lenient::num;
use super::merge::read_results;
use super::options::{RESULTS_FILE, episode_dir};
use super::paired_text::paired_text;
use super::record::{METRICS_FILE, read_metrics};
use super::uncertainty::{Pair, PairedTest, paired_test};
use crate::record::DecisionLine;
use crate::record::untrusted::{is_real_dir, read_record_text};

const EVENTS_FILE: &str = "events.jsonl";

/// What two decisions are compared by.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DecisionKey {
    pub tool: Option<String>,
    /// None when the line has no args (null or absent: both read as None).
    pub args: Option<Value>,
    /// The tool's feedback status (`ok`, `failed`...), None without feedback.
    pub status: Option<String>,
}

/// The first decision at which two runs of one episode differ; a side is None when that
/// run had already ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Divergence {
    pub decision: u32,
    pub a: Option<DecisionKey>,
    pub b: Option<DecisionKey>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Outcome {
    pub success: f64,
    pub spl: f64,
    pub failure_category: String,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EpisodeComparison {
    pub episode_id: String,
    pub a: Outcome,
    pub b: Outcome,
    /// Success or failure category differ.
    pub outcome_changed: bool,
    /// None when the decisions agree, or when they could not be compared (see
    /// `decisions_not_compared`).
    pub first_divergence: Option<Divergence>,
    /// Why the decisions were not compared (a run's events.jsonl or episode folder is
    /// missing or was refused); None when they were.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub decisions_not_compared: Option<String>,
    /// The planner requests compared call by call (see `divergence`); None when neither
    /// run has a transcript.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub requests: Option<super::divergence::RequestComparison>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Delta {
    pub a: f64,
    pub b: f64,
    pub delta: f64,
}

impl Delta {
    fn of(a: f64, b: f64) -> Delta {
        Delta { a, b, delta: b - a }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    pub a: PathBuf,
    pub b: PathBuf,
    /// `episode` (two run folders) or `eval` (two eval folders).
    pub kind: &'static str,
    /// Means over the episodes both runs hold.
    pub sr: Delta,
    pub spl: Delta,
    pub episodes: Vec<EpisodeComparison>,
    pub only_in_a: Vec<String>,
    pub only_in_b: Vec<String>,
    /// Two eval folders: the paired statistics over the episodes both hold.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub paired: Option<PairedTest>,
}

fn is_episode_folder(dir: &Path) -> bool {
    dir.join(METRICS_FILE).is_file() && dir.join(EVENTS_FILE).is_file()
}

fn is_eval_folder(dir: &Path) -> bool {
    dir.join(RESULTS_FILE).is_file()
}

fn outcome(metrics: &Value, category: &str) -> Outcome {
    Outcome {
        success: num(metrics, "success"),
        spl: num(metrics, "spl"),
        failure_category: category.to_string(),
    }
}

/// The decision keys of a run folder's events.jsonl; a line that is not a decision line is
/// an error naming file and line.
pub fn decision_keys(run: &Path) -> Result<Vec<DecisionKey>> {
    let path = run.join(EVENTS_FILE);
    let text = read_record_text(&path)?;
    let mut keys = Vec::new();
    for (n, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let d: DecisionLine = serde_json::from_str(line).map_err(|e| EvalError::RunFolder {
            path: path.clone(),
            detail: format!("line {}: not a decision line: {e}", n + 1),
        })?;
        let status = d.feedback.as_ref().and_then(|f| {
            serde_json::to_value(f.status)
                .ok()
                .and_then(|v| v.as_str().map(str::to_string))
        });
        keys.push(DecisionKey {
            tool: d.tool,
            args: d.args,
            status,
        });
    }
    Ok(keys)
}

/// The first index at which the two decision sequences differ (decisions count from 1).
pub fn first_divergence(a: &[DecisionKey], b: &[DecisionKey]) -> Option<Divergence> {
    let n = a.len().max(b.len());
    (0..n).find(|&i| a.get(i) != b.get(i)).map(|i| Divergence {
        decision: i as u32 + 1,
        a: a.get(i).cloned(),
        b: b.get(i).cloned(),
    })
}

/// The first divergence of two runs, or why their decisions cannot be compared: a run
/// without an event log (or whose log was refused) is never reported as "same decisions".
type Decisions = std::result::Result<Option<Divergence>, String>;

fn divergence_of(a: &Path, b: &Path) -> Result<Decisions> {
    let keys = |side: &str, dir: &Path| -> Result<std::result::Result<Vec<DecisionKey>, String>> {
        if !is_real_dir(dir) {
            let what = if dir.is_symlink() {
                "is a symlink (not followed)"
            } else {
                "is missing"
            };
            return Ok(Err(format!(
                "{side}'s episode folder {what} ({})",
                dir.display()
            )));
        }
        match decision_keys(dir) {
            Ok(k) => Ok(Ok(k)),
            Err(EvalError::Untrusted(e)) if e.is_not_found() => Ok(Err(format!(
                "{side} has no {EVENTS_FILE} ({})",
                dir.join(EVENTS_FILE).display()
            ))),
            Err(EvalError::Untrusted(e)) => Ok(Err(format!("{side}: {e}"))),
            Err(e) => Err(e),
        }
    };
    let (ka, kb) = (keys("A", a)?, keys("B", b)?);
    Ok(match (ka, kb) {
        (Ok(ka), Ok(kb)) => Ok(first_divergence(&ka, &kb)),
        (Err(e), Ok(_)) | (Ok(_), Err(e)) => Err(e),
        (Err(ea), Err(eb)) => Err(format!("{ea}; {eb}")),
    })
}

fn episode(id: String, a: Outcome, b: Outcome, decisions: Decisions) -> EpisodeComparison {
    let (first, not_compared) = match decisions {
        Ok(first) => (first, None),
        Err(why) => (None, Some(why)),
    };
    let outcome_changed = a.failure_category != b.failure_category
        || (a.success.is_finite() && b.success.is_finite() && a.success != b.success);
    EpisodeComparison {
        episode_id: id,
        a,
        b,
        outcome_changed,
        first_divergence: first,
        decisions_not_compared: not_compared,
        requests: None,
    }
}

fn mean(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v
        .filter(|x| x.is_finite())
        .fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    if n == 0 { f64::NAN } else { s / n as f64 }
}

/// Compare two episode run folders or two eval folders.
pub fn compare(a: &Path, b: &Path) -> Result<Comparison> {
    let (episodes, only_in_a, only_in_b, kind) = if is_episode_folder(a) && is_episode_folder(b) {
        let category = |m: &Value| {
            m.get("failure_category")
                .and_then(Value::as_str)
                .unwrap_or("unknown")
                .to_string()
        };
        let (ma, mb) = (read_metrics(a)?, read_metrics(b)?);
        let id = ma
            .get("episode_id")
            .and_then(Value::as_str)
            .unwrap_or("episode")
            .to_string();
        let mut e = episode(
            id,
            outcome(&ma, &category(&ma)),
            outcome(&mb, &category(&mb)),
            divergence_of(a, b)?,
        );
        e.requests = super::divergence::compare_requests(a, b);
        (vec![e], Vec::new(), Vec::new(), "episode")
    } else if is_eval_folder(a) && is_eval_folder(b) {
        let index = |dir: &Path| -> Result<BTreeMap<String, super::EpisodeRecord>> {
            Ok(read_results(dir)?
                .into_iter()
                .map(|r| (r.episode_id.clone(), r))
                .collect())
        };
        let (ra, rb) = (index(a)?, index(b)?);
        let mut episodes = Vec::new();
        for (id, x) in &ra {
            let Some(y) = rb.get(id) else { continue };
            let (da, db) = (episode_dir(a, id), episode_dir(b, id));
            let mut e = episode(
                id.clone(),
                outcome(&x.metrics, &x.failure_category),
                outcome(&y.metrics, &y.failure_category),
                divergence_of(&da, &db)?,
            );
            e.requests = super::divergence::compare_requests(&da, &db);
            episodes.push(e);
        }
        let only = |x: &BTreeMap<String, _>, y: &BTreeMap<String, super::EpisodeRecord>| {
            x.keys().filter(|k| !y.contains_key(*k)).cloned().collect()
        };
        (episodes, only(&ra, &rb), only(&rb, &ra), "eval")
    } else {
        let what = |d: &Path| {
            if is_episode_folder(d) {
                "an episode run folder"
            } else if is_eval_folder(d) {
                "an eval folder"
            } else {
                "neither an episode run folder (metrics.json, events.jsonl) nor an eval folder (results.jsonl)"
            }
        };
        return Err(EvalError::Invalid(format!(
            "compare: {} is {} and {} is {}; compare two of a kind",
            a.display(),
            what(a),
            b.display(),
            what(b)
        )));
    };
    let sr = Delta::of(
        mean(episodes.iter().map(|e| e.a.success)),
        mean(episodes.iter().map(|e| e.b.success)),
    );
    let spl = Delta::of(
        mean(episodes.iter().map(|e| e.a.spl)),
        mean(episodes.iter().map(|e| e.b.spl)),
    );
    let paired = (kind == "eval").then(|| {
        paired_test(episodes.iter().map(|e| Pair {
            episode_id: &e.episode_id,
            a_success: e.a.success,
            b_success: e.b.success,
            a_spl: e.a.spl,
            b_spl: e.b.spl,
        }))
    });
    Ok(Comparison {
        a: a.to_path_buf(),
        b: b.to_path_buf(),
        kind,
        sr,
        spl,
        paired,
        episodes,
        only_in_a,
        only_in_b,
    })
}

fn pct(v: f64) -> String {
    if v.is_finite() {
        format!("{:.1}", 100.0 * v)
    } else {
        "-".into()
    }
}

fn key_text(k: &Option<DecisionKey>) -> String {
    match k {
        None => "(run ended)".into(),
        Some(k) => format!(
            "{} {} -> {}",
            k.tool.as_deref().unwrap_or("(no tool)"),
            k.args
                .as_ref()
                .map_or_else(|| "null".into(), Value::to_string),
            k.status.as_deref().unwrap_or("no feedback")
        ),
    }
}

impl Comparison {
    /// The report for a terminal: deltas, then changed episodes, then where runs part.
    pub fn text(&self) -> String {
        let mut t = format!(
            "compare {} (A) with {} (B): {} episode(s) in both\n",
            self.a.display(),
            self.b.display(),
            self.episodes.len()
        );
        t.push_str(&format!(
            "SR {} -> {} ({:+.1} points); SPL {} -> {} ({:+.1} points)\n",
            pct(self.sr.a),
            pct(self.sr.b),
            100.0 * self.sr.delta,
            pct(self.spl.a),
            pct(self.spl.b),
            100.0 * self.spl.delta
        ));
        if let Some(p) = &self.paired {
            t.push_str(&paired_text(p, self.only_in_a.len(), self.only_in_b.len()));
        }
        for e in &self.episodes {
            let head = if e.outcome_changed {
                format!(
                    "{}: {} -> {} (SPL {:.2} -> {:.2})",
                    e.episode_id, e.a.failure_category, e.b.failure_category, e.a.spl, e.b.spl
                )
            } else {
                format!(
                    "{}: {} in both (SPL {:.2} -> {:.2})",
                    e.episode_id, e.a.failure_category, e.a.spl, e.b.spl
                )
            };
            t.push_str(&head);
            match &e.first_divergence {
                Some(d) => t.push_str(&format!(
                    "; first divergence at decision {}:\n    A: {}\n    B: {}\n",
                    d.decision,
                    key_text(&d.a),
                    key_text(&d.b)
                )),
                None => match &e.decisions_not_compared {
                    Some(why) => t.push_str(&format!("; decisions not compared: {why}\n")),
                    None => t.push_str("; same decisions\n"),
                },
            }
            if let Some(r) = &e.requests {
                t.push_str(&format!("    {}\n", r.text()));
            }
        }
        for (side, ids) in [("A", &self.only_in_a), ("B", &self.only_in_b)] {
            if !ids.is_empty() {
                t.push_str(&format!("only in {side}: {}\n", ids.join(", ")));
            }
        }
        t
    }
}
