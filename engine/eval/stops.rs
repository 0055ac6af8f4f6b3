//! The stop checks over an evaluation: totals of the per-episode `stop_counts`, stop
//! precision (stops sent to the environment that succeed / all sent), and each episode's
//! counts, for summary.json.

use std::collections::BTreeMap;

use serde::Serialize;
use serde_json::Value;

use super::record::EpisodeRecord;

#[derive(Debug, Clone, Default, Serialize, PartialEq)]
pub struct EpisodeStops {
    pub episode_id: String,
    pub stop_requests: u64,
    pub rejections: BTreeMap<String, u64>,
    pub verifier_calls: u64,
    pub backtracks: u64,
    pub budget_auto_stops: u64,
}

#[derive(Debug, Clone, Default, Serialize, PartialEq)]
pub struct StopsSummary {
    pub stop_requests: u64,
    pub rejections: BTreeMap<String, u64>,
    pub verifier_calls: u64,
    pub backtracks: u64,
    pub budget_auto_stops: u64,
    /// Episodes that ended with a STOP sent to the environment (validated or not).
    pub accepted_stops: usize,
    pub accepted_successes: usize,
    /// accepted_successes / accepted_stops in %, NaN without stops.
    pub stop_precision_pct: f64,
    pub episodes: Vec<EpisodeStops>,
}

fn count(v: &Value, key: &str) -> u64 {
    v.get(key).and_then(Value::as_u64).unwrap_or(0)
}

pub fn stops_summary(records: &[EpisodeRecord]) -> StopsSummary {
    let mut s = StopsSummary::default();
    for r in records {
        let m = &r.metrics;
        if m.get("stopped").and_then(Value::as_bool) == Some(true) {
            s.accepted_stops += 1;
            if m.get("success").and_then(Value::as_f64).unwrap_or(0.0) >= 1.0 {
                s.accepted_successes += 1;
            }
        }
        let Some(c) = m.get("stop_counts") else {
            continue;
        };
        let mut e = EpisodeStops {
            episode_id: r.episode_id.clone(),
            stop_requests: count(c, "stop_requests"),
            verifier_calls: count(c, "verifier_calls"),
            backtracks: count(c, "backtracks"),
            budget_auto_stops: count(c, "budget_auto_stops"),
            ..EpisodeStops::default()
        };
        if let Some(obj) = c.get("rejections").and_then(Value::as_object) {
            for (k, v) in obj {
                let n = v.as_u64().unwrap_or(0);
                e.rejections.insert(k.clone(), n);
                *s.rejections.entry(k.clone()).or_default() += n;
            }
        }
        s.stop_requests += e.stop_requests;
        s.verifier_calls += e.verifier_calls;
        s.backtracks += e.backtracks;
        s.budget_auto_stops += e.budget_auto_stops;
        s.episodes.push(e);
    }
    s.stop_precision_pct = if s.accepted_stops > 0 {
        100.0 * s.accepted_successes as f64 / s.accepted_stops as f64
    } else {
        f64::NAN
    };
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn record(id: &str, stopped: bool, success: u8, counts: Option<Value>) -> EpisodeRecord {
        let mut m = json!({"stopped": stopped, "success": success});
        if let Some(c) = counts {
            m["stop_counts"] = c;
        }
        EpisodeRecord {
            episode_id: id.into(),
            family: "objectnav".into(),
            task_kind: "objectnav".into(),
            scenario: String::new(),
            scenario_sha256: String::new(),
            failure_category: String::new(),
            error: None,
            metrics: m,
        }
    }

    #[test]
    fn totals_and_precision_are_summed_over_episodes() {
        let a = json!({"stop_requests": 3, "rejections": {"stop_semantic_failed": 2},
                       "verifier_calls": 3, "backtracks": 1, "budget_auto_stops": 0});
        let b = json!({"stop_requests": 2, "rejections": {"stop_semantic_failed": 1, "stop_cooldown": 1},
                       "verifier_calls": 1, "backtracks": 0, "budget_auto_stops": 1});
        let s = stops_summary(&[
            record("a", true, 1, Some(a)),
            record("b", true, 0, Some(b)),
            record("c", false, 0, None),
            record("d", true, 1, None),
        ]);
        assert_eq!(s.stop_requests, 5);
        assert_eq!(s.rejections["stop_semantic_failed"], 3);
        assert_eq!(s.rejections["stop_cooldown"], 1);
        assert_eq!(
            (s.verifier_calls, s.backtracks, s.budget_auto_stops),
            (4, 1, 1)
        );
        assert_eq!((s.accepted_stops, s.accepted_successes), (3, 2));
        assert!((s.stop_precision_pct - 200.0 / 3.0).abs() < 1e-9);
        assert_eq!(s.episodes.len(), 2);
    }
}
