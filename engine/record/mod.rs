//! Run folders: provenance, the append-only JSONL event log flushed every step (one typed
//! `DecisionLine` per decision), frames, and the bounds on what a run may write (`limits`).

mod decision_line;
mod event_log;
pub mod names;
pub mod provenance;
mod run_dir;
pub mod untrusted;

pub use decision_line::{DecisionLine, EventNote, MapCounts, Validation, read_decision_lines};
pub use event_log::{JsonlWriter, bounded_line};
pub use run_dir::{
    Claimed, MAP_FILE, MAP_IMAGE, MAX_FLOOR_MAPS, METRICS_FILE, RUN_FILE, RunDir, RunDirError,
    floor_map_image, git_revision, is_run_folder, same_folder, sha256_hex,
};
