//! Hierarchical event memory (paper §3.1.3): working memory (short-term context),
//! progress memory (the TODO list and its invariants) and reflection memory (the
//! authoritative failure record).

mod ops;
mod parse;
mod progress;
mod reflection;
mod rejection;
mod working;

#[cfg(test)]
mod tests;

pub use ops::{AppliedOp, MAX_TODO_TEXT, MAX_TODOS, TodoOp};
pub use parse::{parse_ops, parse_updates, parse_updates_text};
pub use progress::{
    AppliedUpdate, EvidenceLookup, ProgressMemory, STATUS_SPELLINGS, TodoItem, TodoStatus,
    TodoUpdate,
};
pub use reflection::{FailureEvent, FailureKind, NewFailure, ReflectionMemory, SubgoalRef};
pub use rejection::{RejectCode, Rejection};
pub use working::{FeedbackRecord, PanoramaRecord, TargetHypothesis, WorkingMemory};
