//! `--reuse RUN`: iterate on a prompt flow for the price of what changed. The run's calls
//! are matched to the recorded run's in call order; while every request so far has been
//! byte-identical to the recorded one at the same position (the same request hash that
//! record/replay use), the recorded reply answers it and no request is sent. From the first
//! request that differs, every call goes to the endpoint, even one that happens to equal a
//! later recorded request: after an edit the episode is in a state the recording never saw,
//! so only the unchanged prefix is known to be the same.
//!
//! Only calls that got a reply are reused; a recorded failure (timeout, HTTP error) is a
//! point of departure like a changed request, so the endpoint is asked again.

use super::cache::request_hash;
use super::call::{CallOutcome, CallRecord, CallSource, ChatBackend, LlmFailure, ReusedFrom};
use super::llm::LlmClient;
use super::options::BboxScale;
use super::request::ChatRequest;
use super::roles::Role;
use super::secret::Redactor;
use super::transcript::TranscriptEntry;
use serde::{Deserialize, Serialize};

/// A network client that first answers from a recording, for as long as the requests match.
#[derive(Debug)]
pub struct ReusePlanner {
    live: LlmClient,
    /// The recorded run as given to `--reuse` (written into every reused record).
    from: String,
    recorded: Vec<TranscriptEntry>,
    /// Calls answered so far (reused or sent).
    calls: u64,
    /// This run's call index at which the requests parted from the recording.
    parted_at: Option<u64>,
}

impl ReusePlanner {
    /// `recorded`: the recorded run's transcript entries, in call order.
    pub fn new(live: LlmClient, from: impl Into<String>, recorded: Vec<TranscriptEntry>) -> Self {
        Self {
            live,
            from: from.into(),
            recorded,
            calls: 0,
            parted_at: None,
        }
    }

    /// Calls answered from the recording so far.
    pub fn reused(&self) -> u64 {
        self.parted_at.unwrap_or(self.calls)
    }

    /// The call index (0-based) of the first request that was not reused, once there was one.
    pub fn parted_at(&self) -> Option<u64> {
        self.parted_at
    }

    /// The recorded call that answers `req` as call `index`, if the prefix still holds.
    fn recorded_reply(&self, index: u64, req: &ChatRequest) -> Option<CallRecord> {
        let entry = self.recorded.get(usize::try_from(index).ok()?)?;
        // Hashed as the client hashes what it sends: the role's model, tools as sent.
        let model = self.live.config().model_for(req.role);
        let hash = request_hash(model, &self.live.effective_request(req));
        if entry.request_hash != hash
            || entry.role != req.role
            || entry.record.outcome != CallOutcome::Ok
        {
            return None;
        }
        let mut record = entry.record.clone();
        record.source = CallSource::Reused;
        record.reused_from = Some(ReusedFrom {
            run: self.from.clone(),
            call: entry.call,
        });
        Some(record)
    }
}

impl ChatBackend for ReusePlanner {
    fn model(&self) -> &str {
        ChatBackend::model(&self.live)
    }

    fn complete(&mut self, req: &ChatRequest) -> Result<CallRecord, LlmFailure> {
        let index = self.calls;
        self.calls += 1;
        if self.parted_at.is_none() {
            if let Some(record) = self.recorded_reply(index, req) {
                return Ok(record);
            }
            self.parted_at = Some(index);
        }
        self.live.complete(req)
    }

    fn reuse_source(&self) -> Option<&str> {
        Some(&self.from)
    }

    fn redactor(&self) -> Redactor {
        ChatBackend::redactor(&self.live)
    }

    fn bbox_scale(&self, role: Role) -> BboxScale {
        ChatBackend::bbox_scale(&self.live, role)
    }
}

/// What a run with `--reuse` took from its recording (metrics.json `reuse`): read off the
/// run's own transcript, so it says what was recorded, call by call.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReuseReport {
    /// The recorded run, as given to `--reuse`.
    pub from: String,
    /// Calls answered from the recording.
    pub reused_calls: u64,
    /// Calls that went to the endpoint (or failed before it).
    pub sent_calls: u64,
    /// The run's first call that was not reused (0-based; its index in transcripts.jsonl).
    pub parted_at_call: Option<u64>,
    /// The decision that call was made for: where the edited flow parted from the recording.
    pub parted_at_decision: Option<u32>,
}

impl ReuseReport {
    pub fn of_transcript(from: &str, entries: &[TranscriptEntry]) -> Self {
        let reused = |e: &&TranscriptEntry| e.record.source == CallSource::Reused;
        let parted = entries.iter().find(|e| !reused(e));
        let reused_calls = entries.iter().filter(reused).count() as u64;
        Self {
            from: from.to_string(),
            reused_calls,
            sent_calls: entries.len() as u64 - reused_calls,
            parted_at_call: parted.map(|e| e.call),
            parted_at_decision: parted.and_then(|e| e.decision),
        }
    }
}
