//! From the planner's reply to one tool call: `stop: true` is a stop request, an `action`
//! is an offered action id or an explicit `{tool, args}`.

use serde_json::{Map, Value, json};

use super::reason::{RejectReason, Rejection};
use crate::tool_api::ToolName;

/// An action the harness offers the planner this decision (the prompt lists them).
#[derive(Debug, Clone, serde::Serialize)]
pub struct OfferedAction {
    pub id: String,
    pub tool: String,
    pub args: Value,
    pub description: String,
}

/// The tool call a proposal asks for, before any check.
pub fn resolve_call(
    proposal: &Value,
    offered: &[OfferedAction],
) -> Result<(String, Value), Rejection> {
    if !proposal.is_object() {
        return Err(Rejection::new(
            RejectReason::MalformedProposal,
            format!("a proposal must be a JSON object, got {proposal}"),
        ));
    }
    if proposal.get("stop").and_then(Value::as_bool) == Some(true) {
        let mut args = Map::new();
        for key in ["bbox_2d", "target_view", "analysis", "evidence_ids"] {
            if let Some(v) = proposal.get(key).filter(|v| !v.is_null()) {
                args.insert(key.to_string(), v.clone());
            }
        }
        return Ok((ToolName::RequestStop.as_str().into(), Value::Object(args)));
    }
    match proposal.get("action") {
        Some(Value::String(id)) => {
            let wanted = id.trim().to_lowercase();
            offered
                .iter()
                .find(|a| a.id.to_lowercase() == wanted)
                .map(|a| (a.tool.clone(), a.args.clone()))
                .ok_or_else(|| {
                    Rejection::new(
                        RejectReason::UnknownAction,
                        format!("`{id}` is not an offered action"),
                    )
                })
        }
        Some(Value::Object(call)) => {
            let tool = call.get("tool").and_then(Value::as_str).ok_or_else(|| {
                Rejection::new(
                    RejectReason::MalformedProposal,
                    "action object needs a `tool` string",
                )
            })?;
            let args = call.get("args").cloned().unwrap_or_else(|| json!({}));
            Ok((tool.to_string(), args))
        }
        Some(other) => Err(Rejection::new(
            RejectReason::MalformedProposal,
            format!("`action` must be an offered action id or {{tool, args}}, got {other}"),
        )),
        None => Err(Rejection::new(
            RejectReason::MalformedProposal,
            "the proposal has neither `action` nor `stop: true`",
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn offered() -> Vec<OfferedAction> {
        vec![OfferedAction {
            id: "navigate to left".into(),
            tool: "navigate_to".into(),
            args: json!({"direction": "left"}),
            description: String::new(),
        }]
    }

    #[test]
    fn an_offered_id_resolves_case_insensitively_to_its_call() {
        let (tool, args) =
            resolve_call(&json!({"action": " Navigate To Left"}), &offered()).unwrap();
        assert_eq!(tool, "navigate_to");
        assert_eq!(args, json!({"direction": "left"}));
    }

    #[test]
    fn stop_true_is_a_stop_request_with_its_box() {
        let (tool, args) = resolve_call(
            &json!({"action": "x", "stop": true, "bbox_2d": [1, 2, 3, 4], "target_view": null}),
            &offered(),
        )
        .unwrap();
        assert_eq!(tool, "request_stop");
        assert_eq!(args, json!({"bbox_2d": [1, 2, 3, 4]}));
    }

    #[test]
    fn malformed_and_unknown_proposals_are_refused_with_their_reason() {
        for (p, reason) in [
            (json!([1]), RejectReason::MalformedProposal),
            (json!({}), RejectReason::MalformedProposal),
            (json!({"action": 3}), RejectReason::MalformedProposal),
            (
                json!({"action": {"args": {}}}),
                RejectReason::MalformedProposal,
            ),
            (json!({"action": "teleport"}), RejectReason::UnknownAction),
        ] {
            assert_eq!(
                resolve_call(&p, &offered()).unwrap_err().reason,
                reason,
                "{p}"
            );
        }
    }
}
