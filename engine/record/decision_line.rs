//! One line of events.jsonl: what the harness knew, proposed, checked, ran and learned in
//! one decision. The writer (the harness) and every reader (expectations, reports, eval,
//! tests) share this type, so a renamed key breaks the build instead of a test.

use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::executor::ExecutorCounters;
use crate::graph::GraphCounts;
use crate::memory::SubgoalRef;
use crate::state::Pose2;
use crate::tool_api::Feedback;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DecisionLine {
    pub decision: u32,
    /// Environment steps spent when the line was written.
    pub step: u32,
    pub t_s: f64,
    pub pose: Pose2,
    /// The floor number memory files the decision under, on maps that climb steps (the
    /// viewer shows each decision on its floor's map).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub floor: Option<usize>,
    /// Observations taken during the decision, in order.
    #[serde(default)]
    pub observation_ids: Vec<String>,
    /// The run-folder frame shown for the decision (`frames/ob-NNNNNN.jpg`).
    #[serde(default)]
    pub frame: Option<String>,
    #[serde(default)]
    pub subgoal: Option<SubgoalRef>,
    /// The TODO list after the decision (progress memory snapshot).
    #[serde(default)]
    pub todos: Value,
    #[serde(default)]
    pub graph: GraphCounts,
    /// The retrieval set R_t: place ids and the rendered text the planner read.
    #[serde(default)]
    pub retrieval: Option<Value>,
    /// The planner call: role, prompt, reply, latency, tokens, attempts.
    #[serde(default)]
    pub planner: Option<Value>,
    /// The proposal as the planner (or script) made it.
    #[serde(default)]
    pub proposal: Option<Value>,
    #[serde(default)]
    pub validation: Option<Validation>,
    #[serde(default)]
    pub tool: Option<String>,
    #[serde(default)]
    pub args: Option<Value>,
    #[serde(default)]
    pub feedback: Option<Feedback>,
    /// The stop checks with their measured values (`{"skipped": true}` without validation).
    #[serde(default)]
    pub stop_checks: Option<Value>,
    #[serde(default)]
    pub events: Vec<EventNote>,
    /// Applied TODO updates, and refused ones as `{"rejected": ...}`.
    #[serde(default)]
    pub todo_updates: Vec<Value>,
    /// The planner reply's free-text fields (`progress_analysis`, `reasoning_todo`,
    /// `reasoning_action`, `place_summary`), when it gave any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reasoning: Option<Value>,
    #[serde(default)]
    pub executor: ExecutorCounters,
    #[serde(default)]
    pub map: MapCounts,
    /// The grounding box drawn on the decision's frame, pixels.
    #[serde(default, rename = "box")]
    pub box_px: Option<[f64; 4]>,
    #[serde(default)]
    pub nav_target: Option<[f64; 2]>,
    #[serde(default)]
    pub script_error: Option<String>,
    pub terminal: bool,
    #[serde(default)]
    pub terminal_reason: Option<String>,
    /// Set when the line was over the size limit: which fields were emptied to fit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub truncated: Option<Value>,
}

/// How validation judged the decision's proposal.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Validation {
    pub accepted: bool,
    /// `ok`, or the rejection's reason code.
    pub reason: String,
    pub detail: String,
}

/// Something that happened during a decision: a failure recorded in reflection memory, an
/// accepted stop, an injected fault, a script's log line.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct EventNote {
    pub kind: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub event_id: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub detail: Option<String>,
    /// `planner_unavailable`: how many calls failed before the endpoint was given up on.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub failed_calls: Option<u32>,
    /// `planner_unavailable`: whether one reply (401/403/404) was final on its own.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub final_failure: Option<bool>,
}

impl EventNote {
    pub fn new(kind: &str) -> Self {
        Self {
            kind: kind.to_string(),
            event_id: None,
            reason: None,
            detail: None,
            failed_calls: None,
            final_failure: None,
        }
    }
    pub fn detail(mut self, detail: impl Into<String>) -> Self {
        self.detail = Some(detail.into());
        self
    }
    pub fn reason(mut self, reason: impl Into<String>) -> Self {
        self.reason = Some(reason.into());
        self
    }
    pub fn event_id(mut self, id: impl Into<String>) -> Self {
        self.event_id = Some(id.into());
        self
    }
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct MapCounts {
    pub explored_cells: usize,
    pub frontiers: usize,
}

impl DecisionLine {
    /// The feedback's failure type, if the call failed or was rejected.
    pub fn failure_type(&self) -> Option<&str> {
        self.feedback.as_ref().and_then(|f| f.failure_kind())
    }

    /// A field of the stop checks (`reason`, `mode`, `accepted`, `depth_median_m`...).
    pub fn stop_check(&self, key: &str) -> Option<&Value> {
        self.stop_checks.as_ref().and_then(|s| s.get(key))
    }
}

/// Read an events.jsonl, skipping a truncated last line (a crash mid-write) and any line
/// that is not a decision line.
pub fn read_decision_lines(path: &std::path::Path) -> std::io::Result<Vec<DecisionLine>> {
    let text = std::fs::read_to_string(path)?;
    Ok(text
        .lines()
        .filter_map(|l| serde_json::from_str(l).ok())
        .collect())
}

impl std::fmt::Display for DecisionLine {
    /// The line as it is in events.jsonl (for messages and assertions).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match serde_json::to_string(self) {
            Ok(text) => f.write_str(&text),
            Err(_) => write!(f, "decision {}", self.decision),
        }
    }
}
