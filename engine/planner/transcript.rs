//! `transcripts.jsonl`: one JSON line per planner call, flushed as it is written so a
//! killed run keeps every call made so far. Lines hold a request summary (text, image
//! hashes, settings), the reply and the call record; replay reads them back. Every line
//! goes through the backend's `Redactor` as it is written.

use super::cache::image_hash;
use super::call::CallRecord;
use super::request::{ChatRequest, ImageSlot};
use super::roles::Role;
use super::secret::Redactor;
use serde::{Deserialize, Serialize};
use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};

pub const TRANSCRIPT_FILE: &str = "transcripts.jsonl";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RequestSummary {
    /// Every text part and image caption, in order (the prompt as the model reads it).
    pub text_parts: Vec<String>,
    pub image_count: usize,
    pub image_hashes: Vec<String>,
    pub image_slots: Vec<ImageSlot>,
    pub temperature: f64,
    pub max_tokens: u32,
    /// Names of the offered function tools, if any.
    pub tools: Vec<String>,
    pub message_count: usize,
}

impl RequestSummary {
    pub fn of(req: &ChatRequest) -> Self {
        let tools = req
            .tools
            .iter()
            .flatten()
            .filter_map(|t| {
                t.pointer("/function/name")
                    .or_else(|| t.get("name"))
                    .and_then(|n| n.as_str())
                    .map(str::to_string)
            })
            .collect();
        Self {
            text_parts: req.text_parts().into_iter().map(str::to_string).collect(),
            image_count: req.image_count(),
            image_hashes: req.images().map(|(u, _)| image_hash(u)).collect(),
            image_slots: req.images().map(|(_, s)| s).collect(),
            temperature: req.temperature,
            max_tokens: req.max_tokens,
            tools,
            message_count: req.messages.len(),
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TranscriptEntry {
    /// 0-based index of the call in the run.
    pub call: u64,
    /// The decision the call was made for (numbered as in events.jsonl); absent in
    /// transcripts written before it was recorded, and for calls made outside a run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub decision: Option<u32>,
    pub role: Role,
    pub request_hash: String,
    pub model: String,
    pub request: RequestSummary,
    pub reply_text: Option<String>,
    pub record: CallRecord,
}

#[derive(Debug, thiserror::Error)]
pub enum TranscriptError {
    #[error("cannot open transcript: {source}: {path}")]
    Open {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("cannot write transcript: {source}: {path}")]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("cannot read transcript line {line}: {message}: {path}")]
    Read {
        path: PathBuf,
        line: usize,
        message: String,
    },
}

/// Append-only writer. Reopening an existing file continues its call numbering.
#[derive(Debug)]
pub struct Transcript {
    path: PathBuf,
    file: File,
    next_call: u64,
    /// The decision the next lines belong to (`set_decision`).
    decision: Option<u32>,
}

impl Transcript {
    pub fn open(path: impl Into<PathBuf>) -> Result<Self, TranscriptError> {
        let path = path.into();
        let existing = match File::open(&path) {
            Ok(f) => BufReader::new(f)
                .lines()
                .map_while(Result::ok)
                .filter(|l| !l.trim().is_empty())
                .count() as u64,
            Err(_) => 0,
        };
        let file = OpenOptions::new()
            .create(true)
            .append(true)
            .open(&path)
            .map_err(|source| TranscriptError::Open {
                path: path.clone(),
                source,
            })?;
        Ok(Self {
            path,
            file,
            next_call: existing,
            decision: None,
        })
    }

    /// `<run_dir>/transcripts.jsonl`.
    pub fn in_run_dir(run_dir: &Path) -> Result<Self, TranscriptError> {
        Self::open(run_dir.join(TRANSCRIPT_FILE))
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    pub fn calls_written(&self) -> u64 {
        self.next_call
    }

    /// The lines written from now on are calls of `decision` (so a comparison of two runs
    /// can say at which decision their requests part).
    pub fn set_decision(&mut self, decision: u32) {
        self.decision = Some(decision);
    }

    /// Writes one line for the call `record` made with `req`, every string of it (prompt
    /// text, reply, errors) through `redactor`, and flushes it. Returns what was written.
    pub fn append(
        &mut self,
        req: &ChatRequest,
        record: &CallRecord,
        redactor: &Redactor,
    ) -> Result<TranscriptEntry, TranscriptError> {
        let mut entry = TranscriptEntry {
            call: self.next_call,
            decision: self.decision,
            role: record.role,
            request_hash: record.request_hash.clone(),
            model: record.model.clone(),
            request: RequestSummary::of(req),
            reply_text: record.reply_text.clone(),
            record: record.clone(),
        };
        if redactor.is_active() {
            redact_entry(&mut entry, redactor);
        }
        let mut line = serde_json::to_string(&entry).map_err(|e| TranscriptError::Write {
            path: self.path.clone(),
            source: std::io::Error::other(e),
        })?;
        line.push('\n');
        let werr = |source| TranscriptError::Write {
            path: self.path.clone(),
            source,
        };
        self.file.write_all(line.as_bytes()).map_err(werr)?;
        self.file.flush().map_err(|source| TranscriptError::Write {
            path: self.path.clone(),
            source,
        })?;
        self.next_call += 1;
        Ok(entry)
    }
}

fn redact_entry(entry: &mut TranscriptEntry, redactor: &Redactor) {
    for t in &mut entry.request.text_parts {
        redactor.redact_in_place(t);
    }
    redactor.redact_opt(&mut entry.reply_text);
    entry.request.tools = entry
        .request
        .tools
        .iter()
        .map(|t| redactor.redact(t))
        .collect();
    entry.record.redact(redactor);
}

/// Reads every entry of a transcript file; a bad line is an error naming it.
pub fn read_transcript(path: &Path) -> Result<Vec<TranscriptEntry>, TranscriptError> {
    let f = File::open(path).map_err(|source| TranscriptError::Open {
        path: path.to_path_buf(),
        source,
    })?;
    let mut out = Vec::new();
    for (i, line) in BufReader::new(f).lines().enumerate() {
        let line = line.map_err(|e| TranscriptError::Read {
            path: path.to_path_buf(),
            line: i + 1,
            message: e.to_string(),
        })?;
        if let Some(entry) = parse_line(&line, i + 1, path)? {
            out.push(entry);
        }
    }
    Ok(out)
}

/// The entries of a transcript already read as `text` (from `path`, named in errors): how
/// a folder read as untrusted input is parsed.
pub fn parse_transcript(text: &str, path: &Path) -> Result<Vec<TranscriptEntry>, TranscriptError> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        if let Some(entry) = parse_line(line, i + 1, path)? {
            out.push(entry);
        }
    }
    Ok(out)
}

fn parse_line(
    line: &str,
    number: usize,
    path: &Path,
) -> Result<Option<TranscriptEntry>, TranscriptError> {
    if line.trim().is_empty() {
        return Ok(None);
    }
    serde_json::from_str(line)
        .map(Some)
        .map_err(|e| TranscriptError::Read {
            path: path.to_path_buf(),
            line: number,
            message: e.to_string(),
        })
}
