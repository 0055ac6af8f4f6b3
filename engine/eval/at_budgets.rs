//! SR and OSR of one episode against the step budget, with the definitions of the table
//! (score::metrics): at budget B an episode ends after min(B, steps) steps; it succeeds only
//! if it stopped within B steps and ended within the success distance (strict), and it
//! oracle-succeeds if any position up to then, the start included, was within it. The goal
//! distance is the oracle's own (geodesic on the true map), rebuilt from the episode's
//! scenario.yaml and config.json and checked against the recorded flags, so at the step cap
//! the curve is the table. OSR >= SR at every budget follows from the definitions.

use std::path::Path;

use serde_json::Value;

use super::error::RebuildError;
use crate::python::PyWorld;
use crate::score::Oracle;
use crate::score::metrics::{
    EpisodeInput, GoalDistance, MetricsParams, Point, episode_metrics_with,
};
use crate::state::{HarnessConfig, Pose2};

/// (success, oracle success) of one episode at each budget.
pub type AtBudgets = Vec<(bool, bool)>;

/// Truncate the episode at each budget and score it with the metric definitions.
/// `input.trajectory[k]` is the position after step k (the start first).
pub fn at_budgets(input: &EpisodeInput, goal: &dyn GoalDistance, budgets: &[u64]) -> AtBudgets {
    let steps = input
        .steps
        .unwrap_or(input.trajectory.len().saturating_sub(1) as u64);
    let params = MetricsParams::default();
    budgets
        .iter()
        .map(|&b| {
            let keep = (b.min(steps) as usize + 1).min(input.trajectory.len());
            let cut = EpisodeInput {
                trajectory: input.trajectory[..keep].to_vec(),
                // STOP is the last step: it happened within the budget iff the run did.
                stopped: input.stopped && steps <= b,
                steps: Some(steps.min(b)),
                // nDTW is not plotted; an empty reference skips its cost.
                reference_path: Vec::new(),
                ..input.clone()
            };
            let m = episode_metrics_with(&cut, goal, &params);
            (m.success, m.oracle_success)
        })
        .collect()
}

/// When the per-step distances cannot be rebuilt: the recorded outcome from the episode's
/// last step on. Exact at the cap, a lower bound on OSR before it, never below SR.
pub fn at_budgets_recorded(success: bool, oracle: bool, steps: u64, budgets: &[u64]) -> AtBudgets {
    budgets
        .iter()
        .map(|&b| (success && steps <= b, (oracle || success) && steps <= b))
        .collect()
}

struct OracleDistance<'a>(&'a Oracle);

impl GoalDistance for OracleDistance<'_> {
    fn distance(&self, p: Point) -> f64 {
        self.0.goal_distance(Pose2::new(p[0], p[1], 0.0))
    }
}

fn num(m: &Value, key: &str) -> Option<f64> {
    match m.get(key)? {
        Value::Bool(b) => Some(f64::from(u8::from(*b))),
        v => v.as_f64(),
    }
}

fn flag(m: &Value, key: &str) -> bool {
    num(m, key) == Some(1.0)
}

fn point(v: &Value) -> Option<Point> {
    let a = v.as_array()?;
    let c = |i: usize| a.get(i).and_then(Value::as_f64);
    Some([c(0)?, c(1)?, c(2).unwrap_or(0.0)])
}

/// The episode's scoring input from its metrics.json (trajectory one point per step).
fn input_of(m: &Value) -> Result<EpisodeInput, RebuildError> {
    let steps = m
        .get("steps")
        .and_then(Value::as_u64)
        .ok_or(RebuildError::NoSteps)?;
    let trajectory: Vec<Point> = m
        .get("trajectory")
        .and_then(Value::as_array)
        .ok_or(RebuildError::NoTrajectory)?
        .iter()
        .map(point)
        .collect::<Option<_>>()
        .ok_or(RebuildError::BadTrajectory)?;
    if trajectory.len() as u64 != steps + 1 {
        return Err(RebuildError::TrajectoryLength {
            positions: trajectory.len(),
            steps,
        });
    }
    Ok(EpisodeInput {
        episode_id: String::new(),
        trajectory,
        reference_path: Vec::new(),
        goals: Vec::new(),
        shortest_path_length: num(m, "shortest_path_length").unwrap_or(0.0),
        success_distance: num(m, "success_distance").ok_or(RebuildError::NoSuccessDistance)?,
        stopped: flag(m, "stopped"),
        steps: Some(steps),
    })
}

/// The oracle the run scored with: the scenario copy and the configuration in the run folder.
fn oracle_of(dir: &Path) -> Result<Oracle, RebuildError> {
    let scenario =
        crate::scenario::load(dir.join("scenario.yaml")).map_err(RebuildError::Scenario)?;
    let cfg: HarnessConfig = match std::fs::read_to_string(dir.join("config.json")) {
        Ok(t) => serde_json::from_str(&t).map_err(RebuildError::Config)?,
        Err(_) => scenario.harness_config().clone(),
    };
    let sim = serde_json::to_value(&cfg.sim).map_err(RebuildError::WorldJson)?;
    let spec = scenario.world_json().map_err(RebuildError::WorldJson)?;
    let (_sensors, truth) =
        PyWorld::open(&spec, &scenario.start_json(), &sim).map_err(RebuildError::Oracle)?;
    Oracle::new(&truth, &scenario, &cfg).map_err(RebuildError::Oracle)
}

/// One episode (its run folder `dir`) at each budget, with the oracle's distance; `Err` says
/// why it could not be rebuilt exactly (the caller falls back to `at_budgets_recorded`).
pub fn episode_at_budgets(dir: &Path, budgets: &[u64]) -> Result<AtBudgets, RebuildError> {
    let text =
        std::fs::read_to_string(dir.join("metrics.json")).map_err(RebuildError::ReadMetrics)?;
    let m: Value = serde_json::from_str(&text).map_err(RebuildError::MetricsJson)?;
    let input = input_of(&m)?;
    let oracle = oracle_of(dir)?;
    let goal = OracleDistance(&oracle);
    let full = episode_metrics_with(&input, &goal, &MetricsParams::default());
    let (sr, osr) = (flag(&m, "success"), flag(&m, "oracle_success"));
    if full.success != sr || full.oracle_success != osr {
        return Err(RebuildError::Differs {
            rescored: full.success,
            rescored_oracle: full.oracle_success,
            recorded: sr,
            recorded_oracle: osr,
        });
    }
    Ok(at_budgets(&input, &goal, budgets))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::score::metrics::EuclideanToNearest;

    fn walk(n: usize) -> Vec<Point> {
        (0..=n).map(|k| [k as f64 * 0.25, 0.0, 0.0]).collect()
    }

    #[test]
    fn truncation_uses_the_metric_definitions() {
        // Walks 0.25 m per step along x towards a goal at x = 5; within 1 m (strict) from
        // x = 4.25 (step 17) on; passes the goal, then stops at step 30 (x = 7.5, 2.5 m off).
        let goal = EuclideanToNearest {
            goals: vec![[5.0, 0.0, 0.0]],
        };
        let input = EpisodeInput {
            episode_id: "a".into(),
            trajectory: walk(30),
            reference_path: vec![],
            goals: vec![],
            shortest_path_length: 5.0,
            success_distance: 1.0,
            stopped: true,
            steps: Some(30),
        };
        let got = at_budgets(&input, &goal, &[10, 16, 17, 29, 30, 40]);
        assert_eq!(
            got,
            vec![
                (false, false),
                (false, false),
                (false, true),
                (false, true),
                (false, true),
                (false, true)
            ]
        );
        // Stopping at step 18 (x = 4.5) succeeds from budget 18 on, not before.
        let stopped_near = EpisodeInput {
            trajectory: walk(18),
            steps: Some(18),
            ..input
        };
        let got = at_budgets(&stopped_near, &goal, &[17, 18, 50]);
        assert_eq!(got, vec![(false, true), (true, true), (true, true)]);
    }

    #[test]
    fn the_recorded_fallback_never_puts_osr_below_sr() {
        let got = at_budgets_recorded(true, false, 80, &[50, 100]);
        assert_eq!(got, vec![(false, false), (true, true)]);
    }

    #[test]
    fn a_folder_that_cannot_be_rebuilt_says_why() {
        let dir = std::env::temp_dir().join(format!("at-budgets-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let err = |metrics: &str| {
            std::fs::write(dir.join("metrics.json"), metrics).expect("metrics");
            episode_at_budgets(&dir, &[1])
                .expect_err("no rebuild")
                .to_string()
        };
        assert_eq!(
            err("{"),
            format!(
                "metrics.json: {}",
                serde_json::from_str::<Value>("{").unwrap_err()
            )
        );
        assert_eq!(err("{}"), "metrics.json has no step count");
        assert_eq!(
            err(r#"{"steps": 2, "trajectory": [[0, 0], [1, 0]]}"#),
            "trajectory has 2 positions for 2 steps (one per step expected)"
        );
        assert_eq!(
            err(r#"{"steps": 1, "trajectory": [[0, 0], [1, 0]]}"#),
            "metrics.json has no success_distance"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
