//! What a navigation argument points at: a world point, a pixel's floor point, a grounded
//! entity, a frontier, a graph place or a direction, and where the executor should stop for it.

use serde_json::Value;

use super::pixel_target::PixelPoint;
use crate::geometry::{CellState, disk_free};
use crate::harness::Harness;
use crate::validate::{NavTarget, RejectReason, Rejection};

/// Default walk length for `direction` targets.
const DIRECTION_DEFAULT_M: f64 = 2.0;
/// How far short of a grounded entity an approach stops by default.
const ENTITY_STANDOFF_M: f64 = 0.6;

/// `pixel` is the pixel target already resolved from its depth reading, if the call has one.
pub fn resolve_target(
    h: &Harness,
    args: &Value,
    pixel: Option<&PixelPoint>,
) -> Result<NavTarget, Rejection> {
    let standoff = args.get("standoff_m").and_then(Value::as_f64);
    let floor_arg = args
        .get("floor")
        .and_then(Value::as_u64)
        .map(|f| f as usize);
    if floor_arg.is_some() && args.get("target").is_none() {
        return Err(Rejection::new(
            RejectReason::InvalidArguments,
            "`floor` names the floor of a `target` point; places and entities know theirs",
        ));
    }
    // The floor the target is filed under; the active one unless memory or `floor` says.
    let mut floor = None;
    let (requested, kind, entity_id, place_id) = if let Some(p) = pixel {
        (p.xy(), "pixel", None, None)
    } else if args.get("pixel").is_some() {
        // Only the sensing check reads the depth a pixel needs.
        return Err(Rejection::new(
            RejectReason::InvalidArguments,
            "a pixel target is resolved from its depth reading, which this check did not take",
        ));
    } else if let Some(t) = args.get("target") {
        let xy: [f64; 2] = serde_json::from_value(t.clone())
            .map_err(|e| Rejection::new(RejectReason::InvalidArguments, e.to_string()))?;
        floor = floor_arg;
        (xy, "point", None, None)
    } else if let Some(e) = args.get("entity_id").and_then(Value::as_str) {
        let entity = h.graph().entity_by_id(e).ok_or_else(|| {
            Rejection::new(RejectReason::UnknownEntity, format!("no entity `{e}`"))
        })?;
        floor = Some(entity.floor);
        (entity.position, "entity", Some(e.to_string()), None)
    } else if let Some(i) = args.get("frontier").and_then(Value::as_u64) {
        let list = h.frontiers();
        let f = list.get(i as usize).ok_or_else(|| {
            Rejection::new(
                RejectReason::UnknownFrontier,
                format!("frontier {i} does not exist ({} known)", list.len()),
            )
        })?;
        (f.xy, "frontier", None, None)
    } else if let Some(i) = args.get("stairs").and_then(Value::as_u64) {
        let list = h.stairs();
        let s = list.get(i as usize).ok_or_else(|| {
            Rejection::new(
                RejectReason::UnknownStairs,
                format!("stairs {i} do not exist ({} seen)", list.len()),
            )
        })?;
        (s.xy, "stairs", None, None)
    } else if let Some(p) = args.get("place_id").and_then(Value::as_str) {
        let place = h
            .graph()
            .place_by_id(p)
            .ok_or_else(|| Rejection::new(RejectReason::UnknownPlace, format!("no place `{p}`")))?;
        floor = Some(place.floor);
        (place.position, "place", None, Some(p.to_string()))
    } else if let Some(d) = args.get("direction").and_then(Value::as_str) {
        let want = args
            .get("distance_m")
            .and_then(Value::as_f64)
            .unwrap_or(DIRECTION_DEFAULT_M);
        (direction_target(h, d, want)?, "direction", None, None)
    } else {
        return Err(Rejection::new(
            RejectReason::InvalidArguments,
            "navigate_to needs target, entity_id, frontier, place_id, direction, or observation_id with pixel",
        ));
    };
    if !requested.iter().all(|v| v.is_finite()) {
        return Err(Rejection::new(
            RejectReason::InvalidArguments,
            "target is not finite",
        ));
    }
    // Approaches stop short of the object: back off along the line to the agent.
    let pose = h.pose();
    let default_standoff = (kind == "entity").then_some(ENTITY_STANDOFF_M);
    let goal_xy = match standoff.or(default_standoff) {
        Some(s) if s > 0.0 => {
            let (dx, dy) = (pose.x_m - requested[0], pose.y_m - requested[1]);
            let d = dx.hypot(dy);
            if d <= s {
                [pose.x_m, pose.y_m]
            } else {
                [requested[0] + dx / d * s, requested[1] + dy / d * s]
            }
        }
        _ => requested,
    };
    Ok(NavTarget {
        goal_xy,
        requested_xy: requested,
        kind,
        entity_id,
        place_id,
        standoff_m: standoff,
        floor: floor.filter(|&f| h.floors().elsewhere(f)),
    })
}

/// The farthest known-free point up to `want_m` along a direction relative to the heading
/// the current views are labelled from (the planner's "left" is the left view).
fn direction_target(h: &Harness, dir: &str, want_m: f64) -> Result<[f64; 2], Rejection> {
    let offset = match dir {
        "forward" => 0.0,
        "left" => std::f64::consts::FRAC_PI_2,
        "behind" => std::f64::consts::PI,
        "right" => -std::f64::consts::FRAC_PI_2,
        other => {
            return Err(Rejection::new(
                RejectReason::InvalidArguments,
                format!("unknown direction `{other}`"),
            ));
        }
    };
    let pose = h.reference_pose();
    let cfg = h.cfg();
    let map = h.map();
    let yaw = pose.yaw_rad + offset;
    let (c, s) = (yaw.cos(), yaw.sin());
    let clearance = cfg.sim.agent_radius_m + cfg.map.inflation_margin_m;
    let step = cfg.map.cell_m;
    let mut best = None;
    let mut d = step;
    while d <= want_m {
        let p = [pose.x_m + c * d, pose.y_m + s * d];
        if map.state_at(p) == CellState::Occupied || !disk_free(map, p, clearance) {
            break;
        }
        if map.state_at(p) == CellState::Free {
            best = Some(p);
        }
        d += step;
    }
    match best {
        Some(p) if pose.dist_to(p) >= 0.25 => Ok(p),
        _ => Err(Rejection::new(
            RejectReason::NoFreeSpace,
            format!("no known free space {dir} of the agent"),
        )),
    }
}
