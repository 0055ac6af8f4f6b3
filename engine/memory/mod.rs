//! Hierarchical event memory (paper §3.1.3): working memory (short-term context),
//! progress memory (the TODO list and its invariants) and reflection memory (the
//! authoritative failure record).

mod parse;
mod progress;
mod reflection;
mod rejection;
mod working;

#[cfg(test)]
mod tests;

pub use parse::{parse_updates, parse_updates_text};
pub use progress::{
    AppliedUpdate, EvidenceLookup, ProgressMemory, TodoItem, TodoStatus, TodoUpdate,
};
pub use reflection::{FailureEvent, FailureKind, NewFailure, ReflectionMemory, SubgoalRef};
pub use rejection::{RejectCode, Rejection};
pub use working::{FeedbackRecord, PanoramaRecord, TargetHypothesis, WorkingMemory};
