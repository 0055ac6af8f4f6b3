//! What the executor reports back to the harness.

use serde::Serialize;

use crate::state::Action;

/// One executor step: an action for the environment, or the end of the call.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum ExecStep {
    Act(Action),
    Done(ExecOutcome),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum UnreachableReason {
    /// No traversable route from the agent to the target on the inflated map.
    NoPath,
    /// The target lies inside an obstacle with no traversable cell within the snap radius.
    TargetBlocked,
    /// Target or pose not finite, or outside any map we can build.
    InvalidInput,
    /// `next_action` before `begin`.
    NotStarted,
}

/// The structured feedback of one executor call.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ExecOutcome {
    Arrived {
        dist_m: f64,
    },
    Collision {
        collisions: u32,
        at_xy: [f64; 2],
    },
    Unreachable {
        reason: UnreachableReason,
        detail: String,
    },
    NoProgress {
        actions_without_progress: u32,
        best_dist_m: f64,
        detail: String,
    },
}

impl ExecOutcome {
    /// The feedback failure type (`None` when arrived).
    pub fn failure_type(&self) -> Option<&'static str> {
        match self {
            ExecOutcome::Arrived { .. } => None,
            ExecOutcome::Collision { .. } => Some("collision"),
            ExecOutcome::Unreachable { .. } => Some("unreachable"),
            ExecOutcome::NoProgress { .. } => Some("no_progress"),
        }
    }

    pub fn is_arrived(&self) -> bool {
        matches!(self, ExecOutcome::Arrived { .. })
    }

    /// One line for logs and feedback details.
    pub fn detail(&self) -> String {
        match self {
            ExecOutcome::Arrived { dist_m } => format!("arrived {dist_m:.2} m from the target"),
            ExecOutcome::Collision { collisions, at_xy } => {
                format!(
                    "{collisions} collisions, last at ({:.2}, {:.2})",
                    at_xy[0], at_xy[1]
                )
            }
            ExecOutcome::Unreachable { detail, .. } => detail.clone(),
            ExecOutcome::NoProgress { detail, .. } => detail.clone(),
        }
    }
}

/// The plan made by `begin` (or the latest replan).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanInfo {
    pub requested_xy: [f64; 2],
    /// Where the executor actually goes (differs when the target was snapped).
    pub target_xy: [f64; 2],
    /// Distance the target was moved out of an obstacle, if it was.
    pub snapped_m: Option<f64>,
    /// Geodesic (FMM) distance from the agent, metres (through unknown at `unknown_speed`).
    pub fmm_distance_m: f64,
    pub path_length_m: f64,
    pub waypoints: usize,
}

/// Per-call counters, as recorded in the event log (`"executor": {...}`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct ExecCounters {
    pub actions: u32,
    pub replans: u32,
    pub collisions: u32,
}

/// Executor counters summed over an episode's calls (events.jsonl `executor`, the dashboard).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct ExecutorCounters {
    pub actions: u32,
    pub replans: u32,
    pub collisions: u32,
    pub calls: u32,
}

impl ExecutorCounters {
    /// Add one executor call's counters.
    pub fn add_call(&mut self, c: ExecCounters) {
        self.actions += c.actions;
        self.replans += c.replans;
        self.collisions += c.collisions;
        self.calls += 1;
    }
}
