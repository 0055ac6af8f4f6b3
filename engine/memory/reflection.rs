//! Reflection memory: the authoritative record of failure events (paper §3.1.3). The
//! graph only keeps lightweight annotations that point back here by `event_id`.

use serde::{Deserialize, Serialize};

use crate::state::{IdGen, Pose2};

use super::rejection::Rejection;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FailureKind {
    UnreachableTarget,
    InconsistentGrounding,
    Collision,
    NoProgress,
    FailedBacktrack,
    StopRejected,
    ProposalRejected,
    UpdateRejected,
    ToolFailed,
}

impl FailureKind {
    pub const ALL: [FailureKind; 9] = [
        FailureKind::UnreachableTarget,
        FailureKind::InconsistentGrounding,
        FailureKind::Collision,
        FailureKind::NoProgress,
        FailureKind::FailedBacktrack,
        FailureKind::StopRejected,
        FailureKind::ProposalRejected,
        FailureKind::UpdateRejected,
        FailureKind::ToolFailed,
    ];

    pub fn as_str(&self) -> &'static str {
        match self {
            FailureKind::UnreachableTarget => "unreachable_target",
            FailureKind::InconsistentGrounding => "inconsistent_grounding",
            FailureKind::Collision => "collision",
            FailureKind::NoProgress => "no_progress",
            FailureKind::FailedBacktrack => "failed_backtrack",
            FailureKind::StopRejected => "stop_rejected",
            FailureKind::ProposalRejected => "proposal_rejected",
            FailureKind::UpdateRejected => "update_rejected",
            FailureKind::ToolFailed => "tool_failed",
        }
    }

    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.as_str() == s)
    }

    /// Whether the failure says something about a place (worth a graph annotation),
    /// as opposed to a bookkeeping failure of the planner.
    pub fn is_spatial(&self) -> bool {
        matches!(
            self,
            FailureKind::UnreachableTarget
                | FailureKind::InconsistentGrounding
                | FailureKind::Collision
                | FailureKind::NoProgress
                | FailureKind::FailedBacktrack
                | FailureKind::StopRejected
        )
    }
}

/// The subgoal that was active when the failure happened.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct SubgoalRef {
    pub todo_id: String,
    pub text: String,
}

/// A failure as the caller reports it; `record` adds the event id.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NewFailure {
    pub kind: FailureKind,
    pub subgoal: Option<SubgoalRef>,
    pub location: Pose2,
    /// Environment step count.
    pub step: u32,
    /// Seconds since the episode started.
    pub t_s: f64,
    /// The tool feedback (or rejection) that carried the failure.
    pub feedback: serde_json::Value,
    /// The observation that supports the record, if there is one.
    pub observation_id: Option<String>,
    pub detail: String,
}

impl NewFailure {
    /// An `update_rejected` record for a refused TODO update.
    pub fn update_rejected(
        rejection: &Rejection,
        subgoal: Option<SubgoalRef>,
        location: Pose2,
        step: u32,
        t_s: f64,
    ) -> Result<Self, serde_json::Error> {
        Ok(Self {
            kind: FailureKind::UpdateRejected,
            subgoal,
            location,
            step,
            t_s,
            feedback: serde_json::to_value(rejection)?,
            observation_id: None,
            detail: rejection.to_string(),
        })
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FailureEvent {
    pub event_id: String,
    #[serde(flatten)]
    pub failure: NewFailure,
}

/// Append-only: an event is never edited or dropped, so an `event_id` held by a graph
/// annotation always resolves.
#[derive(Debug, Clone, Default, Serialize)]
pub struct ReflectionMemory {
    events: Vec<FailureEvent>,
}

impl ReflectionMemory {
    pub fn new() -> Self {
        Self::default()
    }

    /// Records a failure under a fresh `ev-` id from the episode's id generator.
    pub fn record(&mut self, ids: &mut IdGen, failure: NewFailure) -> &FailureEvent {
        let event_id = ids.event();
        self.events.push(FailureEvent { event_id, failure });
        let last = self.events.len() - 1;
        &self.events[last]
    }

    pub fn get(&self, event_id: &str) -> Option<&FailureEvent> {
        self.events.iter().find(|e| e.event_id == event_id)
    }

    pub fn all(&self) -> &[FailureEvent] {
        &self.events
    }

    pub fn len(&self) -> usize {
        self.events.len()
    }

    pub fn is_empty(&self) -> bool {
        self.events.is_empty()
    }

    pub fn by_kind(&self, kind: FailureKind) -> impl Iterator<Item = &FailureEvent> {
        self.events.iter().filter(move |e| e.failure.kind == kind)
    }

    /// Events recorded while the given TODO was the active subgoal.
    pub fn by_subgoal<'a>(&'a self, todo_id: &'a str) -> impl Iterator<Item = &'a FailureEvent> {
        self.events.iter().filter(move |e| {
            e.failure
                .subgoal
                .as_ref()
                .is_some_and(|s| s.todo_id == todo_id)
        })
    }

    /// The newest `n` events, oldest first (the order a prompt reads them in).
    pub fn recent(&self, n: usize) -> &[FailureEvent] {
        &self.events[self.events.len().saturating_sub(n)..]
    }
}
