use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

/// Outcome class of a tool call (paper: structured feedback).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    Ok,
    Rejected,
    Failed,
}

impl Status {
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::Rejected => "rejected",
            Status::Failed => "failed",
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Failure {
    #[serde(rename = "type")]
    pub kind: String,
    pub detail: String,
}

/// What every tool returns: `{status, measurements, failure, evidence_ids, steps_used}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Feedback {
    pub tool: String,
    pub status: Status,
    pub measurements: Map<String, Value>,
    pub failure: Option<Failure>,
    pub evidence_ids: Vec<String>,
    pub steps_used: u32,
}

impl Feedback {
    pub fn ok(tool: &str) -> Self {
        Self {
            tool: tool.to_string(),
            status: Status::Ok,
            measurements: Map::new(),
            failure: None,
            evidence_ids: Vec::new(),
            steps_used: 0,
        }
    }

    pub fn failed(tool: &str, kind: &str, detail: impl Into<String>) -> Self {
        Self {
            status: Status::Failed,
            failure: Some(Failure {
                kind: kind.to_string(),
                detail: detail.into(),
            }),
            ..Self::ok(tool)
        }
    }

    pub fn rejected(tool: &str, reason: &str, detail: impl Into<String>) -> Self {
        Self {
            status: Status::Rejected,
            failure: Some(Failure {
                kind: reason.to_string(),
                detail: detail.into(),
            }),
            ..Self::ok(tool)
        }
    }

    pub fn with(mut self, key: &str, value: impl Into<Value>) -> Self {
        self.measurements.insert(key.to_string(), value.into());
        self
    }

    pub fn evidence(mut self, id: impl Into<String>) -> Self {
        self.evidence_ids.push(id.into());
        self
    }

    pub fn steps(mut self, steps: u32) -> Self {
        self.steps_used = steps;
        self
    }

    pub fn is_ok(&self) -> bool {
        self.status == Status::Ok
    }

    pub fn failure_kind(&self) -> Option<&str> {
        self.failure.as_ref().map(|f| f.kind.as_str())
    }

    /// The feedback as JSON (the shape serde gives it, tested below), built from its fields:
    /// strings, a number and JSON already, so no step can fail and nothing turns into null.
    pub fn to_json(&self) -> Value {
        let failure = match &self.failure {
            Some(f) => {
                let mut m = Map::new();
                m.insert("type".into(), Value::String(f.kind.clone()));
                m.insert("detail".into(), Value::String(f.detail.clone()));
                Value::Object(m)
            }
            None => Value::Null,
        };
        let mut m = Map::new();
        m.insert("tool".into(), Value::String(self.tool.clone()));
        m.insert("status".into(), Value::from(self.status.as_str()));
        m.insert(
            "measurements".into(),
            Value::Object(self.measurements.clone()),
        );
        m.insert("failure".into(), failure);
        m.insert(
            "evidence_ids".into(),
            Value::from(self.evidence_ids.clone()),
        );
        m.insert("steps_used".into(), Value::from(self.steps_used));
        Value::Object(m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `to_json` is built by hand so it cannot fail; it must stay serde's shape.
    #[test]
    fn to_json_is_the_serde_shape() {
        let cases = [
            Feedback::ok("navigate_to")
                .with("moved_m", 1.25)
                .with(
                    "executor",
                    serde_json::json!({"type": "arrived", "dist_m": 0.1}),
                )
                .evidence("ev-000003")
                .steps(7),
            Feedback::failed("ground_target", "not_found", "no box"),
            Feedback::rejected("request_stop", "stop_cooldown", "wait").with("found", false),
        ];
        for fb in cases {
            assert_eq!(fb.to_json(), serde_json::to_value(&fb).unwrap(), "{fb:?}");
        }
    }
}
