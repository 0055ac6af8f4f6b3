//! Failure taxonomy of an episode (issue 7): why it did not succeed. The run writes
//! `failure_category`; when it does not, eval derives one from the metrics so older or
//! third-party run folders still classify.

use serde_json::Value;

use super::lenient::{flag, num};

#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Category {
    Success,
    NeverStopped,
    StoppedEarly,
    StoppedAtLookalike,
    StepBudget,
    Stuck,
    PlannerUnavailable,
    Error,
    /// A category this version does not know; kept verbatim so nothing is silently merged.
    Other(String),
}

/// Table order.
pub const ALL: &[Category] = &[
    Category::Success,
    Category::NeverStopped,
    Category::StoppedEarly,
    Category::StoppedAtLookalike,
    Category::StepBudget,
    Category::Stuck,
    Category::PlannerUnavailable,
    Category::Error,
];

impl Category {
    pub fn as_str(&self) -> &str {
        match self {
            Category::Success => "success",
            Category::NeverStopped => "never_stopped",
            Category::StoppedEarly => "stopped_early",
            Category::StoppedAtLookalike => "stopped_at_lookalike",
            Category::StepBudget => "step_budget",
            Category::Stuck => "stuck",
            Category::PlannerUnavailable => "planner_unavailable",
            Category::Error => "error",
            Category::Other(s) => s,
        }
    }

    pub fn label(&self) -> &str {
        match self {
            Category::Success => "success",
            Category::NeverStopped => "never stopped",
            Category::StoppedEarly => "stopped early",
            Category::StoppedAtLookalike => "stopped at a look-alike",
            Category::StepBudget => "step budget exhausted",
            Category::Stuck => "stuck / no progress",
            Category::PlannerUnavailable => "planner unavailable",
            Category::Error => "error",
            Category::Other(s) => s,
        }
    }

    /// Accepts this module's names and the obvious spellings a run might use.
    pub fn parse(text: &str) -> Category {
        let t = text
            .trim()
            .to_ascii_lowercase()
            .replace([' ', '-', '/'], "_");
        match t.as_str() {
            "success" | "succeeded" => Category::Success,
            "never_stopped" | "no_stop" => Category::NeverStopped,
            "stopped_early" | "early_stop" | "wrong_stop" => Category::StoppedEarly,
            "stopped_at_lookalike" | "stopped_at_a_look_alike" | "lookalike" | "look_alike" => {
                Category::StoppedAtLookalike
            }
            "step_budget" | "step_budget_exhausted" | "max_steps" | "budget" => {
                Category::StepBudget
            }
            "stuck" | "no_progress" | "stuck__no_progress" | "stuck_no_progress" => Category::Stuck,
            "planner_unavailable" | "planner_error" | "planner" => Category::PlannerUnavailable,
            "error" => Category::Error,
            _ => Category::Other(t),
        }
    }
}

/// The category of one episode's metrics.json. A success is always `success`; otherwise the
/// run's own category wins, else: budget used up -> step_budget, stopped -> stopped_early,
/// else never_stopped.
pub fn classify(metrics: &Value, max_steps: Option<f64>) -> Category {
    if flag(metrics, "success") {
        return Category::Success;
    }
    if let Some(given) = metrics.get("failure_category").and_then(Value::as_str) {
        let c = Category::parse(given);
        let empty = matches!(&c, Category::Other(s) if s.is_empty() || s == "none" || s == "null");
        if !empty && c != Category::Success {
            return c;
        }
    }
    let steps = num(metrics, "steps");
    if max_steps.is_some_and(|cap| steps.is_finite() && steps >= cap) {
        return Category::StepBudget;
    }
    if flag(metrics, "stopped") {
        Category::StoppedEarly
    } else {
        Category::NeverStopped
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn run_category_wins_and_derivation_fills_gaps() {
        let m = json!({"success": false, "stopped": true, "steps": 40, "failure_category": "stopped_at_lookalike"});
        assert_eq!(classify(&m, Some(500.0)), Category::StoppedAtLookalike);
        assert_eq!(
            classify(&json!({"success": 1, "failure_category": "stuck"}), None),
            Category::Success
        );
        assert_eq!(
            classify(
                &json!({"success": false, "stopped": true, "steps": 40}),
                Some(500.0)
            ),
            Category::StoppedEarly
        );
        assert_eq!(
            classify(
                &json!({"success": false, "stopped": false, "steps": 500}),
                Some(500.0)
            ),
            Category::StepBudget
        );
        assert_eq!(
            classify(
                &json!({"success": false, "stopped": false, "steps": 90, "failure_category": null}),
                Some(500.0)
            ),
            Category::NeverStopped
        );
        assert_eq!(
            Category::parse("Step budget exhausted"),
            Category::StepBudget
        );
        assert_eq!(Category::parse("weird"), Category::Other("weird".into()));
    }
}
