//! One planner decision: call, parse, re-ask on an invalid reply (telling the model what
//! was wrong), and fall back to a safe action when the replies stay invalid or the call
//! fails. Every call is recorded; the outcome says whether the fallback was used.

use super::call::{CallRecord, ChatBackend};
use super::reply::{ReplyError, extract_json, parse_reply_in};
use super::request::{ChatMessage, ChatRequest, MessageRole};
use super::roles::Role;
use super::schema;
use super::transcript::Transcript;
use serde::Serialize;
use serde_json::{Map, Value};

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlannerOutcome {
    /// The valid reply, or the supplied fallback when `fallback_used`.
    pub value: Option<Value>,
    pub records: Vec<CallRecord>,
    pub fallback_used: bool,
    /// Re-asks sent after invalid replies.
    pub reasks: u32,
    /// Why the fallback was needed (last parse/schema error or the call failure).
    pub error: Option<String>,
    /// A transcript line that could not be written (the decision itself went on).
    pub transcript_error: Option<String>,
}

/// The user message sent after an invalid reply.
pub fn reask_message(role: Role, error: &ReplyError) -> String {
    format!(
        "Your previous reply could not be used: {error}. Reply again with exactly one JSON object \
         of the form {} and nothing else.",
        schema::shape_hint(role)
    )
}

/// Calls `backend` with `request`, re-asking up to `reask_limit` times on an invalid
/// reply; a transport failure is not re-asked (the client already retried). With every
/// attempt exhausted the outcome carries `fallback` (see `roles::fallback_for`).
/// Transcript lines and the outcome's error pass through the backend's `Redactor`.
pub fn plan_with_reask(
    backend: &mut dyn ChatBackend,
    request: &ChatRequest,
    reask_limit: u32,
    fallback: Option<Value>,
    mut transcript: Option<&mut Transcript>,
) -> PlannerOutcome {
    let role = request.role;
    let redactor = backend.redactor();
    let mut req = request.clone();
    let mut out = PlannerOutcome {
        value: None,
        records: Vec::new(),
        fallback_used: false,
        reasks: 0,
        error: None,
        transcript_error: None,
    };
    for round in 0..=reask_limit {
        let result = backend.complete(&req);
        let record = match &result {
            Ok(r) => r.clone(),
            Err(f) => (*f.record).clone(),
        };
        if let Some(t) = transcript.as_deref_mut()
            && let Err(e) = t.append(&req, &record, &redactor)
        {
            out.transcript_error = Some(e.to_string());
        }
        out.records.push(record);
        let record = match result {
            Ok(r) => r,
            Err(f) => {
                out.error = Some(redactor.redact(&f.error.to_string()));
                break;
            }
        };
        let text = record.reply_text.clone().unwrap_or_default();
        let parsed = match &record.tool_name {
            Some(name) => parse_tool_call(role, name, &text),
            None => parse_reply_in(&text, role, record.bbox_image_px),
        };
        match parsed {
            Ok(v) => {
                out.value = Some(v);
                out.error = None;
                return out;
            }
            Err(e) => {
                out.error = Some(e.to_string());
                if round < reask_limit {
                    out.reasks += 1;
                    req.messages
                        .push(ChatMessage::text(MessageRole::Assistant, text));
                    req.messages.push(ChatMessage::text(
                        MessageRole::User,
                        reask_message(role, &e),
                    ));
                }
            }
        }
    }
    out.fallback_used = fallback.is_some();
    out.value = fallback;
    out
}

/// A native tool call as the role's reply. For plan and recover, the call becomes the
/// `action` (`{"tool": name, "args": {...}}`); `todo_updates`, `stop` and `reason` are
/// lifted out of the arguments when the tool schema carries them. Other roles' tools
/// return the reply object itself as arguments.
pub fn parse_tool_call(role: Role, name: &str, arguments: &str) -> Result<Value, ReplyError> {
    let args = if arguments.trim().is_empty() {
        Value::Object(Map::new())
    } else {
        extract_json(arguments)?
    };
    let Value::Object(mut args) = args else {
        return Err(ReplyError::NotObject("a non-object tool argument"));
    };
    let reply = match role {
        Role::Plan if !args.contains_key("action") => {
            let updates = args
                .remove("todo_updates")
                .unwrap_or(Value::Array(Vec::new()));
            let stop = args.remove("stop").unwrap_or(Value::Bool(false));
            serde_json::json!({"todo_updates": updates, "action": {"tool": name, "args": args}, "stop": stop})
        }
        Role::Recover if !args.contains_key("action") => {
            let reason = args
                .remove("reason")
                .unwrap_or_else(|| Value::String(format!("tool call {name}")));
            serde_json::json!({"action": {"tool": name, "args": args}, "reason": reason})
        }
        _ => Value::Object(args),
    };
    schema::check(role, &reply).map_err(|source| ReplyError::Schema { role, source })?;
    Ok(reply)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tool_call_becomes_plan_action() {
        let v = parse_tool_call(
            Role::Plan,
            "navigate_to",
            r#"{"place_id": "pl-0002", "stop": false}"#,
        )
        .expect("ok");
        assert_eq!(v["action"]["tool"], "navigate_to");
        assert_eq!(v["action"]["args"]["place_id"], "pl-0002");
        assert_eq!(v["stop"], false);
        assert_eq!(v["todo_updates"], serde_json::json!([]));
        let v = parse_tool_call(Role::Recover, "backtrack", "").expect("ok");
        assert_eq!(v["action"]["tool"], "backtrack");
        assert!(parse_tool_call(Role::Verify, "verify", r#"{"decision": "STOP"}"#).is_err());
    }
}
