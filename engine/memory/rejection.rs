//! Reason-coded rejections of planner updates. The `code` is stable (scripts and tests
//! match on it); the `reason` is for humans and the event log.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RejectCode {
    /// Activating an item while another one is active.
    TwoActive,
    /// `completed` without a result text.
    MissingResult,
    /// `completed` without any evidence id.
    MissingEvidence,
    /// `completed` with evidence ids none of which exist.
    UnknownEvidence,
    /// `blocked` without a reason.
    MissingReason,
    UnknownTodo,
    UnknownStatus,
    /// An entry of `todo_updates` that is not a well-formed update object.
    MalformedUpdate,
    /// The planner reply is not JSON at all.
    MalformedJson,
    /// An op on an item that was removed (ids are never reused).
    RemovedTodo,
    /// Removing or rewriting a completed item.
    CompletedKept,
    /// An add or rewrite without text.
    EmptyText,
    /// An add to a full list.
    TooManyTodos,
    /// An `op` other than update, add, remove, rewrite.
    UnknownOp,
}

impl RejectCode {
    pub fn as_str(&self) -> &'static str {
        match self {
            RejectCode::TwoActive => "two_active",
            RejectCode::MissingResult => "missing_result",
            RejectCode::MissingEvidence => "missing_evidence",
            RejectCode::UnknownEvidence => "unknown_evidence",
            RejectCode::MissingReason => "missing_reason",
            RejectCode::UnknownTodo => "unknown_todo",
            RejectCode::UnknownStatus => "unknown_status",
            RejectCode::MalformedUpdate => "malformed_update",
            RejectCode::MalformedJson => "malformed_json",
            RejectCode::RemovedTodo => "removed_todo",
            RejectCode::CompletedKept => "completed_kept",
            RejectCode::EmptyText => "empty_text",
            RejectCode::TooManyTodos => "too_many_todos",
            RejectCode::UnknownOp => "unknown_op",
        }
    }
}

impl std::fmt::Display for RejectCode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A refused update. `todo_id` is set when the update named one; `index` is the
/// position of the entry in the planner's `todo_updates` array when parsed from it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, thiserror::Error)]
#[error("{code}: {reason}")]
pub struct Rejection {
    pub code: RejectCode,
    pub reason: String,
    pub todo_id: Option<String>,
    pub index: Option<usize>,
}

impl Rejection {
    pub fn new(code: RejectCode, reason: impl Into<String>) -> Self {
        Self {
            code,
            reason: reason.into(),
            todo_id: None,
            index: None,
        }
    }

    pub fn for_todo(mut self, todo_id: &str) -> Self {
        self.todo_id = Some(todo_id.to_string());
        self
    }

    pub fn at_index(mut self, index: usize) -> Self {
        self.index = Some(index);
        self
    }
}
