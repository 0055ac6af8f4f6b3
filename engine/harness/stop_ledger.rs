//! What the stop checks learned during the episode: counts for the episode's metrics, when
//! the last stop was rejected (cooldown) and which look-alikes the verifier refused, so the
//! agent does not go back to them.

use std::collections::BTreeMap;

use serde::Serialize;

use super::targets::same_object;

/// A grounded object the verifier said is not the target (entity-level reflection).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NotTarget {
    pub query: String,
    pub position: [f64; 2],
    pub entity_id: Option<String>,
    pub step: u32,
}

/// Per-episode stop counters, written into metrics.json as `stop_counts`.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct StopCounts {
    pub stop_requests: u32,
    pub rejections: BTreeMap<String, u32>,
    pub verifier_calls: u32,
    pub backtracks: u32,
    pub budget_auto_stops: u32,
}

#[derive(Debug, Clone, Default)]
pub struct StopLedger {
    counts: StopCounts,
    last_rejection_step: Option<u32>,
    last_auto_stop_step: Option<u32>,
    not_targets: Vec<NotTarget>,
    /// The places returned to, in order, for the whole episode (working memory forgets).
    backtrack_places: Vec<String>,
}

impl StopLedger {
    pub fn counts(&self) -> &StopCounts {
        &self.counts
    }
    pub fn requested(&mut self) {
        self.counts.stop_requests += 1;
    }
    pub fn verifier_called(&mut self) {
        self.counts.verifier_calls += 1;
    }
    pub fn backtracked(&mut self, place_id: &str) {
        self.counts.backtracks += 1;
        self.backtrack_places.push(place_id.to_string());
    }
    pub fn backtrack_places(&self) -> &[String] {
        &self.backtrack_places
    }
    pub fn budget_auto_stop(&mut self, step: u32) {
        self.counts.budget_auto_stops += 1;
        self.last_auto_stop_step = Some(step);
    }
    pub fn last_auto_stop_step(&self) -> Option<u32> {
        self.last_auto_stop_step
    }
    pub fn rejected(&mut self, reason: &str, step: u32) {
        *self
            .counts
            .rejections
            .entry(reason.to_string())
            .or_default() += 1;
        if reason != "stop_cooldown" {
            self.last_rejection_step = Some(step);
        }
    }
    pub fn last_rejection_step(&self) -> Option<u32> {
        self.last_rejection_step
    }
    pub fn remember_not_target(&mut self, n: NotTarget) {
        self.not_targets.push(n);
    }
    pub fn not_targets(&self) -> &[NotTarget] {
        &self.not_targets
    }
    /// Whether a point of `query` lies within `radius_m` of an object refused as not the
    /// target (the same object seen again, wherever it was grounded from).
    pub fn is_not_target(&self, query: &str, xy: [f64; 2], radius_m: f64) -> bool {
        self.not_targets
            .iter()
            .any(|n| same_object(&n.query, n.position, query, xy, radius_m))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_refused_object_is_recognised_nearby_and_only_for_its_query() {
        let mut l = StopLedger::default();
        l.remember_not_target(NotTarget {
            query: "chair".into(),
            position: [2.0, 1.0],
            entity_id: Some("ent-1".into()),
            step: 40,
        });
        assert!(l.is_not_target("chair", [2.3, 1.2], 0.6));
        assert!(!l.is_not_target("chair", [3.0, 1.0], 0.6));
        assert!(!l.is_not_target("sofa", [2.0, 1.0], 0.6));
    }

    #[test]
    fn cooldown_refusals_are_counted_but_do_not_restart_the_cooldown() {
        let mut l = StopLedger::default();
        l.rejected("stop_semantic_failed", 10);
        l.rejected("stop_cooldown", 12);
        l.rejected("stop_semantic_failed", 30);
        assert_eq!(l.last_rejection_step(), Some(30));
        l.rejected("stop_cooldown", 31);
        assert_eq!(l.last_rejection_step(), Some(30));
        assert_eq!(l.counts().rejections["stop_semantic_failed"], 2);
        assert_eq!(l.counts().rejections["stop_cooldown"], 2);
    }
}
