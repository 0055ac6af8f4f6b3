//! One evaluated episode as eval sees it: the run folder's `metrics.json` (ARCH.md schema),
//! read leniently (a missing or `null` number is NaN, so aggregation stays NaN-safe), plus the
//! family and provenance eval adds. This is also the line format of `results.jsonl`.

use std::path::Path;

use serde::{Deserialize, Serialize};
use serde_json::Value;

use super::error::{EvalError, Result};
use super::lenient::{flag, num};
use super::taxonomy::{self, Category};
use crate::record::untrusted::read_record_text;
use crate::score::metrics::EpisodeMetrics;

pub const METRICS_FILE: &str = "metrics.json";
pub const RUN_FILE: &str = "run.json";

/// The keys a `metrics.json` must have to count as a finished episode.
const REQUIRED: &[&str] = &["episode_id", "success", "steps", "ne"];

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeRecord {
    pub episode_id: String,
    pub family: String,
    pub task_kind: String,
    pub scenario: String,
    pub scenario_sha256: String,
    pub failure_category: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// The run's metrics.json without its trajectory (kept in the episode folder).
    pub metrics: Value,
}

impl EpisodeRecord {
    pub fn metrics(&self) -> EpisodeMetrics {
        let m = &self.metrics;
        EpisodeMetrics {
            episode_id: self.episode_id.clone(),
            path_length: num(m, "path_length"),
            ne: num(m, "ne"),
            oracle_ne: num(m, "oracle_ne"),
            success: flag(m, "success"),
            oracle_success: flag(m, "oracle_success"),
            spl: num(m, "spl"),
            steps: num(m, "steps").max(0.0) as u64,
            ndtw: num(m, "ndtw"),
            sdtw: num(m, "sdtw"),
        }
    }

    pub fn steps(&self) -> f64 {
        num(&self.metrics, "steps")
    }

    pub fn rotation_steps(&self) -> f64 {
        num(&self.metrics, "rotation_steps")
    }

    pub fn timing(&self, key: &str) -> f64 {
        self.metrics.get("timing").map_or(f64::NAN, |t| num(t, key))
    }

    /// Names of the benchmark protocols this episode was scored by (metrics.json
    /// `protocols`), in file order.
    pub fn protocol_names(&self) -> Vec<String> {
        self.metrics
            .get("protocols")
            .and_then(Value::as_object)
            .map(|o| o.keys().cloned().collect())
            .unwrap_or_default()
    }

    /// One protocol's numbers (`success`, `spl`, `ne`, ...), if the episode was scored by it.
    pub fn protocol(&self, name: &str) -> Option<&Value> {
        self.metrics.get("protocols").and_then(|p| p.get(name))
    }

    /// The planner's usage (metrics.json `usage`); None for a heuristic run.
    pub fn usage(&self) -> Option<crate::planner::UsageReport> {
        serde_json::from_value(self.metrics.get("usage")?.clone()).ok()
    }

    /// Frames of a kind (`observation`, `map_depth`) the episode rendered.
    pub fn frames(&self, kind: &str) -> f64 {
        self.metrics
            .pointer("/timing/frames")
            .map_or(f64::NAN, |f| num(f, kind))
    }

    /// The renderer that drew the observation frames, if recorded.
    pub fn renderer(&self) -> Option<String> {
        self.metrics
            .pointer("/timing/renderer")
            .and_then(Value::as_str)
            .map(str::to_string)
    }

    pub fn category(&self) -> Category {
        Category::parse(&self.failure_category)
    }

    /// What must agree for two records of one episode to be "the same result": everything
    /// but wall-clock timing and what the planner calls cost (latencies, retries).
    pub fn comparable(&self) -> Value {
        let mut m = self.metrics.clone();
        if let Some(obj) = m.as_object_mut() {
            obj.remove("timing");
            obj.remove("usage");
        }
        serde_json::json!({
            "episode_id": self.episode_id, "family": self.family, "task_kind": self.task_kind,
            "scenario_sha256": self.scenario_sha256, "failure_category": self.failure_category,
            "error": self.error, "metrics": m,
        })
    }
}

/// Whether `dir/metrics.json` is a finished episode (parses and has the required keys).
pub fn is_complete(dir: &Path) -> bool {
    read_metrics(dir).is_ok()
}

pub fn read_metrics(dir: &Path) -> Result<Value> {
    let path = dir.join(METRICS_FILE);
    let text = read_record_text(&path).map_err(EvalError::Untrusted)?;
    let v: Value = serde_json::from_str(&text).map_err(|cause| EvalError::Json {
        path: path.clone(),
        cause,
    })?;
    let missing: Vec<&str> = REQUIRED
        .iter()
        .copied()
        .filter(|k| v.get(k).is_none())
        .collect();
    if !v.is_object() || !missing.is_empty() {
        return Err(EvalError::RunFolder {
            path,
            detail: format!("metrics.json lacks {}", missing.join(", ")),
        });
    }
    check_metric_ranges(&v).map_err(|e| EvalError::RunFolder {
        path,
        detail: e.to_string(),
    })?;
    Ok(v)
}

/// Outcome keys: `true`/`false`, 0 or 1 (or absent/`null`).
const FLAGS: &[&str] = &["success", "oracle_success", "stopped"];
/// Rates in [0, 1] (or absent/`null`, an undefined value).
const RATES: &[&str] = &["spl", "ndtw", "sdtw"];
/// Non-negative quantities (or absent/`null`).
const AMOUNTS: &[&str] = &[
    "steps",
    "ne",
    "oracle_ne",
    "path_length",
    "rotation_steps",
    "shortest_path_length",
];

/// A metric outside its range: the key, the value read and what it must be.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{key} is {value}, {expected}")]
pub struct MetricOutOfRange {
    pub key: &'static str,
    pub value: Value,
    pub expected: String,
}

/// Whether the numbers of a metrics object are in range, so a hand-edited or corrupted
/// `success: 5` cannot become an SR of 500 %. `Err` names the key and its value.
pub fn check_metric_ranges(m: &Value) -> std::result::Result<(), MetricOutOfRange> {
    let value = |k: &str| m.get(k).filter(|v| !v.is_null());
    for k in FLAGS {
        match value(k) {
            None | Some(Value::Bool(_)) => {}
            Some(Value::Number(n)) if matches!(n.as_f64(), Some(x) if x == 0.0 || x == 1.0) => {}
            Some(v) => {
                return Err(MetricOutOfRange {
                    key: k,
                    value: v.clone(),
                    expected: "not true/false, 0 or 1".into(),
                });
            }
        }
    }
    for (keys, lo, hi) in [(RATES, 0.0, 1.0), (AMOUNTS, 0.0, f64::INFINITY)] {
        for k in keys {
            match value(k) {
                None => {}
                Some(Value::Number(n))
                    if n.as_f64()
                        .is_some_and(|x| x.is_finite() && x >= lo - 1e-9 && x <= hi + 1e-9) => {}
                Some(v) => {
                    return Err(MetricOutOfRange {
                        key: k,
                        value: v.clone(),
                        expected: format!("not a number in [{lo}, {hi}]"),
                    });
                }
            }
        }
    }
    Ok(())
}

/// `run.json`'s step cap, if the run wrote one.
pub fn run_max_steps(dir: &Path) -> Option<f64> {
    let text = read_record_text(&dir.join(RUN_FILE)).ok()?;
    let v: Value = serde_json::from_str(&text).ok()?;
    let n = num(&v, "max_steps");
    n.is_finite().then_some(n)
}

/// Identity of the episode as the suite knows it.
#[derive(Debug, Clone)]
pub struct EpisodeMeta<'a> {
    pub id: &'a str,
    pub family: &'a str,
    pub task_kind: &'a str,
    pub scenario: &'a str,
    pub sha256: &'a str,
}

/// A record from a finished run folder; the failure category comes from the run, else is
/// derived from the metrics (taxonomy).
pub fn from_run_folder(
    dir: &Path,
    meta: &EpisodeMeta<'_>,
    max_steps_hint: Option<f64>,
) -> Result<EpisodeRecord> {
    let mut metrics = read_metrics(dir)?;
    let max_steps = run_max_steps(dir).or(max_steps_hint);
    let category = taxonomy::classify(&metrics, max_steps);
    if let Some(obj) = metrics.as_object_mut() {
        obj.remove("trajectory");
    }
    let error = metrics
        .get("error")
        .and_then(Value::as_str)
        .map(str::to_string);
    Ok(EpisodeRecord {
        episode_id: meta.id.to_string(),
        family: meta.family.to_string(),
        task_kind: metrics
            .get("task_kind")
            .and_then(Value::as_str)
            .unwrap_or(meta.task_kind)
            .to_string(),
        scenario: meta.scenario.to_string(),
        scenario_sha256: meta.sha256.to_string(),
        failure_category: category.as_str().to_string(),
        error,
        metrics,
    })
}
