//! The recorded run `--reuse` names, read as untrusted input: a real folder (no symlink),
//! a bounded regular `transcripts.jsonl` whose every line is a transcript entry. Each
//! refusal says what is wrong and where, before anything runs.

use std::path::{Path, PathBuf};

use crate::planner::TranscriptError;
use crate::planner::transcript::{TRANSCRIPT_FILE, TranscriptEntry, parse_transcript};
use crate::record::untrusted::{UntrustedError, is_real_dir, read_record_text};

#[derive(Debug, thiserror::Error)]
pub enum ReuseError {
    #[error(
        "it answers the calls of an LLM planner, and this run's planner is {kind} (use --planner llm)"
    )]
    NotLlm { kind: String },
    #[error("the recorded run folder {what} ({})", .path.display())]
    Folder { path: PathBuf, what: &'static str },
    #[error("the folder holds no {TRANSCRIPT_FILE}: not a run of an LLM planner ({})", .path.display())]
    NoTranscript { path: PathBuf },
    #[error("the recorded transcript records no planner call ({})", .path.display())]
    Empty { path: PathBuf },
    #[error("{0}")]
    Untrusted(UntrustedError),
    #[error("{0}")]
    Transcript(TranscriptError),
    #[error("the recorded run and --out must be different folders ({})", .path.display())]
    IntoSource { path: PathBuf },
}

/// The entries of `dir/transcripts.jsonl`, in call order.
pub fn read_recorded_run(dir: &Path) -> Result<Vec<TranscriptEntry>, ReuseError> {
    if !is_real_dir(dir) {
        let what = if dir.is_symlink() {
            "is a symlink (not followed)"
        } else if dir.exists() {
            "is not a folder"
        } else {
            "is missing"
        };
        return Err(ReuseError::Folder {
            path: dir.to_path_buf(),
            what,
        });
    }
    let path = dir.join(TRANSCRIPT_FILE);
    let text = read_record_text(&path).map_err(|e| {
        if e.is_not_found() {
            ReuseError::NoTranscript { path: path.clone() }
        } else {
            ReuseError::Untrusted(e)
        }
    })?;
    let entries = parse_transcript(&text, &path).map_err(ReuseError::Transcript)?;
    if entries.is_empty() {
        return Err(ReuseError::Empty { path });
    }
    Ok(entries)
}

/// `--reuse` and `--out` naming one folder would have the run overwrite what it reuses.
pub fn check_reuse_target(from: Option<&Path>, out: Option<&Path>) -> Result<(), ReuseError> {
    let (Some(from), Some(out)) = (from, out) else {
        return Ok(());
    };
    if crate::record::same_folder(from, out) {
        return Err(ReuseError::IntoSource {
            path: from.to_path_buf(),
        });
    }
    Ok(())
}
