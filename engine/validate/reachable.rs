//! Geometric feasibility on the agent's own map, before anything moves: the target is in
//! known space, the executor finds a route, and the agent disk fits where it ends. The plan
//! made here is the one dispatch executes.

use super::reason::{RejectReason, Rejection};
use crate::executor::{ExecOutcome, FmmExecutor, NavigationExecutor, PlanInfo, UnreachableReason};
use crate::geometry::{CellState, disk_free};
use crate::harness::Harness;

/// A resolved navigation target.
#[derive(Debug, Clone)]
pub struct NavTarget {
    /// Where the executor should go.
    pub goal_xy: [f64; 2],
    /// What the planner pointed at (an object surface, a frontier, a place).
    pub requested_xy: [f64; 2],
    pub kind: &'static str,
    pub entity_id: Option<String>,
    pub place_id: Option<String>,
    pub standoff_m: Option<f64>,
}

/// The executor, already planned to the target from the pose it was checked at.
#[derive(Debug, Clone)]
pub struct NavPlan {
    pub executor: FmmExecutor,
    pub plan: PlanInfo,
}

pub fn check_reachable(h: &Harness, target: &NavTarget) -> Result<NavPlan, Rejection> {
    let map = h.map();
    if target.kind == "point" {
        let known = map.state_at(target.requested_xy) != CellState::Unknown
            || map.state_at(target.goal_xy) == CellState::Free;
        if !known {
            return Err(Rejection::new(
                RejectReason::TargetUnknownSpace,
                format!(
                    "({:.2}, {:.2}) is outside the known map; ground it on an observation first",
                    target.requested_xy[0], target.requested_xy[1]
                ),
            ));
        }
    }
    let mut executor = FmmExecutor::new(h.cfg());
    match executor.begin(map, h.pose(), target.goal_xy) {
        Ok(plan) => {
            if !disk_free(map, plan.target_xy, h.cfg().sim.agent_radius_m) {
                return Err(Rejection::new(
                    RejectReason::TargetInObstacle,
                    format!(
                        "the agent disk does not fit at ({:.2}, {:.2})",
                        plan.target_xy[0], plan.target_xy[1]
                    ),
                ));
            }
            Ok(NavPlan { executor, plan })
        }
        Err(ExecOutcome::Unreachable { reason, detail }) => {
            let reason = match reason {
                UnreachableReason::TargetBlocked => RejectReason::TargetInObstacle,
                _ => RejectReason::UnreachableOnMap,
            };
            Err(Rejection::new(reason, detail))
        }
        Err(other) => Err(Rejection::new(
            RejectReason::UnreachableOnMap,
            other.detail(),
        )),
    }
}
