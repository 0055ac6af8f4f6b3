//! Progress memory: the task's TODO list and the invariants the planner cannot break
//! (paper §3.1.3). At most one item is active; `completed` needs a result and evidence
//! that exists; `blocked` needs a reason; updates address `todo_id`, never list position.

use std::collections::{BTreeSet, HashSet};

use serde::{Deserialize, Serialize};

use super::rejection::{RejectCode, Rejection};

/// The four subgoal states of the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TodoStatus {
    Pending,
    Active,
    Completed,
    Blocked,
}

impl TodoStatus {
    pub fn as_str(&self) -> &'static str {
        match self {
            TodoStatus::Pending => "pending",
            TodoStatus::Active => "active",
            TodoStatus::Completed => "completed",
            TodoStatus::Blocked => "blocked",
        }
    }

    /// Parses the planner's spelling, including the synonyms an MLLM tends to write
    /// (`done`, `in_progress`, `todo`...); anything else is `None` (the caller rejects it,
    /// naming [`STATUS_SPELLINGS`]).
    pub fn parse(s: &str) -> Option<Self> {
        let key = s.trim().to_ascii_lowercase().replace(['-', ' '], "_");
        STATUS_ALIASES
            .iter()
            .find(|(spelling, _)| *spelling == key)
            .map(|(_, status)| *status)
    }
}

/// Accepted status spellings: the four states and their common synonyms. Separators
/// (`-`, space) are read as `_`, case is ignored.
pub const STATUS_ALIASES: [(&str, TodoStatus); 14] = [
    ("pending", TodoStatus::Pending),
    ("todo", TodoStatus::Pending),
    ("open", TodoStatus::Pending),
    ("not_started", TodoStatus::Pending),
    ("active", TodoStatus::Active),
    ("in_progress", TodoStatus::Active),
    ("doing", TodoStatus::Active),
    ("current", TodoStatus::Active),
    ("completed", TodoStatus::Completed),
    ("complete", TodoStatus::Completed),
    ("done", TodoStatus::Completed),
    ("finished", TodoStatus::Completed),
    ("blocked", TodoStatus::Blocked),
    ("unreachable", TodoStatus::Blocked),
];

/// The spellings listed in a rejection of an unknown status.
pub const STATUS_SPELLINGS: &str = "pending, active, completed, blocked (or todo, open, not_started, \
in_progress, doing, current, complete, done, finished, unreachable)";

/// One subgoal. `todo_id` never changes and is never reused, whatever the list order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TodoItem {
    pub todo_id: String,
    pub text: String,
    pub status: TodoStatus,
    pub result: Option<String>,
    /// Only ids the evidence lookup confirmed when the item was completed.
    pub evidence_ids: Vec<String>,
    /// Why the item is blocked (set only while blocked).
    pub reason: Option<String>,
    /// Free-form category the policy uses, e.g. "route" or "object".
    pub kind: String,
}

/// A requested state change, as parsed from the planner's `todo_updates`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TodoUpdate {
    pub todo_id: String,
    pub status: TodoStatus,
    #[serde(default)]
    pub result: Option<String>,
    #[serde(default)]
    pub evidence_ids: Vec<String>,
    #[serde(default)]
    pub reason: Option<String>,
}

/// What an accepted update changed, for the event log.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AppliedUpdate {
    pub todo_id: String,
    pub from: TodoStatus,
    pub to: TodoStatus,
    /// Evidence ids named by the planner that do not exist; dropped, not stored.
    pub dropped_evidence_ids: Vec<String>,
}

/// Answers whether an evidence id names something real: an observation the engine
/// captured or a tool result that succeeded. The progress memory never trusts the
/// planner's word for it.
pub trait EvidenceLookup {
    fn exists(&self, id: &str) -> bool;
}

impl EvidenceLookup for HashSet<String> {
    fn exists(&self, id: &str) -> bool {
        self.contains(id)
    }
}

impl EvidenceLookup for BTreeSet<String> {
    fn exists(&self, id: &str) -> bool {
        self.contains(id)
    }
}

impl<F: Fn(&str) -> bool> EvidenceLookup for F {
    fn exists(&self, id: &str) -> bool {
        self(id)
    }
}

/// The TODO list. Items keep creation order unless `reorder` changes it; ids are
/// `todo-1`, `todo-2`, ... from a counter that only grows.
#[derive(Debug, Clone, Default, Serialize)]
pub struct ProgressMemory {
    pub(super) items: Vec<TodoItem>,
    /// Removed items (tombstones): their ids stay taken and name a clear rejection.
    pub(super) removed: Vec<TodoItem>,
    pub(super) next_id: u64,
}

impl ProgressMemory {
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends a pending item and returns its id.
    pub fn add(&mut self, text: &str, kind: &str) -> String {
        let item = self.new_item(text, kind);
        let todo_id = item.todo_id.clone();
        self.items.push(item);
        todo_id
    }

    /// A fresh pending item under the next id (ids are never reused, tombstones included).
    pub(super) fn new_item(&mut self, text: &str, kind: &str) -> TodoItem {
        self.next_id += 1;
        let todo_id = format!("todo-{}", self.next_id);
        TodoItem {
            todo_id: todo_id.clone(),
            text: text.trim().to_string(),
            status: TodoStatus::Pending,
            result: None,
            evidence_ids: Vec::new(),
            reason: None,
            kind: kind.to_string(),
        }
    }

    pub fn items(&self) -> &[TodoItem] {
        &self.items
    }

    pub fn get(&self, todo_id: &str) -> Option<&TodoItem> {
        self.items.iter().find(|i| i.todo_id == todo_id)
    }

    pub fn active(&self) -> Option<&TodoItem> {
        self.items.iter().find(|i| i.status == TodoStatus::Active)
    }

    /// The subgoal to work on: the active item, else the first pending one in list order.
    pub fn active_or_next(&self) -> Option<&TodoItem> {
        self.active()
            .or_else(|| self.items.iter().find(|i| i.status == TodoStatus::Pending))
    }

    /// True when every item is completed (and there is at least one).
    pub fn all_completed(&self) -> bool {
        !self.items.is_empty() && self.items.iter().all(|i| i.status == TodoStatus::Completed)
    }

    /// Puts the items in the given order (a replan). `order` must name every item exactly
    /// once; ids are unchanged, so later updates still reach the same item.
    pub fn reorder(&mut self, order: &[&str]) -> Result<(), Rejection> {
        let known: HashSet<&str> = self.items.iter().map(|i| i.todo_id.as_str()).collect();
        let named: HashSet<&str> = order.iter().copied().collect();
        if named.len() != order.len() || named != known {
            return Err(Rejection::new(
                RejectCode::MalformedUpdate,
                format!(
                    "reorder must name each of the {} todo ids exactly once",
                    known.len()
                ),
            ));
        }
        let mut old = std::mem::take(&mut self.items);
        for id in order {
            if let Some(pos) = old.iter().position(|i| i.todo_id == *id) {
                self.items.push(old.swap_remove(pos));
            }
        }
        Ok(())
    }

    /// Applies one update or rejects it, leaving the list untouched on rejection.
    pub fn apply_update(
        &mut self,
        update: &TodoUpdate,
        evidence: &dyn EvidenceLookup,
    ) -> Result<AppliedUpdate, Rejection> {
        let reject =
            |code, reason: String| Err(Rejection::new(code, reason).for_todo(&update.todo_id));
        let pos = self.locate(&update.todo_id)?;
        let mut dropped = Vec::new();
        match update.status {
            TodoStatus::Active => {
                if let Some(other) = self.active().filter(|a| a.todo_id != update.todo_id) {
                    return reject(
                        RejectCode::TwoActive,
                        format!(
                            "{} is already active; complete or block it before activating {}",
                            other.todo_id, update.todo_id
                        ),
                    );
                }
            }
            TodoStatus::Completed => {
                let result = update.result.as_deref().map(str::trim).unwrap_or("");
                if result.is_empty() {
                    return reject(
                        RejectCode::MissingResult,
                        "completed needs a non-empty result".into(),
                    );
                }
                if update.evidence_ids.is_empty() {
                    return reject(
                        RejectCode::MissingEvidence,
                        "completed needs at least one evidence id (an observation or a successful tool result)"
                            .into(),
                    );
                }
                let (kept, missing): (Vec<&String>, Vec<&String>) = update
                    .evidence_ids
                    .iter()
                    .partition(|id| evidence.exists(id));
                if kept.is_empty() {
                    return reject(
                        RejectCode::UnknownEvidence,
                        format!("none of the evidence ids exist: {}", join(&missing)),
                    );
                }
                dropped = missing.into_iter().cloned().collect();
            }
            TodoStatus::Blocked => {
                if update
                    .reason
                    .as_deref()
                    .map(str::trim)
                    .unwrap_or("")
                    .is_empty()
                {
                    return reject(RejectCode::MissingReason, "blocked needs a reason".into());
                }
            }
            TodoStatus::Pending => {}
        }

        let item = &mut self.items[pos];
        let from = item.status;
        item.status = update.status;
        // Leaving a state drops what justified it: a revisited item must earn its
        // completion again, an unblocked one no longer carries the old reason.
        match update.status {
            TodoStatus::Completed => {
                item.result = update.result.as_deref().map(|r| r.trim().to_string());
                item.evidence_ids = update
                    .evidence_ids
                    .iter()
                    .filter(|id| !dropped.contains(id))
                    .cloned()
                    .collect();
                item.reason = None;
            }
            TodoStatus::Blocked => {
                item.reason = update.reason.as_deref().map(|r| r.trim().to_string());
                item.result = None;
                item.evidence_ids.clear();
            }
            TodoStatus::Active | TodoStatus::Pending => {
                item.result = None;
                item.evidence_ids.clear();
                item.reason = None;
            }
        }
        Ok(AppliedUpdate {
            todo_id: update.todo_id.clone(),
            from,
            to: update.status,
            dropped_evidence_ids: dropped,
        })
    }

    /// Applies updates in order, each accepted or rejected on its own; a later update
    /// sees the effect of earlier accepted ones (so "complete todo-1, activate todo-2"
    /// in one reply works).
    pub fn apply_updates(
        &mut self,
        updates: &[TodoUpdate],
        evidence: &dyn EvidenceLookup,
    ) -> Vec<Result<AppliedUpdate, Rejection>> {
        updates
            .iter()
            .map(|u| self.apply_update(u, evidence))
            .collect()
    }

    /// Applies parsed planner output: parse failures pass through as rejections.
    pub fn apply_parsed(
        &mut self,
        parsed: Vec<Result<TodoUpdate, Rejection>>,
        evidence: &dyn EvidenceLookup,
    ) -> Vec<Result<AppliedUpdate, Rejection>> {
        parsed
            .into_iter()
            .map(|p| p.and_then(|u| self.apply_update(&u, evidence)))
            .collect()
    }

    /// The events.jsonl `todos` array.
    pub fn snapshot(&self) -> Result<serde_json::Value, serde_json::Error> {
        serde_json::to_value(&self.items)
    }
}

fn join(ids: &[&String]) -> String {
    ids.iter()
        .map(|s| s.as_str())
        .collect::<Vec<_>>()
        .join(", ")
}
