//! Event memory upkeep: failures into reflection memory, successful results into citable
//! evidence, the planner's TODO updates into progress memory (under its invariants).

use serde_json::{Value, json};

use super::core::{Harness, HarnessError};
use crate::memory::{AppliedOp, FailureKind, NewFailure, parse_ops, parse_updates};
use crate::record::EventNote;
use crate::tool_api::Feedback;

impl Harness {
    /// Record a failure in reflection memory (always: it is the authoritative trace) and
    /// note it in this decision's events. Returns its event id.
    pub fn record_failure(
        &mut self,
        kind: FailureKind,
        feedback: Value,
        observation_id: Option<String>,
        detail: &str,
    ) -> String {
        let failure = NewFailure {
            kind,
            subgoal: self.active_subgoal_ref(),
            location: self.pose(),
            step: self.steps(),
            t_s: self.elapsed_s(),
            feedback,
            observation_id,
            detail: detail.to_string(),
        };
        let event_id = self
            .reflection
            .record(&mut self.ids, failure)
            .event_id
            .clone();
        self.record.note(
            EventNote::new(kind.as_str())
                .event_id(event_id.clone())
                .detail(detail),
        );
        event_id
    }

    /// A successful tool result becomes citable evidence under a fresh event id.
    pub fn register_result(&mut self, feedback: &mut Feedback) {
        if feedback.is_ok() {
            let id = self.ids.event();
            self.evidence.insert(id.clone());
            feedback.evidence_ids.push(id);
        }
    }

    /// Progress first (paper: update progress before acting): each TODO op (status
    /// update, add, remove, rewrite) is applied or rejected with its reason; rejections go
    /// to reflection memory and are kept for the next prompt. An op that does not serialise
    /// for the event log is an error, not a null entry.
    pub fn apply_todo_updates(&mut self, proposal: &Value) -> Result<(), HarnessError> {
        if !self.switches.memory {
            return Ok(());
        }
        let Some(updates) = proposal.get("todo_updates") else {
            return Ok(());
        };
        self.todo_rejections.clear();
        let parsed = parse_ops(updates);
        let results = self.progress.apply_ops(parsed, &self.evidence);
        for r in results {
            match r {
                // A status update is logged in its original shape (no `op` field).
                Ok(AppliedOp::Update(applied)) => self
                    .record
                    .todo_updates
                    .push(serde_json::to_value(&applied)?),
                Ok(other) => self.record.todo_updates.push(serde_json::to_value(&other)?),
                Err(rejection) => {
                    self.todo_rejections.push(rejection.clone());
                    let failure = NewFailure::update_rejected(
                        &rejection,
                        self.active_subgoal_ref(),
                        self.pose(),
                        self.steps(),
                        self.elapsed_s(),
                    )?;
                    let detail = failure.detail.clone();
                    let event_id = self
                        .reflection
                        .record(&mut self.ids, failure)
                        .event_id
                        .clone();
                    let mut note = EventNote::new("update_rejected")
                        .event_id(event_id)
                        .detail(detail);
                    note.reason = Some(rejection.code.as_str().to_string());
                    self.record.note(note);
                    let value = serde_json::to_value(&rejection)?;
                    self.record.todo_updates.push(json!({"rejected": value}));
                }
            }
        }
        self.on_subgoal_maybe_changed();
        Ok(())
    }

    /// The plan reply's free-text fields go into the decision line; `place_summary` also
    /// annotates the current ST-graph place (its words feed retrieval). Independent of the
    /// memory switch: it is a record of what the planner said.
    pub fn record_reply_notes(&mut self, proposal: &Value) {
        let mut notes = serde_json::Map::new();
        for key in crate::planner::schema::PLAN_NOTES {
            if let Some(text) = proposal.get(key).and_then(Value::as_str)
                && !text.trim().is_empty()
            {
                let text: String = text.trim().chars().take(2000).collect();
                notes.insert(key.to_string(), Value::String(text));
            }
        }
        if notes.is_empty() {
            return;
        }
        if let (Some(Value::String(summary)), Some(place), true) = (
            notes.get("place_summary"),
            self.current_place.clone(),
            self.switches.graph,
        ) && self.graph.annotate_place(&place, summary)
        {
            notes.insert("place_id".into(), Value::String(place));
        }
        self.record.reasoning = Some(Value::Object(notes));
    }

    /// The init role's reply `{todos: [{text, kind}]}` becomes the TODO list; the first
    /// item starts active. Returns how many items were added.
    pub fn init_todos(&mut self, reply: &Value) -> usize {
        if !self.switches.memory {
            return 0;
        }
        let items = reply
            .get("todos")
            .and_then(Value::as_array)
            .cloned()
            .unwrap_or_default();
        let mut added = Vec::new();
        for item in items.iter().take(32) {
            let text = item
                .get("text")
                .and_then(Value::as_str)
                .unwrap_or("")
                .trim();
            if text.is_empty() {
                continue;
            }
            let kind = item.get("kind").and_then(Value::as_str).unwrap_or("route");
            added.push(
                self.progress
                    .add(&text.chars().take(300).collect::<String>(), kind),
            );
        }
        if let Some(first) = added.first() {
            let update = json!([{"todo_id": first, "status": "active"}]);
            let _ = self
                .progress
                .apply_parsed(parse_updates(&update), &self.evidence);
        }
        self.on_subgoal_maybe_changed();
        added.len()
    }

    /// A TODO item a script adds itself (pending; activation goes through updates).
    pub fn add_todo(&mut self, text: &str, kind: &str) -> String {
        self.progress.add(text, kind)
    }

    /// Failure annotations lose weight when the subgoal they were made under is left.
    pub fn on_subgoal_maybe_changed(&mut self) {
        let key = self.subgoal_key();
        if self.last_subgoal_key.as_deref() != Some(key.as_str()) {
            if self.last_subgoal_key.is_some() && self.switches.graph {
                self.graph.on_subgoal_change(&key);
            }
            self.last_subgoal_key = Some(key);
        }
    }

    /// Event memory: the current observation enters working memory (RecordEvent).
    pub fn record_observation_event(&mut self) {
        if let Some(first) = self.views.latest().first().cloned() {
            self.working.set_current_observation(&first);
        }
    }
}
