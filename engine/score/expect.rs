//! Scenario expectations (`expect:`) checked against an episode's metrics and event log.

use serde_json::Value;

use crate::record::DecisionLine;
use crate::scenario::ExpectSpec;

/// Every unmet expectation, as a sentence; empty when all hold.
pub fn check_expectations(
    expect: &ExpectSpec,
    metrics: &Value,
    events: &[DecisionLine],
) -> Vec<String> {
    let mut failures = Vec::new();
    let success = metrics
        .get("success")
        .and_then(Value::as_f64)
        .map(|s| s > 0.5)
        .or_else(|| metrics.get("success").and_then(Value::as_bool));
    if let Some(want) = expect.success
        && success != Some(want)
    {
        failures.push(format!(
            "expected success {want}, got {:?} (failure_category {})",
            success,
            metrics
                .get("failure_category")
                .and_then(Value::as_str)
                .unwrap_or("?")
        ));
    }
    let steps = metrics.get("steps").and_then(Value::as_u64).unwrap_or(0);
    if let Some(max) = expect.max_steps
        && steps > max as u64
    {
        failures.push(format!("expected at most {max} steps, took {steps}"));
    }
    if let Some(min) = expect.min_steps
        && steps < min as u64
    {
        failures.push(format!("expected at least {min} steps, took {steps}"));
    }
    if let Some(cat) = &expect.failure_category {
        let got = metrics
            .get("failure_category")
            .and_then(Value::as_str)
            .unwrap_or("");
        if got != cat {
            failures.push(format!("expected failure_category {cat}, got {got}"));
        }
    }
    for want in &expect.events {
        let found = events
            .iter()
            .any(|line| event_matches(line, &want.kind, want.reason.as_deref()));
        if !found {
            failures.push(match &want.reason {
                Some(r) => format!(
                    "expected an event {} with reason {r} in events.jsonl",
                    want.kind
                ),
                None => format!("expected an event {} in events.jsonl", want.kind),
            });
        }
    }
    failures
}

/// An event matches by kind in the decision's `events`, and by reason anywhere it is
/// recorded: the event itself, the validation, the feedback failure or the stop checks.
fn event_matches(line: &DecisionLine, kind: &str, reason: Option<&str>) -> bool {
    let feedback_kind = line.failure_type();
    let feedback_status = line.feedback.as_ref().map(|f| f.status.as_str());
    let kind_hit = line.events.iter().any(|e| e.kind == kind)
        || feedback_kind == Some(kind)
        || feedback_status == Some(kind);
    if !kind_hit {
        return false;
    }
    let Some(reason) = reason else { return true };
    let stop = |key: &str| line.stop_check(key).and_then(Value::as_str);
    let reasons = [
        line.validation.as_ref().map(|v| v.reason.as_str()),
        feedback_kind,
        stop("reason"),
        stop("mode"),
    ];
    reasons.iter().flatten().any(|r| *r == reason)
        || line
            .events
            .iter()
            .any(|e| e.reason.as_deref() == Some(reason))
}

/// Read an events.jsonl, skipping a truncated last line.
pub fn read_events(path: &std::path::Path) -> std::io::Result<Vec<DecisionLine>> {
    crate::record::read_decision_lines(path)
}
