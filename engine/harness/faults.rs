use serde::Serialize;

use crate::scenario::FaultKind;

/// One injected fault from the scenario, armed by a tool's k-th call or an env step.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FaultRule {
    pub tool: Option<String>,
    pub call: Option<u32>,
    pub at_step: Option<u32>,
    pub inject: FaultKind,
    pub magnitude: Option<f64>,
    pub fired: bool,
}

/// The scenario's fault plan; each rule fires once.
#[derive(Debug, Clone, Default, Serialize)]
pub struct FaultPlan {
    pub rules: Vec<FaultRule>,
}

impl FaultPlan {
    /// Faults that fire for this call of `tool` (its 1-based `call_index`) at env `step`.
    pub fn take(&mut self, tool: &str, call_index: u32, step: u32) -> Vec<FaultRule> {
        let mut fired = Vec::new();
        for rule in self.rules.iter_mut().filter(|r| !r.fired) {
            let tool_matches = rule.tool.as_deref().is_none_or(|t| t == tool);
            let by_call = rule.call.is_some_and(|k| k == call_index) && rule.tool.is_some();
            let by_step = rule.at_step.is_some_and(|s| step >= s);
            if tool_matches && (by_call || by_step) {
                rule.fired = true;
                fired.push(rule.clone());
            }
        }
        fired
    }
}

/// Whether any of the fired rules injects `kind`.
pub fn injects(fired: &[FaultRule], kind: FaultKind) -> bool {
    fired.iter().any(|f| f.inject == kind)
}

/// The magnitude of the first fired rule of `kind`, if one fired.
pub fn magnitude(fired: &[FaultRule], kind: FaultKind) -> Option<f64> {
    fired
        .iter()
        .find(|f| f.inject == kind)
        .map(|f| f.magnitude.unwrap_or(1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rule(tool: Option<&str>, call: Option<u32>, at_step: Option<u32>) -> FaultRule {
        FaultRule {
            tool: tool.map(str::to_string),
            call,
            at_step,
            inject: FaultKind::Unreachable,
            magnitude: None,
            fired: false,
        }
    }

    #[test]
    fn a_call_rule_fires_on_exactly_the_kth_call_once() {
        let mut plan = FaultPlan {
            rules: vec![rule(Some("navigate_to"), Some(2), None)],
        };
        assert!(plan.take("navigate_to", 1, 0).is_empty());
        assert!(plan.take("observe", 2, 0).is_empty());
        assert_eq!(plan.take("navigate_to", 2, 0).len(), 1);
        assert!(plan.take("navigate_to", 2, 0).is_empty());
    }

    #[test]
    fn a_step_rule_fires_on_the_first_matching_call_at_or_after_the_step() {
        let mut plan = FaultPlan {
            rules: vec![rule(Some("observe"), None, Some(30))],
        };
        assert!(plan.take("observe", 5, 29).is_empty());
        assert!(plan.take("navigate_to", 1, 31).is_empty());
        assert_eq!(plan.take("observe", 6, 31).len(), 1);
    }
}
