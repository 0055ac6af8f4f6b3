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
    /// The floor the target is on when it is not the active one (a place or entity filed
    /// under another floor, a point given with `floor`): reached by the stairs first.
    pub floor: Option<usize>,
}

/// The executor, already planned to the target from the pose it was checked at.
#[derive(Debug, Clone)]
pub struct NavPlan {
    pub executor: FmmExecutor,
    pub plan: PlanInfo,
}

pub fn check_reachable(h: &Harness, target: &NavTarget) -> Result<NavPlan, Rejection> {
    plan_route(h, target).map_err(|r| match r.reason {
        RejectReason::TargetInObstacle | RejectReason::UnreachableOnMap => {
            step_too_high(h, target).unwrap_or(r)
        }
        _ => r,
    })
}

/// Cells around a target whose surfaces tell what it stands on, metres.
const SURFACE_SEARCH_M: f64 = 0.15;

/// On a map that climbs steps, a target on a surface above the floor that no climbable
/// step reaches (a flight of risers higher than `sim.max_climb_m`, a table top) is refused
/// with the height that stops the agent, not as an obstacle or a missing route.
fn step_too_high(h: &Harness, target: &NavTarget) -> Option<Rejection> {
    let map = h.map();
    if !map.climbs_steps() {
        return None;
    }
    let max_climb = h.cfg().sim.max_climb_m;
    let cell = map.spec().cell_m;
    let n = (SURFACE_SEARCH_M / cell).round() as i32;
    let [x, y] = target.requested_xy;
    // The highest surface (hits within one step of each other; NaN: nothing seen) nearby.
    let top = (-n..=n)
        .flat_map(|i| (-n..=n).map(move |j| [x + f64::from(i) * cell, y + f64::from(j) * cell]))
        .map(|p| map.heights_at(p))
        .filter(|c| f64::from(c.hi - c.lo) <= max_climb)
        .map(|c| f64::from(c.hi))
        .fold(f64::NAN, f64::max);
    (top > max_climb).then(|| {
        Rejection::new(
            RejectReason::StepTooHigh,
            format!(
                "({x:.2}, {y:.2}) is on a surface {top:.2} m above this floor that no step of at most {max_climb:.2} m (sim.max_climb_m) reaches; the agent cannot climb there"
            ),
        )
    })
}

fn plan_route(h: &Harness, target: &NavTarget) -> Result<NavPlan, Rejection> {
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
