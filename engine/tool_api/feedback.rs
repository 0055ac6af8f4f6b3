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

    pub fn to_json(&self) -> Value {
        serde_json::to_value(self).unwrap_or(Value::Null)
    }
}
