//! executor subsystem: the Navigation Executor turns a validated target into discrete
//! actions (plan, local control, replanning) and reports structured outcomes (paper §3.3).
//! The trait keeps the executor replaceable (e.g. by a learned local policy).

mod fmm_executor;
mod marked;
mod outcome;
#[cfg(test)]
mod tests;

pub use fmm_executor::FmmExecutor;
pub use marked::MarkedMap;
pub use outcome::{
    ExecCounters, ExecOutcome, ExecStep, ExecutorCounters, PlanInfo, UnreachableReason,
};

use crate::geometry::AgentMap;
use crate::state::Pose2;

/// What the last action's collision told the executor.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bump {
    /// The action was not blocked.
    Clear,
    /// Blocked where the world's bumper said; that point is already in the map.
    Mapped,
    /// Blocked at a point nobody located (an injected fault): the executor marks the cell
    /// ahead of the agent for the rest of the call.
    Unlocated,
}

/// A navigation executor. `begin` plans to a target; the caller then applies each
/// `ExecStep::Act` to the environment and calls `next_action` with the new pose and what
/// that action bumped into, until `ExecStep::Done`.
pub trait NavigationExecutor {
    fn begin(
        &mut self,
        map: &AgentMap,
        pose: Pose2,
        target_xy: [f64; 2],
    ) -> Result<PlanInfo, ExecOutcome>;
    fn next_action(&mut self, map: &AgentMap, pose: Pose2, bump: Bump) -> ExecStep;
    /// Counters of the current call (since the last `begin`).
    fn counters(&self) -> ExecCounters;
    /// The current planned path (world waypoints, agent first), for dashboards.
    fn path(&self) -> &[[f64; 2]];
}
