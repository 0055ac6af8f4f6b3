//! Run folders: provenance, the append-only JSONL event log flushed every step (one typed
//! `DecisionLine` per decision), frames.

mod decision_line;
mod event_log;
pub mod names;
mod run_dir;

pub use decision_line::{DecisionLine, EventNote, MapCounts, Validation, read_decision_lines};
pub use event_log::JsonlWriter;
pub use run_dir::{RunDir, git_revision, new_run_id, sha256_hex};
