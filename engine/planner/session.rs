//! What the Rhai host holds for a run: a backend (network client or replay), the run's
//! transcript, the request budget and the re-ask limit. `decide` is one planner
//! decision end to end; nothing in it panics or aborts the episode — every failure ends
//! in the role's safe fallback with the reason and the call records attached.

use super::budget::{self, BudgetError, RequestBudget, TrimReport};
use super::cache::request_hash;
use super::call::ReplayReport;
use super::call::{CallOutcome, CallRecord, ChatBackend};
use super::llm::{LlmClient, LlmConfig};
use super::reask::{PlannerOutcome, plan_with_reask};
use super::replay::ReplayPlanner;
use super::request::ChatRequest;
use super::roles::{RoleTable, fallback_for};
use super::transcript::{Transcript, TranscriptError};
use crate::state::ContextConfig;
use serde::Serialize;
use std::path::Path;

#[derive(Debug, thiserror::Error)]
pub enum SessionError {
    #[error(transparent)]
    Llm(#[from] super::call::LlmError),
    #[error(transparent)]
    Transcript(#[from] TranscriptError),
}

/// One decision's planner result, ready for the event log.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Decision {
    pub outcome: PlannerOutcome,
    /// What the budget dropped (None when the request was refused as too large).
    pub trim: Option<TrimReport>,
    pub budget_error: Option<String>,
}

pub struct PlannerSession {
    backend: Box<dyn ChatBackend + Send>,
    transcript: Option<Transcript>,
    budget: RequestBudget,
    reask_limit: u32,
    roles: RoleTable,
    replay: bool,
}

impl PlannerSession {
    /// A network session writing `<run_dir>/transcripts.jsonl` (if a run dir is given).
    pub fn llm(
        config: LlmConfig,
        context: &ContextConfig,
        run_dir: Option<&Path>,
    ) -> Result<Self, SessionError> {
        let reask_limit = config.reask_limit;
        let roles = config.roles.clone();
        let client = LlmClient::new(config)?;
        Ok(Self::with_backend(
            Box::new(client),
            context,
            reask_limit,
            roles,
            run_dir,
        )?)
    }

    /// Replays `<from_run>/transcripts.jsonl`; the new run (if given) records the replayed
    /// calls so it can be replayed in turn.
    pub fn replay(
        from_run: &Path,
        context: &ContextConfig,
        reask_limit: u32,
        roles: RoleTable,
        run_dir: Option<&Path>,
    ) -> Result<Self, SessionError> {
        let backend = ReplayPlanner::from_run_dir(from_run)?;
        let mut s = Self::with_backend(Box::new(backend), context, reask_limit, roles, run_dir)?;
        s.replay = true;
        Ok(s)
    }

    pub fn with_backend(
        backend: Box<dyn ChatBackend + Send>,
        context: &ContextConfig,
        reask_limit: u32,
        roles: RoleTable,
        run_dir: Option<&Path>,
    ) -> Result<Self, TranscriptError> {
        let transcript = run_dir.map(Transcript::in_run_dir).transpose()?;
        Ok(Self {
            backend,
            transcript,
            budget: RequestBudget::from(context),
            reask_limit,
            roles,
            replay: false,
        })
    }

    pub fn roles(&self) -> &RoleTable {
        &self.roles
    }

    pub fn budget(&self) -> &RequestBudget {
        &self.budget
    }

    pub fn model(&self) -> &str {
        self.backend.model()
    }

    pub fn is_replay(&self) -> bool {
        self.replay
    }

    /// How replayed calls were matched (hash or call order); None for a network session.
    pub fn replay_report(&self) -> Option<ReplayReport> {
        self.backend.replay_report()
    }

    /// Trims `req` to the budget, asks (with re-asks), falls back to `fallback_for(role)`.
    /// Blocks on the network: call it without holding the Python GIL.
    pub fn decide(&mut self, mut req: ChatRequest) -> Decision {
        let model = self.backend.model().to_string();
        match budget::enforce(&self.budget, &mut req, &model) {
            Ok(trim) => {
                let outcome = plan_with_reask(
                    self.backend.as_mut(),
                    &req,
                    self.reask_limit,
                    Some(fallback_for(req.role)),
                    self.transcript.as_mut(),
                );
                Decision {
                    outcome,
                    trim: Some(trim),
                    budget_error: None,
                }
            }
            Err(e) => self.refused(&req, &model, e),
        }
    }

    /// A request that cannot fit is never sent; it is recorded as `not_sent` and the
    /// fallback is used.
    fn refused(&mut self, req: &ChatRequest, model: &str, e: BudgetError) -> Decision {
        let mut record = CallRecord::start(
            request_hash(model, req),
            req,
            model,
            budget::request_bytes(req, model),
        );
        record.outcome = CallOutcome::NotSent;
        record.error = Some(e.to_string());
        let redactor = self.backend.redactor();
        let transcript_error = self
            .transcript
            .as_mut()
            .and_then(|t| t.append(req, &record, &redactor).err())
            .map(|e| e.to_string());
        let outcome = PlannerOutcome {
            value: Some(fallback_for(req.role)),
            records: vec![record],
            fallback_used: true,
            reasks: 0,
            error: Some(e.to_string()),
            transcript_error,
        };
        Decision {
            outcome,
            trim: None,
            budget_error: Some(e.to_string()),
        }
    }
}

impl std::fmt::Debug for PlannerSession {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PlannerSession")
            .field("model", &self.backend.model())
            .field("replay", &self.replay)
            .field("budget", &self.budget)
            .field("reask_limit", &self.reask_limit)
            .finish()
    }
}
