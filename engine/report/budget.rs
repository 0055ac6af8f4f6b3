//! SR and OSR against the step budget, with the definitions of the table (score::metrics):
//! at budget B an episode ends after min(B, steps) steps; it succeeds only if it stopped
//! within B steps and ended within the success distance (strict), and it oracle-succeeds if
//! any position up to then, the start included, was within it. The goal distance is the
//! oracle's own (geodesic on the true map), rebuilt from the episode's scenario.yaml and
//! config.json and checked against the recorded flags, so at the step cap the curve is the
//! table. OSR >= SR at every budget follows from the definitions.

use std::path::Path;

use serde_json::Value;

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

/// Budgets every `step` up to the cap, the cap itself last.
pub fn budgets(cap: u64) -> Vec<u64> {
    let cap = cap.max(1);
    let step = if cap >= 200 {
        50
    } else {
        cap.div_ceil(4).max(1)
    };
    let mut out: Vec<u64> = (1..).map(|k| k * step).take_while(|&b| b < cap).collect();
    out.push(cap);
    out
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
fn input_of(m: &Value) -> Result<EpisodeInput, String> {
    let steps = m
        .get("steps")
        .and_then(Value::as_u64)
        .ok_or("metrics.json has no step count")?;
    let trajectory: Vec<Point> = m
        .get("trajectory")
        .and_then(Value::as_array)
        .ok_or("metrics.json has no trajectory")?
        .iter()
        .map(point)
        .collect::<Option<_>>()
        .ok_or("trajectory is not a list of [x, y(, z)]")?;
    if trajectory.len() as u64 != steps + 1 {
        return Err(format!(
            "trajectory has {} positions for {steps} steps (one per step expected)",
            trajectory.len()
        ));
    }
    Ok(EpisodeInput {
        episode_id: String::new(),
        trajectory,
        reference_path: Vec::new(),
        goals: Vec::new(),
        shortest_path_length: num(m, "shortest_path_length").unwrap_or(0.0),
        success_distance: num(m, "success_distance")
            .ok_or("metrics.json has no success_distance")?,
        stopped: flag(m, "stopped"),
        steps: Some(steps),
    })
}

/// The oracle the run scored with: the scenario copy and the configuration in the run folder.
fn oracle_of(dir: &Path) -> Result<Oracle, String> {
    let scenario = crate::scenario::load(dir.join("scenario.yaml")).map_err(|e| e.to_string())?;
    let cfg: HarnessConfig = match std::fs::read_to_string(dir.join("config.json")) {
        Ok(t) => serde_json::from_str(&t).map_err(|e| format!("config.json: {e}"))?,
        Err(_) => scenario.harness_config().clone(),
    };
    let sim = serde_json::to_value(&cfg.sim).map_err(|e| e.to_string())?;
    let spec = scenario.world_json().map_err(|e| e.to_string())?;
    let (_sensors, truth) =
        PyWorld::open(&spec, &scenario.start_json(), &sim).map_err(|e| e.to_string())?;
    Oracle::new(&truth, &scenario, &cfg).map_err(|e| e.to_string())
}

/// One episode at each budget, with the oracle's distance; `Err` says why it could not be
/// rebuilt exactly (the caller falls back to `at_budgets_recorded`).
pub fn episode_at_budgets(dir: &Path, budgets: &[u64]) -> Result<AtBudgets, String> {
    let text = std::fs::read_to_string(dir.join("metrics.json")).map_err(|e| e.to_string())?;
    let m: Value = serde_json::from_str(&text).map_err(|e| format!("metrics.json: {e}"))?;
    let input = input_of(&m)?;
    let oracle = oracle_of(dir)?;
    let goal = OracleDistance(&oracle);
    let full = episode_metrics_with(&input, &goal, &MetricsParams::default());
    let (sr, osr) = (flag(&m, "success"), flag(&m, "oracle_success"));
    if full.success != sr || full.oracle_success != osr {
        return Err(format!(
            "rescored success {}/oracle {} differs from the recorded {sr}/{osr}",
            full.success, full.oracle_success
        ));
    }
    Ok(at_budgets(&input, &goal, budgets))
}

/// SR and OSR of one family at each budget.
#[derive(Debug, Clone, PartialEq)]
pub struct FamilyCurve {
    pub family: String,
    pub episodes: usize,
    pub sr: Vec<f64>,
    pub osr: Vec<f64>,
}

/// Mean over the episodes of each family (and of all of them, last) at each budget.
pub fn family_curves(episodes: &[(String, AtBudgets)], n_budgets: usize) -> Vec<FamilyCurve> {
    let mut families: Vec<&str> = episodes.iter().map(|(f, _)| f.as_str()).collect();
    families.sort_unstable();
    families.dedup();
    let curve = |name: &str, list: Vec<&AtBudgets>| {
        let n = list.len().max(1) as f64;
        let rate = |pick: fn(&(bool, bool)) -> bool| -> Vec<f64> {
            (0..n_budgets)
                .map(|i| list.iter().filter(|e| e.get(i).is_some_and(pick)).count() as f64 / n)
                .collect()
        };
        FamilyCurve {
            family: name.to_string(),
            episodes: list.len(),
            sr: rate(|x| x.0),
            osr: rate(|x| x.1),
        }
    };
    let mut out: Vec<FamilyCurve> = families
        .iter()
        .map(|f| {
            curve(
                f,
                episodes
                    .iter()
                    .filter(|(g, _)| g == f)
                    .map(|(_, a)| a)
                    .collect(),
            )
        })
        .collect();
    out.push(curve("all", episodes.iter().map(|(_, a)| a).collect()));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::score::metrics::EuclideanToNearest;

    fn walk(n: usize) -> Vec<Point> {
        (0..=n).map(|k| [k as f64 * 0.25, 0.0, 0.0]).collect()
    }

    #[test]
    fn budgets_end_at_the_cap() {
        assert_eq!(
            budgets(500),
            vec![50, 100, 150, 200, 250, 300, 350, 400, 450, 500]
        );
        assert_eq!(budgets(120), vec![30, 60, 90, 120]);
        assert_eq!(budgets(3), vec![1, 2, 3]);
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
}
