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

/// A navigation executor. `begin` plans to a target; the caller then applies each
/// `ExecStep::Act` to the environment and calls `next_action` with the new pose and whether
/// that action collided, until `ExecStep::Done`.
pub trait NavigationExecutor {
    fn begin(
        &mut self,
        map: &AgentMap,
        pose: Pose2,
        target_xy: [f64; 2],
    ) -> Result<PlanInfo, ExecOutcome>;
    fn next_action(&mut self, map: &AgentMap, pose: Pose2, last_collided: bool) -> ExecStep;
    /// Counters of the current call (since the last `begin`).
    fn counters(&self) -> ExecCounters;
    /// The current planned path (world waypoints, agent first), for dashboards.
    fn path(&self) -> &[[f64; 2]];
}
