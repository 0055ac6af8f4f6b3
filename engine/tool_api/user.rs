//! The contract of user tools (Python or Rhai files): the spec they declare, the read-only
//! context they receive, and how their return value becomes feedback. Both kinds go through
//! these functions so they fail the same way.

use std::sync::Arc;
use std::time::Duration;

use serde_json::{Map, Value};

use super::{Failure, Feedback, Status, ToolSpec};
use crate::limits::{DEFAULT_TOOL_TIMEOUT, MAX_TOOL_TIMEOUT, TOOL_RESULT_BYTES};
use crate::state::Frame;

/// Which pixel arrays a tool wants; frames are converted only when asked for.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct FrameNeeds {
    pub depth: bool,
    pub rgb: bool,
}

impl FrameNeeds {
    pub fn any(self) -> bool {
        self.depth || self.rgb
    }
}

/// What a user tool sees: agent-visible scalars (`info`, a JSON object) and, if its spec
/// asked, the latest frame. It is a copy: a tool cannot change the harness through it.
pub struct ToolContext {
    pub info: Value,
    pub frame: Option<Arc<Frame>>,
}

/// Why a user tool produced no feedback body: its code raised or its script failed.
#[derive(Debug, Clone)]
pub struct ToolRunError {
    /// `python_exception`, `script_error`, `tool_timeout` or `bad_tool_output`.
    pub kind: &'static str,
    pub message: String,
    pub traceback: Option<String>,
}

/// A user tool's executor. It never gets the world: only the harness sends actions.
pub trait ToolExecutor {
    fn needs(&self) -> FrameNeeds;
    /// The tool's return value, unchecked (see `feedback_from_output`).
    fn run(&self, args: &Value, ctx: &ToolContext) -> Result<Value, ToolRunError>;
}

const SPEC_KEYS: &[&str] = &["name", "description", "parameters", "needs", "timeout_s"];

/// A user tool's declared spec, checked: what the registry exports, the frames it wants,
/// and how long one call may run (`timeout_s`).
#[derive(Debug, Clone)]
pub struct UserToolSpec {
    pub spec: ToolSpec,
    pub needs: FrameNeeds,
    pub timeout: Duration,
}

/// A call that ran past its time limit, as `ToolRunError`.
pub fn timeout_error(timeout: Duration) -> ToolRunError {
    ToolRunError {
        kind: "tool_timeout",
        message: format!(
            "the call ran past its time limit of {} s and was interrupted (raise SPEC timeout_s if it needs longer)",
            timeout.as_secs_f64()
        ),
        traceback: None,
    }
}

/// `bad_tool_output` for a result of `bytes` bytes of JSON when it is over the limit.
pub fn check_result_size(bytes: usize) -> Result<(), ToolRunError> {
    if bytes <= TOOL_RESULT_BYTES {
        return Ok(());
    }
    Err(ToolRunError {
        kind: "bad_tool_output",
        message: format!(
            "the returned value is {bytes} bytes of JSON, over the limit of {TOOL_RESULT_BYTES} bytes; return measurements, not data"
        ),
        traceback: None,
    })
}

fn parse_timeout(value: Option<&Value>) -> Result<Duration, String> {
    let Some(value) = value.filter(|v| !v.is_null()) else {
        return Ok(DEFAULT_TOOL_TIMEOUT);
    };
    let max = MAX_TOOL_TIMEOUT.as_secs_f64();
    match value.as_f64() {
        Some(s) if s.is_finite() && s > 0.0 && s <= max => Ok(Duration::from_secs_f64(s)),
        _ => Err(format!(
            "spec.timeout_s: a number of seconds above 0 and at most {max} is required, got {value}"
        )),
    }
}

/// Check a user tool's declared `SPEC` / `spec()`. OpenAI function names allow
/// `[A-Za-z0-9_-]{1,64}`, and their parameters must be an object schema.
pub fn parse_user_spec(spec: &Value) -> Result<UserToolSpec, String> {
    let obj = spec
        .as_object()
        .ok_or_else(|| format!("the spec must be a dict/map, got {spec}"))?;
    if let Some(k) = obj.keys().find(|k| !SPEC_KEYS.contains(&k.as_str())) {
        return Err(format!(
            "unknown spec key `{k}`, expected one of {}",
            SPEC_KEYS.join(", ")
        ));
    }
    let name = obj
        .get("name")
        .and_then(Value::as_str)
        .ok_or("spec.name: a string is required")?;
    let name_ok = !name.is_empty()
        && name.len() <= 64
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if !name_ok {
        return Err(format!(
            "spec.name `{name}`: use 1-64 characters of A-Z a-z 0-9 _ -"
        ));
    }
    let description = obj
        .get("description")
        .and_then(Value::as_str)
        .filter(|d| !d.trim().is_empty())
        .ok_or("spec.description: a non-empty string is required")?;
    let parameters = obj
        .get("parameters")
        .cloned()
        .unwrap_or_else(|| serde_json::json!({"type": "object", "properties": {}}));
    if parameters.get("type").and_then(Value::as_str) != Some("object") {
        return Err(format!(
            "spec.parameters: must be a JSON Schema with \"type\": \"object\", got {parameters}"
        ));
    }
    let mut needs = FrameNeeds::default();
    match obj.get("needs") {
        None | Some(Value::Null) => {}
        Some(Value::Array(items)) => {
            for item in items {
                match item.as_str() {
                    Some("depth") => needs.depth = true,
                    Some("rgb") => needs.rgb = true,
                    _ => {
                        return Err(format!(
                            "spec.needs: unknown entry {item}, expected \"depth\" or \"rgb\""
                        ));
                    }
                }
            }
        }
        Some(other) => return Err(format!("spec.needs: must be a list, got {other}")),
    }
    Ok(UserToolSpec {
        spec: ToolSpec {
            name: name.to_string(),
            description: description.to_string(),
            parameters,
        },
        needs,
        timeout: parse_timeout(obj.get("timeout_s"))?,
    })
}

const OUTPUT_KEYS: &[&str] = &["status", "measurements", "evidence_ids", "failure"];

/// Turn a user tool's return value into feedback. Anything off-contract is an error string
/// (the caller reports it as `bad_tool_output`). Cited evidence must already exist, so a
/// tool cannot invent provenance.
pub fn feedback_from_output(
    tool: &str,
    body: &Value,
    evidence_exists: impl Fn(&str) -> bool,
) -> Result<Feedback, String> {
    check_result_size(body.to_string().len()).map_err(|e| e.message)?;
    let obj = body
        .as_object()
        .ok_or_else(|| format!("run must return a dict/map, got {}", short(body)))?;
    if let Some(k) = obj.keys().find(|k| !OUTPUT_KEYS.contains(&k.as_str())) {
        return Err(format!(
            "unknown key `{k}` in the returned value, expected {}",
            OUTPUT_KEYS.join(", ")
        ));
    }
    let measurements: Map<String, Value> = match obj.get("measurements") {
        Some(Value::Object(m)) => m.clone(),
        Some(other) => {
            return Err(format!(
                "`measurements` must be a dict, got {}",
                short(other)
            ));
        }
        None => return Err("`measurements` (a dict) is required".into()),
    };
    let status = match obj.get("status").map(|s| s.as_str()) {
        None | Some(Some("ok")) => Status::Ok,
        Some(Some("failed")) => Status::Failed,
        Some(_) => {
            return Err(format!(
                "`status` must be \"ok\" or \"failed\" (only the harness rejects), got {}",
                short(&obj["status"])
            ));
        }
    };
    let failure = match (status, obj.get("failure")) {
        (Status::Failed, Some(f)) => {
            let kind = f
                .get("type")
                .and_then(Value::as_str)
                .filter(|s| !s.is_empty());
            let detail = f.get("detail").and_then(Value::as_str).unwrap_or("");
            match kind {
                Some(kind) => Some(Failure {
                    kind: kind.to_string(),
                    detail: detail.to_string(),
                }),
                None => return Err("`failure.type` must be a non-empty string".into()),
            }
        }
        (Status::Failed, None) => {
            return Err("status \"failed\" needs `failure: {type, detail}`".into());
        }
        (_, Some(Value::Null) | None) => None,
        (_, Some(_)) => return Err("`failure` is only allowed with status \"failed\"".into()),
    };
    let mut evidence_ids = Vec::new();
    match obj.get("evidence_ids") {
        None | Some(Value::Null) => {}
        Some(Value::Array(ids)) => {
            for id in ids {
                let id = id
                    .as_str()
                    .ok_or_else(|| format!("evidence id {id} is not a string"))?;
                if !evidence_exists(id) {
                    return Err(format!(
                        "evidence id `{id}` does not name an observation or tool result"
                    ));
                }
                evidence_ids.push(id.to_string());
            }
        }
        Some(other) => {
            return Err(format!(
                "`evidence_ids` must be a list, got {}",
                short(other)
            ));
        }
    }
    Ok(Feedback {
        tool: tool.to_string(),
        status,
        measurements,
        failure,
        evidence_ids,
        steps_used: 0,
    })
}

fn short(v: &Value) -> String {
    let text = v.to_string();
    if text.chars().count() > 120 {
        format!("{}...", text.chars().take(120).collect::<String>())
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn a_spec_needs_a_name_a_description_and_an_object_schema() {
        let parsed = parse_user_spec(&json!({
            "name": "free_space_ahead", "description": "d",
            "parameters": {"type": "object"}, "needs": ["depth"]
        }))
        .unwrap();
        assert_eq!(parsed.spec.name, "free_space_ahead");
        assert!(parsed.needs.depth && !parsed.needs.rgb);
        assert_eq!(parsed.timeout, DEFAULT_TOOL_TIMEOUT);
        let quick =
            parse_user_spec(&json!({"name": "a", "description": "d", "timeout_s": 0.5})).unwrap();
        assert_eq!(quick.timeout, Duration::from_millis(500));
        for bad in [json!(0), json!(-1), json!("10"), json!(1e9)] {
            let e = parse_user_spec(&json!({"name": "a", "description": "d", "timeout_s": bad}))
                .unwrap_err();
            assert!(e.contains("spec.timeout_s"), "{bad}: {e}");
        }
        assert!(parse_user_spec(&json!({"name": "a b", "description": "d"})).is_err());
        assert!(parse_user_spec(&json!({"name": "a", "description": " "})).is_err());
        let e = parse_user_spec(
            &json!({"name": "a", "description": "d", "parameters": {"type": "array"}}),
        )
        .unwrap_err();
        assert!(e.contains("spec.parameters"), "{e}");
        let e = parse_user_spec(&json!({"name": "a", "description": "d", "needs": ["seg"]}))
            .unwrap_err();
        assert!(e.contains("spec.needs"), "{e}");
        let e =
            parse_user_spec(&json!({"name": "a", "description": "d", "nedds": []})).unwrap_err();
        assert!(e.contains("nedds"), "{e}");
    }

    #[test]
    fn output_becomes_feedback_or_a_reason() {
        let known = |id: &str| id == "ob-000001";
        let fb = feedback_from_output(
            "t",
            &json!({"measurements": {"x": 1}, "evidence_ids": ["ob-000001"]}),
            known,
        )
        .unwrap();
        assert!(fb.is_ok());
        assert_eq!(fb.measurements["x"], 1);
        let fb = feedback_from_output(
            "t",
            &json!({"status": "failed", "measurements": {}, "failure": {"type": "no_view", "detail": "d"}}),
            known,
        )
        .unwrap();
        assert_eq!(fb.failure_kind(), Some("no_view"));
        for (bad, needle) in [
            (json!(3), "dict"),
            (json!({}), "measurements"),
            (json!({"measurements": []}), "measurements"),
            (json!({"measurements": {}, "status": "rejected"}), "status"),
            (json!({"measurements": {}, "status": "failed"}), "failure"),
            (
                json!({"measurements": {}, "evidence_ids": ["ob-999999"]}),
                "ob-999999",
            ),
            (json!({"measurements": {}, "steps_used": 3}), "steps_used"),
            (
                json!({"measurements": {"blob": "x".repeat(TOOL_RESULT_BYTES)}}),
                "bytes of JSON, over the limit",
            ),
        ] {
            let e = feedback_from_output("t", &bad, known).unwrap_err();
            assert!(e.contains(needle), "{bad}: {e}");
        }
    }
}
