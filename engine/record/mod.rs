//! Run folders: provenance, the append-only JSONL event log flushed every step, frames, and
//! the bounds on what a run may write (`limits`).

mod event_log;
pub mod limits;
mod run_dir;

pub use event_log::{JsonlWriter, bounded_line};
pub use run_dir::{
    Claimed, METRICS_FILE, RUN_FILE, RunDir, RunDirError, git_revision, is_run_folder, sha256_hex,
};
