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

/// Why a declared `SPEC` / `spec()` is refused; the loader names the file and the function.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UserSpecError {
    #[error("the spec must be a dict/map, got {0}")]
    NotAMap(Value),
    #[error("unknown spec key `{0}`, expected one of {keys}", keys = SPEC_KEYS.join(", "))]
    UnknownKey(String),
    #[error("spec.name: a string is required")]
    NoName,
    #[error("spec.name `{0}`: use 1-64 characters of A-Z a-z 0-9 _ -")]
    BadName(String),
    #[error("spec.description: a non-empty string is required")]
    NoDescription,
    #[error("spec.parameters: must be a JSON Schema with \"type\": \"object\", got {0}")]
    NotAnObjectSchema(Value),
    #[error("spec.needs: unknown entry {0}, expected \"depth\" or \"rgb\"")]
    UnknownNeed(Value),
    #[error("spec.needs: must be a list, got {0}")]
    NeedsNotAList(Value),
    #[error(
        "spec.timeout_s: a number of seconds above 0 and at most {max} is required, got {value}",
        max = MAX_TOOL_TIMEOUT.as_secs_f64()
    )]
    BadTimeout { value: Value },
}

/// Why a user tool's return value is off-contract; the tool reports it as
/// `bad_tool_output`. A returned value it quotes is cut to 120 characters.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ToolOutputError {
    #[error(
        "the returned value is {bytes} bytes of JSON, over the limit of {TOOL_RESULT_BYTES} bytes; return measurements, not data"
    )]
    TooLarge { bytes: usize },
    #[error("run must return a dict/map, got {}", short(.0))]
    NotAMap(Value),
    #[error("unknown key `{0}` in the returned value, expected {keys}", keys = OUTPUT_KEYS.join(", "))]
    UnknownKey(String),
    #[error("`measurements` must be a dict, got {}", short(.0))]
    MeasurementsNotADict(Value),
    #[error("`measurements` (a dict) is required")]
    NoMeasurements,
    #[error(
        "`status` must be \"ok\" or \"failed\" (only the harness rejects), got {}",
        short(.0)
    )]
    BadStatus(Value),
    #[error("`failure.type` must be a non-empty string")]
    NoFailureType,
    #[error("status \"failed\" needs `failure: {{type, detail}}`")]
    NoFailure,
    #[error("`failure` is only allowed with status \"failed\"")]
    FailureWithoutFailed,
    #[error("evidence id {0} is not a string")]
    EvidenceIdNotAString(Value),
    #[error("evidence id `{0}` does not name an observation or tool result")]
    UnknownEvidence(String),
    #[error("`evidence_ids` must be a list, got {}", short(.0))]
    EvidenceIdsNotAList(Value),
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
        message: ToolOutputError::TooLarge { bytes }.to_string(),
        traceback: None,
    })
}

fn parse_timeout(value: Option<&Value>) -> Result<Duration, UserSpecError> {
    let Some(value) = value.filter(|v| !v.is_null()) else {
        return Ok(DEFAULT_TOOL_TIMEOUT);
    };
    let max = MAX_TOOL_TIMEOUT.as_secs_f64();
    match value.as_f64() {
        Some(s) if s.is_finite() && s > 0.0 && s <= max => Ok(Duration::from_secs_f64(s)),
        _ => Err(UserSpecError::BadTimeout {
            value: value.clone(),
        }),
    }
}

/// Check a user tool's declared `SPEC` / `spec()`. OpenAI function names allow
/// `[A-Za-z0-9_-]{1,64}`, and their parameters must be an object schema.
pub fn parse_user_spec(spec: &Value) -> Result<UserToolSpec, UserSpecError> {
    let obj = spec
        .as_object()
        .ok_or_else(|| UserSpecError::NotAMap(spec.clone()))?;
    if let Some(k) = obj.keys().find(|k| !SPEC_KEYS.contains(&k.as_str())) {
        return Err(UserSpecError::UnknownKey(k.clone()));
    }
    let name = obj
        .get("name")
        .and_then(Value::as_str)
        .ok_or(UserSpecError::NoName)?;
    let name_ok = !name.is_empty()
        && name.len() <= 64
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if !name_ok {
        return Err(UserSpecError::BadName(name.to_string()));
    }
    let description = obj
        .get("description")
        .and_then(Value::as_str)
        .filter(|d| !d.trim().is_empty())
        .ok_or(UserSpecError::NoDescription)?;
    let parameters = obj
        .get("parameters")
        .cloned()
        .unwrap_or_else(|| serde_json::json!({"type": "object", "properties": {}}));
    if parameters.get("type").and_then(Value::as_str) != Some("object") {
        return Err(UserSpecError::NotAnObjectSchema(parameters));
    }
    let mut needs = FrameNeeds::default();
    match obj.get("needs") {
        None | Some(Value::Null) => {}
        Some(Value::Array(items)) => {
            for item in items {
                match item.as_str() {
                    Some("depth") => needs.depth = true,
                    Some("rgb") => needs.rgb = true,
                    _ => return Err(UserSpecError::UnknownNeed(item.clone())),
                }
            }
        }
        Some(other) => return Err(UserSpecError::NeedsNotAList(other.clone())),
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

/// Turn a user tool's return value into feedback. Anything off-contract is an error (the
/// caller reports it as `bad_tool_output`). Cited evidence must already exist, so a
/// tool cannot invent provenance.
pub fn feedback_from_output(
    tool: &str,
    body: &Value,
    evidence_exists: impl Fn(&str) -> bool,
) -> Result<Feedback, ToolOutputError> {
    let bytes = body.to_string().len();
    if bytes > TOOL_RESULT_BYTES {
        return Err(ToolOutputError::TooLarge { bytes });
    }
    let obj = body
        .as_object()
        .ok_or_else(|| ToolOutputError::NotAMap(body.clone()))?;
    if let Some(k) = obj.keys().find(|k| !OUTPUT_KEYS.contains(&k.as_str())) {
        return Err(ToolOutputError::UnknownKey(k.clone()));
    }
    let measurements: Map<String, Value> = match obj.get("measurements") {
        Some(Value::Object(m)) => m.clone(),
        Some(other) => return Err(ToolOutputError::MeasurementsNotADict(other.clone())),
        None => return Err(ToolOutputError::NoMeasurements),
    };
    let status = match obj.get("status").map(|s| s.as_str()) {
        None | Some(Some("ok")) => Status::Ok,
        Some(Some("failed")) => Status::Failed,
        Some(_) => return Err(ToolOutputError::BadStatus(obj["status"].clone())),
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
                None => return Err(ToolOutputError::NoFailureType),
            }
        }
        (Status::Failed, None) => return Err(ToolOutputError::NoFailure),
        (_, Some(Value::Null) | None) => None,
        (_, Some(_)) => return Err(ToolOutputError::FailureWithoutFailed),
    };
    let mut evidence_ids = Vec::new();
    match obj.get("evidence_ids") {
        None | Some(Value::Null) => {}
        Some(Value::Array(ids)) => {
            for id in ids {
                let id = id
                    .as_str()
                    .ok_or_else(|| ToolOutputError::EvidenceIdNotAString(id.clone()))?;
                if !evidence_exists(id) {
                    return Err(ToolOutputError::UnknownEvidence(id.to_string()));
                }
                evidence_ids.push(id.to_string());
            }
        }
        Some(other) => return Err(ToolOutputError::EvidenceIdsNotAList(other.clone())),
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
            assert!(e.to_string().contains("spec.timeout_s"), "{bad}: {e}");
        }
        assert!(parse_user_spec(&json!({"name": "a b", "description": "d"})).is_err());
        assert!(parse_user_spec(&json!({"name": "a", "description": " "})).is_err());
        let e = parse_user_spec(
            &json!({"name": "a", "description": "d", "parameters": {"type": "array"}}),
        )
        .unwrap_err();
        assert!(e.to_string().contains("spec.parameters"), "{e}");
        let e = parse_user_spec(&json!({"name": "a", "description": "d", "needs": ["seg"]}))
            .unwrap_err();
        assert!(e.to_string().contains("spec.needs"), "{e}");
        let e =
            parse_user_spec(&json!({"name": "a", "description": "d", "nedds": []})).unwrap_err();
        assert!(e.to_string().contains("nedds"), "{e}");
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
            assert!(e.to_string().contains(needle), "{bad}: {e}");
        }
    }
}
