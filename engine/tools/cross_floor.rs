//! Targets on another floor. A place or an entity that memory files under another floor, or
//! a point given with `floor`, is reached by the stairs: validation picks the nearest way
//! onto a flight that goes the right way (up to a higher floor, down to a lower one) on this
//! floor's map, a staircase's far end seen or a frontier on a staircase, and plans the route
//! onto it; the run walks the flight (stairs_walk.rs) and, on the target's floor, plans and
//! drives to the target on that floor's map.

use serde_json::json;

use super::drive::{DriveEnd, drive};
use super::nav_target::resolve_target;
use super::stairs_walk::walk_stairs;
use super::views::{ViewSet, observe_views};
use crate::harness::{Harness, HarnessError, stairs_direction};
use crate::tool_api::Feedback;
use crate::validate::{NavPlan, NavTarget, RejectReason, Rejection, check_reachable};

/// The staircase a cross-floor target is reached by.
#[derive(Debug, Clone)]
pub struct Flight {
    /// The target's floor number.
    pub floor: usize,
    /// The staircase's far end seen, where the walk's first leg goes.
    pub stairs_xy: [f64; 2],
    /// Up (+) or down (-), as the staircase was offered.
    pub rise_m: f64,
}

/// The flight to take and the route onto it, or `None` for a target on the active floor.
pub fn flight_for(h: &Harness, target: &NavTarget) -> Result<Option<(Flight, NavPlan)>, Rejection> {
    let Some(floor) = target.floor else {
        return Ok(None);
    };
    let what = match (&target.place_id, &target.entity_id) {
        (Some(p), _) => format!("place {p}"),
        (_, Some(e)) => format!("entity {e}"),
        _ => format!(
            "({:.2}, {:.2})",
            target.requested_xy[0], target.requested_xy[1]
        ),
    };
    let z = h.floors().z_of(floor).ok_or_else(|| {
        let walked: Vec<String> = h
            .floors()
            .known_z_m()
            .iter()
            .map(|z| format!("{z:.2} m"))
            .collect();
        Rejection::new(
            RejectReason::UnknownFloor,
            format!(
                "floor {floor} has not been walked (floors walked at {})",
                walked.join(", ")
            ),
        )
    })?;
    let up = z > h.floors().z_m();
    let dir = if up { "up" } else { "down" };
    let pose = h.pose();
    // Ways onto the flight, as the planner is offered them: a staircase's far end seen or a
    // frontier on a staircase (its last tread seen); the nearest the executor reaches.
    let ends = h.stairs().into_iter().enumerate();
    let ends = ends
        .filter(|(_, e)| (e.rise_m > 0.0) == up)
        .map(|(i, e)| (json!({ "stairs": i }), e.rise_m));
    let frontiers = h.frontiers().into_iter().enumerate();
    let frontiers = frontiers
        .filter(|(_, f)| stairs_direction(f.rise_m) == Some(dir))
        .map(|(i, f)| (json!({ "frontier": i }), f.rise_m.unwrap_or_default()));
    let nearest = ends
        .chain(frontiers)
        .filter_map(|(args, rise_m)| {
            let onto = resolve_target(h, &args, None).ok()?;
            let plan = check_reachable(h, &onto).ok()?;
            Some((rise_m, onto.goal_xy, plan))
        })
        .min_by(|a, b| pose.dist_to(a.1).total_cmp(&pose.dist_to(b.1)));
    match nearest {
        Some((rise_m, stairs_xy, plan)) => Ok(Some((
            Flight {
                floor,
                stairs_xy,
                rise_m,
            },
            plan,
        ))),
        None => Err(Rejection::new(
            RejectReason::NoStairsToFloor,
            format!(
                "{what} is on floor {floor} (z {z:.2} m), {dir} from here, and this floor's map shows no stairs {dir} the executor can reach; explore for them first"
            ),
        )),
    }
}

/// Walk the flight, then drive to the target as `replan` resolves it on the floor reached.
/// The feedback is the drive's (or why there was none), with the walk under `stairs` and
/// the steps of both; the target as resolved upstairs (or down) comes back with it.
pub fn climb_and_go(
    h: &mut Harness,
    tool: &str,
    (flight, plan): (Flight, NavPlan),
    inject_collisions: u32,
    replan: impl Fn(&Harness) -> Result<NavTarget, Rejection>,
) -> Result<(Feedback, Option<NavTarget>), HarnessError> {
    let steps_before = h.steps();
    let floor = flight.floor;
    let mut walk = walk_stairs(
        h,
        tool,
        (flight.stairs_xy, plan),
        flight.rise_m,
        inject_collisions,
    )?;
    // A walk that stopped partway (its heading met the side of the flight) is taken up
    // again once from where it stands, when the map shows the stairs on (after a look, if
    // it does not yet).
    let mut walks = 1;
    if h.floors().on_stairs()
        && let Ok(mut again) = replan(h)
    {
        again.floor = Some(floor);
        let mut on = flight_for(h, &again).ok().flatten();
        if on.is_none() {
            observe_views(h, ViewSet::Novel)?;
            on = flight_for(h, &again).ok().flatten();
        }
        if let Some((flight, plan)) = on {
            walk = walk_stairs(h, tool, (flight.stairs_xy, plan), flight.rise_m, 0)?;
            walks += 1;
        }
    }
    // The last walk's legs and moves; the steps of all of them.
    let m = &walk.measurements;
    let stairs = json!({
        "walks": walks,
        "legs": m.get("legs"),
        "felt_moves": m.get("felt_moves"),
        "floor_reached": m.get("floor_reached"),
        "steps": h.steps() - steps_before,
    });
    let (fb, target) = if h.floors().elsewhere(flight.floor) {
        let why = walk
            .failure
            .as_ref()
            .map(|f| format!(": {}", f.detail))
            .unwrap_or_default();
        let fb = Feedback::failed(
            tool,
            "floor_not_reached",
            format!(
                "the stairs walk ended on {}, not on floor {}{why}",
                h.floors().label(),
                flight.floor
            ),
        );
        (fb, None)
    } else {
        match replan(h).and_then(|t| check_reachable(h, &t).map(|p| (t, p))) {
            Ok((target, plan)) => {
                let fb = drive(h, tool, target.goal_xy, plan, 0, DriveEnd::Outcome)?;
                (fb, Some(target))
            }
            Err(r) => {
                let fb = Feedback::failed(
                    tool,
                    "unreachable",
                    format!("on floor {}: {}", flight.floor, r.detail),
                );
                (fb, None)
            }
        }
    };
    let fb = fb
        .steps(h.steps() - steps_before)
        .with("stairs", stairs)
        .with("floor", h.floors().label());
    Ok((fb, target))
}
