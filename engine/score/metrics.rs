//! Episode metrics with the VLN-CE / habitat-lab conventions (docs/design.md §5): PL, NE, oracle
//! NE, SR, OSR, SPL, steps, nDTW, SDTW, and their NaN-safe means.
//!
//! Conventions, each a place where implementations in the field differ:
//! - SR needs an explicit STOP and a strict `ne < success_distance`.
//! - OSR looks at every position *including the start*.
//! - SPL = S * l / max(l, PL), l the shortest-path (geodesic) start-goal distance and PL the
//!   summed Euclidean step lengths; when l = PL = 0 it is S (nothing to be inefficient about).
//! - nDTW = exp(-DTW(P, R) / (|R| * d)) with exact DTW over Euclidean point distances after
//!   consecutive duplicate positions are dropped from both P and R; d defaults to 3.0 m (the
//!   R2R success distance habitat normalises by) and is [`MetricsParams::ndtw_distance_m`].
//!   Without a reference path nDTW and SDTW are NaN (not defined), and means skip them.
//! - NE is measured by a [`GoalDistance`]: Euclidean to the nearest goal by default (for
//!   ObjectNav the nearest instance), geodesic when the runner plugs one in.

mod dtw;
mod file;

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

pub use dtw::{dedup_consecutive, dtw};
pub use file::{MetricsError, metrics_file, metrics_file_json, parse_episodes, report_json};

/// A position `[x, y, z]` in metres, world frame.
pub type Point = [f64; 3];

pub(crate) fn dist(a: Point, b: Point) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// Distance from a position to the episode's goal; the evaluator may plug in geodesic.
pub trait GoalDistance {
    fn distance(&self, p: Point) -> f64;
}

/// Straight-line distance to the nearest goal point (ObjectNav: nearest target instance).
/// Infinite with no goals, so nothing can succeed against an empty goal set.
#[derive(Debug, Clone, PartialEq)]
pub struct EuclideanToNearest {
    pub goals: Vec<Point>,
}

impl GoalDistance for EuclideanToNearest {
    fn distance(&self, p: Point) -> f64 {
        self.goals
            .iter()
            .map(|g| dist(p, *g))
            .fold(f64::INFINITY, f64::min)
    }
}

/// Knobs of the metric definitions.
#[derive(Debug, Clone, PartialEq)]
pub struct MetricsParams {
    /// Normalising distance of nDTW, metres (VLN-CE: 3.0).
    pub ndtw_distance_m: f64,
}

impl Default for MetricsParams {
    fn default() -> Self {
        Self {
            ndtw_distance_m: 3.0,
        }
    }
}

/// What one episode's metrics are computed from.
#[derive(Debug, Clone, PartialEq)]
pub struct EpisodeInput {
    pub episode_id: String,
    /// Every agent position, the start first.
    pub trajectory: Vec<Point>,
    /// Reference route for nDTW; empty when there is none.
    pub reference_path: Vec<Point>,
    pub goals: Vec<Point>,
    /// Geodesic start-goal distance l of SPL, metres.
    pub shortest_path_length: f64,
    pub success_distance: f64,
    /// Whether the episode ended with an accepted STOP.
    pub stopped: bool,
    /// Environment steps used; `None` means one per trajectory move (`len - 1`). Runs count
    /// rotations too, so they pass the real number.
    pub steps: Option<u64>,
}

/// One episode's metrics. `success` and `oracle_success` serialize as 0/1 so that means and
/// tables treat them like every other number.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeMetrics {
    pub episode_id: String,
    pub path_length: f64,
    pub ne: f64,
    pub oracle_ne: f64,
    #[serde(with = "flag")]
    pub success: bool,
    #[serde(with = "flag")]
    pub oracle_success: bool,
    pub spl: f64,
    pub steps: u64,
    pub ndtw: f64,
    pub sdtw: f64,
}

impl EpisodeMetrics {
    /// metrics.json's fields, in the shape serde gives them (tested below), built from the
    /// fields: a string and numbers (a non-finite one is null, as serde writes it), so no
    /// step can fail.
    pub fn to_json_map(&self) -> serde_json::Map<String, serde_json::Value> {
        use serde_json::Value;
        let mut m = serde_json::Map::new();
        m.insert("episode_id".into(), Value::String(self.episode_id.clone()));
        m.insert("path_length".into(), Value::from(self.path_length));
        m.insert("ne".into(), Value::from(self.ne));
        m.insert("oracle_ne".into(), Value::from(self.oracle_ne));
        m.insert("success".into(), Value::from(u8::from(self.success)));
        m.insert(
            "oracle_success".into(),
            Value::from(u8::from(self.oracle_success)),
        );
        m.insert("spl".into(), Value::from(self.spl));
        m.insert("steps".into(), Value::from(self.steps));
        m.insert("ndtw".into(), Value::from(self.ndtw));
        m.insert("sdtw".into(), Value::from(self.sdtw));
        m
    }
}

/// Metrics of one episode with the default Euclidean goal distance.
pub fn episode_metrics(input: &EpisodeInput, params: &MetricsParams) -> EpisodeMetrics {
    let goal = EuclideanToNearest {
        goals: input.goals.clone(),
    };
    episode_metrics_with(input, &goal, params)
}

/// Metrics of one episode with a caller-supplied goal distance (e.g. geodesic).
pub fn episode_metrics_with(
    input: &EpisodeInput,
    goal: &dyn GoalDistance,
    params: &MetricsParams,
) -> EpisodeMetrics {
    let trajectory = &input.trajectory;
    let path_length: f64 = trajectory.windows(2).map(|w| dist(w[0], w[1])).sum();
    let ne = trajectory
        .last()
        .map_or(f64::INFINITY, |p| goal.distance(*p));
    let oracle_ne = trajectory
        .iter()
        .map(|p| goal.distance(*p))
        .fold(f64::INFINITY, f64::min);
    let success = input.stopped && ne < input.success_distance;
    let oracle_success = oracle_ne < input.success_distance;
    let l = input.shortest_path_length;
    let denominator = l.max(path_length);
    let s = as_number(success);
    let spl = if denominator > 0.0 {
        s * l / denominator
    } else {
        s
    };
    let ndtw = ndtw(trajectory, &input.reference_path, params.ndtw_distance_m);
    let sdtw = if ndtw.is_finite() { s * ndtw } else { f64::NAN };
    let steps = input
        .steps
        .unwrap_or(trajectory.len().saturating_sub(1) as u64);
    EpisodeMetrics {
        episode_id: input.episode_id.clone(),
        path_length,
        ne,
        oracle_ne,
        success,
        oracle_success,
        spl,
        steps,
        ndtw,
        sdtw,
    }
}

/// exp(-DTW(P, R) / (|R| * d)) after dropping consecutive duplicates; NaN without a
/// reference or a trajectory.
pub fn ndtw(trajectory: &[Point], reference: &[Point], distance_m: f64) -> f64 {
    let p = dedup_consecutive(trajectory);
    let r = dedup_consecutive(reference);
    if p.is_empty() || r.is_empty() {
        return f64::NAN;
    }
    (-dtw(&p, &r) / (r.len() as f64 * distance_m)).exp()
}

/// Means over episodes, each key skipping non-finite values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    pub num_episodes: usize,
    pub mean: MeanMetrics,
    /// Per key, how many episodes had a non-finite value and were left out of its mean
    /// (e.g. `ndtw` without reference paths). Absent when nothing was skipped.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub skipped: BTreeMap<String, usize>,
}

/// Mean of each metric; NaN (JSON `null`) when no episode had a finite value for it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeanMetrics {
    pub path_length: f64,
    pub ne: f64,
    pub oracle_ne: f64,
    pub success: f64,
    pub oracle_success: f64,
    pub spl: f64,
    pub steps: f64,
    pub ndtw: f64,
    pub sdtw: f64,
}

pub fn summarize(episodes: &[EpisodeMetrics]) -> Summary {
    let mut skipped = BTreeMap::new();
    let mut mean_of = |key: &str, value: fn(&EpisodeMetrics) -> f64| {
        let (mut sum, mut n) = (0.0, 0usize);
        for v in episodes.iter().map(value) {
            if v.is_finite() {
                sum += v;
                n += 1;
            }
        }
        if n < episodes.len() {
            skipped.insert(key.to_string(), episodes.len() - n);
        }
        if n == 0 { f64::NAN } else { sum / n as f64 }
    };
    let mean = MeanMetrics {
        path_length: mean_of("path_length", |e| e.path_length),
        ne: mean_of("ne", |e| e.ne),
        oracle_ne: mean_of("oracle_ne", |e| e.oracle_ne),
        success: mean_of("success", |e| as_number(e.success)),
        oracle_success: mean_of("oracle_success", |e| as_number(e.oracle_success)),
        spl: mean_of("spl", |e| e.spl),
        steps: mean_of("steps", |e| e.steps as f64),
        ndtw: mean_of("ndtw", |e| e.ndtw),
        sdtw: mean_of("sdtw", |e| e.sdtw),
    };
    Summary {
        num_episodes: episodes.len(),
        mean,
        skipped,
    }
}

fn as_number(flag: bool) -> f64 {
    if flag { 1.0 } else { 0.0 }
}

/// Success flags as JSON 0/1 (habitat style); reading accepts 0/1 or true/false.
mod flag {
    use serde::{Deserialize, Deserializer, Serializer, de};

    pub fn serialize<S: Serializer>(value: &bool, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_u8(u8::from(*value))
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<bool, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Flag {
            Bool(bool),
            Number(f64),
        }
        match Flag::deserialize(d)? {
            Flag::Bool(b) => Ok(b),
            Flag::Number(0.0) => Ok(false),
            Flag::Number(1.0) => Ok(true),
            Flag::Number(n) => Err(de::Error::custom(format!("expected 0 or 1, got {n}"))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `to_json_map` is built by hand so it cannot fail; it must stay serde's shape, a
    /// non-finite number included.
    #[test]
    fn the_json_map_is_the_serde_shape() {
        let m = EpisodeMetrics {
            episode_id: "ep".into(),
            path_length: 3.5,
            ne: f64::INFINITY,
            oracle_ne: 0.25,
            success: false,
            oracle_success: true,
            spl: 0.0,
            steps: 71,
            ndtw: 0.8,
            sdtw: f64::NAN,
        };
        assert_eq!(
            serde_json::Value::Object(m.to_json_map()),
            serde_json::to_value(&m).unwrap()
        );
    }
}
