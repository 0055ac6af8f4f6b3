//! Progress memory edits beyond status changes (the planner's `op` field): `add` a new
//! item after a given one, `remove` one (a tombstone: its id is never reused), `rewrite`
//! an item's text. Every op keeps the invariants of `progress.rs`; a refused op leaves
//! the list untouched and says why.

use serde::{Deserialize, Serialize};

use super::progress::{EvidenceLookup, ProgressMemory, TodoStatus, TodoUpdate};
use super::rejection::{RejectCode, Rejection};

/// Most items a list may hold (live ones); an MLLM that keeps adding is refused.
pub const MAX_TODOS: usize = 32;
/// Longest item text kept, in characters.
pub const MAX_TODO_TEXT: usize = 300;

/// One entry of the planner's `todo_updates`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "op", rename_all = "snake_case")]
pub enum TodoOp {
    /// A status change (`op` absent or `"update"`).
    Update(TodoUpdate),
    /// A new pending item right after `after` (at the end when `after` is absent).
    Add {
        after: Option<String>,
        text: String,
        kind: String,
    },
    /// Drops a live, not completed item from the list.
    Remove {
        todo_id: String,
        reason: Option<String>,
    },
    /// Replaces the text of a not completed item; id and status stay.
    Rewrite { todo_id: String, text: String },
}

impl TodoOp {
    /// The item the op addresses (for an add: its anchor), for rejections.
    pub fn todo_id(&self) -> Option<&str> {
        match self {
            TodoOp::Update(u) => Some(&u.todo_id),
            TodoOp::Add { after, .. } => after.as_deref(),
            TodoOp::Remove { todo_id, .. } | TodoOp::Rewrite { todo_id, .. } => Some(todo_id),
        }
    }
}

/// What an accepted op changed, for the event log (`op` says which).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "op", rename_all = "snake_case")]
pub enum AppliedOp {
    Update(super::progress::AppliedUpdate),
    Add {
        todo_id: String,
        after: Option<String>,
    },
    Remove {
        todo_id: String,
        from: TodoStatus,
    },
    Rewrite {
        todo_id: String,
        old_text: String,
    },
}

impl ProgressMemory {
    /// Index of the live item `todo_id`, or why there is none (unknown or removed).
    pub(super) fn locate(&self, todo_id: &str) -> Result<usize, Rejection> {
        if let Some(pos) = self.items.iter().position(|i| i.todo_id == todo_id) {
            return Ok(pos);
        }
        let (code, reason) = if self.removed.iter().any(|i| i.todo_id == todo_id) {
            (
                RejectCode::RemovedTodo,
                format!("{todo_id} was removed; its id is not reused"),
            )
        } else {
            (
                RejectCode::UnknownTodo,
                format!("no todo with id {todo_id:?}"),
            )
        };
        Err(Rejection::new(code, reason).for_todo(todo_id))
    }

    /// Removed items, in removal order.
    pub fn removed(&self) -> &[crate::memory::TodoItem] {
        &self.removed
    }

    /// Adds a pending item after `after` (or at the end) and returns its id.
    pub fn add_after(
        &mut self,
        after: Option<&str>,
        text: &str,
        kind: &str,
    ) -> Result<String, Rejection> {
        let text = clean_text(text)?;
        if self.items.len() >= MAX_TODOS {
            return Err(Rejection::new(
                RejectCode::TooManyTodos,
                format!("the list already holds {MAX_TODOS} items; remove one first"),
            ));
        }
        let at = match after {
            Some(anchor) => self.locate(anchor)? + 1,
            None => self.items.len(),
        };
        let item = self.new_item(&text, kind);
        let todo_id = item.todo_id.clone();
        self.items.insert(at, item);
        Ok(todo_id)
    }

    /// Tombstones a live item. Completed items are the record of progress and stay
    /// (reopen one with a status update first).
    pub fn remove(&mut self, todo_id: &str) -> Result<TodoStatus, Rejection> {
        let pos = self.locate(todo_id)?;
        let status = self.items[pos].status;
        if status == TodoStatus::Completed {
            return Err(Rejection::new(
                RejectCode::CompletedKept,
                format!("{todo_id} is completed and stays as the record; set it back to pending before removing it"),
            )
            .for_todo(todo_id));
        }
        let item = self.items.remove(pos);
        self.removed.push(item);
        Ok(status)
    }

    /// Replaces the text of a live, not completed item (its result was earned for the old
    /// text). Returns the old text.
    pub fn rewrite(&mut self, todo_id: &str, text: &str) -> Result<String, Rejection> {
        let text = clean_text(text).map_err(|r| r.for_todo(todo_id))?;
        let pos = self.locate(todo_id)?;
        if self.items[pos].status == TodoStatus::Completed {
            return Err(Rejection::new(
                RejectCode::CompletedKept,
                format!("{todo_id} is completed; its text stays with its result (set it back to pending to rewrite it)"),
            )
            .for_todo(todo_id));
        }
        Ok(std::mem::replace(&mut self.items[pos].text, text))
    }

    /// Applies one op or rejects it, leaving the list untouched on rejection.
    pub fn apply_op(
        &mut self,
        op: &TodoOp,
        evidence: &dyn EvidenceLookup,
    ) -> Result<AppliedOp, Rejection> {
        match op {
            TodoOp::Update(u) => self.apply_update(u, evidence).map(AppliedOp::Update),
            TodoOp::Add { after, text, kind } => {
                let todo_id = self.add_after(after.as_deref(), text, kind)?;
                Ok(AppliedOp::Add {
                    todo_id,
                    after: after.clone(),
                })
            }
            TodoOp::Remove { todo_id, .. } => {
                let from = self.remove(todo_id)?;
                Ok(AppliedOp::Remove {
                    todo_id: todo_id.clone(),
                    from,
                })
            }
            TodoOp::Rewrite { todo_id, text } => {
                let old_text = self.rewrite(todo_id, text)?;
                Ok(AppliedOp::Rewrite {
                    todo_id: todo_id.clone(),
                    old_text,
                })
            }
        }
    }

    /// Applies parsed planner ops in order, each accepted or rejected on its own; a later
    /// op sees the effect of earlier accepted ones (add, then activate the new item).
    pub fn apply_ops(
        &mut self,
        parsed: Vec<Result<TodoOp, Rejection>>,
        evidence: &dyn EvidenceLookup,
    ) -> Vec<Result<AppliedOp, Rejection>> {
        parsed
            .into_iter()
            .map(|p| p.and_then(|op| self.apply_op(&op, evidence)))
            .collect()
    }
}

fn clean_text(text: &str) -> Result<String, Rejection> {
    let text: String = text.trim().chars().take(MAX_TODO_TEXT).collect();
    if text.is_empty() {
        return Err(Rejection::new(
            RejectCode::EmptyText,
            "a todo needs a non-empty text",
        ));
    }
    Ok(text)
}
