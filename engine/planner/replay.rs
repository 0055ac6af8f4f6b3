//! Replay of a recorded run without network: a request is answered from the run's
//! `transcripts.jsonl` by request hash; if the hash is not there (a prompt changed), by
//! call order (the nth call of that role). Which one was used is reported per call.

use super::cache::request_hash;
use super::call::{
    CallOutcome, CallRecord, CallSource, ChatBackend, LlmError, LlmFailure, ReplayReport,
};
use super::options::BboxScale;
use super::request::ChatRequest;
use super::roles::Role;
use super::transcript::{TRANSCRIPT_FILE, TranscriptEntry, TranscriptError, read_transcript};
use std::collections::{HashMap, HashSet, VecDeque};
use std::path::Path;

#[derive(Debug)]
pub struct ReplayPlanner {
    model: String,
    entries: Vec<TranscriptEntry>,
    /// Unused entries per hash, in call order (a request may repeat).
    by_hash: HashMap<String, VecDeque<usize>>,
    by_role: HashMap<Role, Vec<usize>>,
    /// The model each role's calls went to (a run may give roles their own).
    role_model: HashMap<Role, String>,
    role_calls: HashMap<Role, usize>,
    sources: Vec<Option<CallSource>>,
    /// Roles whose recorded boxes were scaled from pixels.
    pixel_roles: HashSet<Role>,
}

impl ReplayPlanner {
    pub fn from_run_dir(dir: &Path) -> Result<Self, TranscriptError> {
        Ok(Self::from_entries(read_transcript(
            &dir.join(TRANSCRIPT_FILE),
        )?))
    }

    pub fn from_entries(entries: Vec<TranscriptEntry>) -> Self {
        let model = entries.first().map(|e| e.model.clone()).unwrap_or_default();
        let mut by_hash: HashMap<String, VecDeque<usize>> = HashMap::new();
        let mut by_role: HashMap<Role, Vec<usize>> = HashMap::new();
        for (i, e) in entries.iter().enumerate() {
            by_hash
                .entry(e.request_hash.clone())
                .or_default()
                .push_back(i);
            by_role.entry(e.role).or_default().push(i);
        }
        let mut role_model = HashMap::new();
        for e in &entries {
            role_model.entry(e.role).or_insert_with(|| e.model.clone());
        }
        let pixel_roles = entries
            .iter()
            .filter(|e| e.record.bbox_image_px.is_some())
            .map(|e| e.role)
            .collect();
        Self {
            model,
            entries,
            by_hash,
            by_role,
            role_model,
            role_calls: HashMap::new(),
            sources: Vec::new(),
            pixel_roles,
        }
    }

    pub fn len(&self) -> usize {
        self.entries.len()
    }

    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// How each call so far was answered (None = missing), in call order.
    pub fn sources(&self) -> &[Option<CallSource>] {
        &self.sources
    }

    pub fn report(&self) -> ReplayReport {
        let mut r = ReplayReport::default();
        for s in &self.sources {
            match s {
                Some(CallSource::ReplayHash) => r.by_hash += 1,
                Some(_) => r.by_order += 1,
                None => r.missing += 1,
            }
        }
        r
    }

    fn lookup(&mut self, req: &ChatRequest) -> (String, Option<(usize, CallSource)>) {
        let nth = *self.role_calls.get(&req.role).unwrap_or(&0);
        self.role_calls.insert(req.role, nth + 1);
        // The live client drops tools unless native tool calling was on; try both forms.
        let model = self.role_model.get(&req.role).unwrap_or(&self.model);
        let hash = request_hash(model, req);
        let mut stripped = req.clone();
        stripped.tools = None;
        for h in [hash.clone(), request_hash(model, &stripped)] {
            if let Some(i) = self.by_hash.get_mut(&h).and_then(VecDeque::pop_front) {
                return (h, Some((i, CallSource::ReplayHash)));
            }
        }
        let by_order = self
            .by_role
            .get(&req.role)
            .and_then(|v| v.get(nth))
            .map(|&i| (i, CallSource::ReplayOrder));
        (hash, by_order)
    }
}

impl ChatBackend for ReplayPlanner {
    fn model(&self) -> &str {
        &self.model
    }

    fn replay_report(&self) -> Option<ReplayReport> {
        Some(self.report())
    }

    /// Pixels when the recording scaled this role's boxes from pixels (the prompts then
    /// asked for pixels, and replaying asks the same).
    fn bbox_scale(&self, role: Role) -> BboxScale {
        if self.pixel_roles.contains(&role) {
            BboxScale::Pixels
        } else {
            BboxScale::Normalized1000
        }
    }

    fn complete(&mut self, req: &ChatRequest) -> Result<CallRecord, LlmFailure> {
        let (hash, found) = self.lookup(req);
        let Some((i, source)) = found else {
            self.sources.push(None);
            let nth = self.role_calls.get(&req.role).copied().unwrap_or(1);
            let have = self.by_role.get(&req.role).map_or(0, Vec::len);
            let mut record = CallRecord::start(hash, req, &self.model, 0);
            let error = LlmError::Replay(format!(
                "no recorded {} call matches (hash not found; call {nth} of this role, transcript has {have})",
                req.role
            ));
            record.error = Some(error.to_string());
            return Err(LlmFailure {
                error,
                record: Box::new(record),
            });
        };
        self.sources.push(Some(source));
        let mut record = self.entries[i].record.clone();
        record.source = source;
        if record.outcome == CallOutcome::Ok {
            return Ok(record);
        }
        let error = LlmError::Replay(format!(
            "recorded call failed: {}",
            record.error.as_deref().unwrap_or("unknown error")
        ));
        Err(LlmFailure {
            error,
            record: Box::new(record),
        })
    }
}
