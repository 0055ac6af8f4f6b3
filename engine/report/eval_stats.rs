//! Numbers of the evaluation report, computed from the per-episode metrics.json
//! (ARCH.md schema): per-family means, the failure taxonomy, and SR/OSR as a
//! function of the step budget. Missing or non-finite values are skipped, so one
//! broken episode cannot turn a column into NaN.

use std::collections::BTreeMap;

use serde_json::Value;

#[derive(Debug, Clone)]
pub struct Episode {
    pub id: String,
    pub task_kind: String,
    pub metrics: Value,
}

impl Episode {
    pub fn num(&self, key: &str) -> Option<f64> {
        match self.metrics.get(key)? {
            Value::Bool(b) => Some(if *b { 1.0 } else { 0.0 }),
            v => v.as_f64().filter(|x| x.is_finite()),
        }
    }
    pub fn flag(&self, key: &str) -> bool {
        self.num(key).is_some_and(|v| v > 0.5)
    }
    pub fn steps(&self) -> Option<u64> {
        self.metrics.get("steps").and_then(Value::as_u64)
    }
    pub fn failure_category(&self) -> String {
        match self.metrics.get("failure_category") {
            Some(Value::String(s)) if !s.is_empty() && s != "none" => s.clone(),
            _ if self.flag("success") => "success".into(),
            _ => "uncategorised".into(),
        }
    }
}

/// Mean of the finite values of `key` over the episodes; None if there are none.
pub fn mean(eps: &[&Episode], key: &str) -> Option<f64> {
    let vals: Vec<f64> = eps.iter().filter_map(|e| e.num(key)).collect();
    (!vals.is_empty()).then(|| vals.iter().sum::<f64>() / vals.len() as f64)
}

pub const TABLE_KEYS: [(&str, &str); 6] = [
    ("SR", "success"),
    ("SPL", "spl"),
    ("OSR", "oracle_success"),
    ("NE", "ne"),
    ("nDTW", "ndtw"),
    ("SDTW", "sdtw"),
];

#[derive(Debug, Clone)]
pub struct FamilyRow {
    pub family: String,
    pub n: usize,
    /// Means in the order of `TABLE_KEYS`.
    pub values: Vec<Option<f64>>,
    pub gap: Option<f64>,
}

pub fn family_rows(eps: &[Episode]) -> Vec<FamilyRow> {
    let mut by: BTreeMap<&str, Vec<&Episode>> = BTreeMap::new();
    for e in eps {
        by.entry(e.task_kind.as_str()).or_default().push(e);
    }
    let mut rows: Vec<FamilyRow> = by.iter().map(|(f, list)| row(f, list)).collect();
    if by.len() > 1 {
        let all: Vec<&Episode> = eps.iter().collect();
        rows.push(row("all", &all));
    }
    rows
}

fn row(family: &str, eps: &[&Episode]) -> FamilyRow {
    let values: Vec<Option<f64>> = TABLE_KEYS.iter().map(|(_, k)| mean(eps, k)).collect();
    let gap = match (values[2], values[0]) {
        (Some(osr), Some(sr)) => Some(osr - sr),
        _ => None,
    };
    FamilyRow {
        family: family.to_string(),
        n: eps.len(),
        values,
        gap,
    }
}

/// Count of episodes per failure category, largest first (ties by name).
pub fn taxonomy(eps: &[Episode]) -> Vec<(String, usize)> {
    let mut counts: BTreeMap<String, usize> = BTreeMap::new();
    for e in eps {
        *counts.entry(e.failure_category()).or_default() += 1;
    }
    let mut v: Vec<(String, usize)> = counts.into_iter().collect();
    v.sort_by(|a, b| b.1.cmp(&a.1).then_with(|| a.0.cmp(&b.0)));
    v
}

fn xy(v: &Value) -> Option<[f64; 2]> {
    let arr = match v {
        Value::Array(a) => a,
        Value::Object(o) => o.get("at").or_else(|| o.get("position"))?.as_array()?,
        _ => return None,
    };
    let x = arr.first()?.as_f64()?;
    let y = arr.get(1)?.as_f64()?;
    (x.is_finite() && y.is_finite()).then_some([x, y])
}

/// First step index at which the recorded trajectory came within the success
/// distance of any goal (trajectory[0] is the start, trajectory[k] after step k).
/// Euclidean on the floor plane: the recorded oracle success uses geodesic distance,
/// which is never shorter, so this curve can only be at or above it.
pub fn first_oracle_step(e: &Episode) -> Option<usize> {
    let radius = e.num("success_distance")?;
    let goals: Vec<[f64; 2]> = e
        .metrics
        .get("goals")?
        .as_array()?
        .iter()
        .filter_map(xy)
        .collect();
    let traj = e.metrics.get("trajectory")?.as_array()?;
    traj.iter().position(|p| {
        xy(p).is_some_and(|p| {
            goals
                .iter()
                .any(|g| (p[0] - g[0]).hypot(p[1] - g[1]) < radius)
        })
    })
}

pub const BUDGET_STEP: u64 = 50;

/// Budgets 50, 100, ... up to the largest episode length (rounded up to 50).
pub fn budgets(eps: &[Episode]) -> Vec<u64> {
    let max = eps
        .iter()
        .filter_map(Episode::steps)
        .max()
        .unwrap_or(0)
        .max(BUDGET_STEP);
    let top = max.div_ceil(BUDGET_STEP) * BUDGET_STEP;
    (1..=top / BUDGET_STEP).map(|k| k * BUDGET_STEP).collect()
}

/// SR and OSR at each budget: success counts at budget B if the episode succeeded
/// within B steps; oracle success if the trajectory got within the success distance
/// during the first B steps.
pub fn budget_curve(eps: &[&Episode], budgets: &[u64]) -> (Vec<f64>, Vec<f64>) {
    let n = eps.len().max(1) as f64;
    let first: Vec<Option<usize>> = eps.iter().map(|e| first_oracle_step(e)).collect();
    let mut sr = Vec::with_capacity(budgets.len());
    let mut osr = Vec::with_capacity(budgets.len());
    for &b in budgets {
        let s = eps
            .iter()
            .filter(|e| e.flag("success") && e.steps().is_some_and(|st| st <= b))
            .count();
        let o = first
            .iter()
            .filter(|f| f.is_some_and(|k| k as u64 <= b))
            .count();
        sr.push(s as f64 / n);
        osr.push(o as f64 / n);
    }
    (sr, osr)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn ep(id: &str, kind: &str, m: Value) -> Episode {
        Episode {
            id: id.into(),
            task_kind: kind.into(),
            metrics: m,
        }
    }

    #[test]
    fn budget_curve_counts_success_and_oracle_by_step() {
        // Reaches the goal region at step 3 (x = 3.0, goal at 4.0, radius 1.1) and
        // stops at step 120.
        let a = ep(
            "a",
            "objectnav",
            json!({"success": true, "steps": 120, "success_distance": 1.1,
            "goals": [[4.0, 0.0]], "trajectory": [[0,0,0],[1,0,0],[2,0,0],[3,0,0]]}),
        );
        // Never gets close, never succeeds.
        let b = ep(
            "b",
            "objectnav",
            json!({"success": false, "steps": 60, "success_distance": 1.0,
            "goals": [{"at": [10.0, 10.0]}], "trajectory": [[0,0,0],[1,0,0]]}),
        );
        let eps = vec![a, b];
        let bs = budgets(&eps);
        assert_eq!(bs, vec![50, 100, 150]);
        let refs: Vec<&Episode> = eps.iter().collect();
        let (sr, osr) = budget_curve(&refs, &bs);
        assert_eq!(sr, vec![0.0, 0.0, 0.5]);
        assert_eq!(osr, vec![0.5, 0.5, 0.5]);
        assert_eq!(first_oracle_step(&eps[0]), Some(3));
    }

    #[test]
    fn family_means_skip_missing_values_and_compute_gap() {
        let eps = vec![
            ep(
                "a",
                "instruction",
                json!({"success": true, "oracle_success": true, "spl": 0.5, "ne": 1.0}),
            ),
            ep(
                "b",
                "instruction",
                json!({"success": false, "oracle_success": true, "spl": null, "ne": 3.0}),
            ),
            ep(
                "c",
                "objectnav",
                json!({"success": false, "oracle_success": false, "failure_category": "never_stopped"}),
            ),
        ];
        let rows = family_rows(&eps);
        assert_eq!(rows.len(), 3);
        let ins = &rows[0];
        assert_eq!(ins.family, "instruction");
        assert_eq!(ins.values[0], Some(0.5));
        assert_eq!(ins.values[1], Some(0.5));
        assert_eq!(ins.values[3], Some(2.0));
        assert_eq!(ins.values[4], None);
        assert_eq!(ins.gap, Some(0.5));
        assert_eq!(rows[2].family, "all");
        assert_eq!(rows[2].n, 3);
        let tax = taxonomy(&eps);
        assert_eq!(
            tax,
            vec![
                ("never_stopped".to_string(), 1),
                ("success".to_string(), 1),
                ("uncategorised".to_string(), 1)
            ]
        );
    }
}
