//! The line of the current decision, assembled as the decision runs and written to
//! events.jsonl (flushed) when it ends.

use serde_json::Value;

use crate::record::{EventNote, Validation};

#[derive(Debug, Clone, Default)]
pub struct DecisionRecord {
    pub observation_ids: Vec<String>,
    pub retrieval: Option<Value>,
    pub planner: Option<Value>,
    pub proposal: Option<Value>,
    pub validation: Option<Validation>,
    pub tool: Option<String>,
    pub args: Option<Value>,
    pub stop_checks: Option<Value>,
    pub events: Vec<EventNote>,
    pub todo_updates: Vec<Value>,
    /// The planner's free-text fields (progress_analysis, reasoning_todo, ...).
    pub reasoning: Option<Value>,
    pub box_px: Option<[f64; 4]>,
    pub script_error: Option<String>,
}

impl DecisionRecord {
    pub fn note(&mut self, event: EventNote) {
        self.events.push(event);
    }

    /// Attach a reason code to the event just noted (a failure recorded a moment ago).
    pub fn reason_last_event(&mut self, reason: &str) {
        if let Some(ev) = self.events.last_mut() {
            ev.reason = Some(reason.to_string());
        }
    }

    /// The tool call the decision made (or that validation refused).
    pub fn call(&mut self, tool: &str, args: &Value) {
        self.tool = Some(tool.to_string());
        self.args = Some(args.clone());
    }
}
