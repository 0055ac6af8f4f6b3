//! Scenario expectations (`expect:`) checked against an episode's metrics and event log.

use serde_json::Value;

use crate::scenario::ExpectSpec;

/// Every unmet expectation, as a sentence; empty when all hold.
pub fn check_expectations(expect: &ExpectSpec, metrics: &Value, events: &[Value]) -> Vec<String> {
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
fn event_matches(line: &Value, kind: &str, reason: Option<&str>) -> bool {
    let kinds: Vec<&Value> = line
        .get("events")
        .and_then(Value::as_array)
        .map(|a| a.iter().collect())
        .unwrap_or_default();
    let feedback_kind = line
        .pointer("/feedback/failure/type")
        .and_then(Value::as_str);
    let kind_hit = kinds
        .iter()
        .any(|e| e.get("kind").and_then(Value::as_str) == Some(kind))
        || feedback_kind == Some(kind)
        || line.pointer("/feedback/status").and_then(Value::as_str) == Some(kind);
    if !kind_hit {
        return false;
    }
    let Some(reason) = reason else { return true };
    let reasons = [
        line.pointer("/validation/reason"),
        line.pointer("/feedback/failure/type"),
        line.pointer("/stop_checks/reason"),
        line.pointer("/stop_checks/mode"),
    ];
    reasons.iter().flatten().any(|r| r.as_str() == Some(reason))
        || kinds
            .iter()
            .any(|e| e.get("reason").and_then(Value::as_str) == Some(reason))
}

/// Read an events.jsonl, skipping a truncated last line.
pub fn read_events(path: &std::path::Path) -> std::io::Result<Vec<Value>> {
    let text = std::fs::read_to_string(path)?;
    Ok(text
        .lines()
        .filter_map(|l| serde_json::from_str(l).ok())
        .collect())
}
