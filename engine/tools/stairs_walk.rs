//! `navigate_to {stairs: i}` walks a staircase to its end, not only to the end the map has
//! seen. A flight is seen a few treads at a time, and past 1.8 m (and every 0.6 m on) the
//! active map is swapped for a provisional one of the stairs that starts empty, so the
//! walk goes in legs: each drives to the end of the stairs seen in the wanted direction and
//! ends when the active map changes; the next looks again on the map the agent is on then.
//! A provisional map sees only what the view from the tread shows: the treads within about
//! 0.6 m ahead lie under the camera's lowest ray, too far for a climb chain to bridge, so
//! when it shows no way on, the walk feels its way up (or down) the flight with plain
//! forward moves, which the world refuses at any step the body cannot take.
//! The walk ends on another floor, when no way on is found, or after `MAX_LEGS`.

use serde_json::{Value, json};

use super::drive::{DriveEnd, drive};
use super::nav_target::resolve_target;
use crate::harness::{Harness, HarnessError, STAIRS_RISE_M};
use crate::state::{Action, normalize_angle};
use crate::tool_api::Feedback;
use crate::validate::{NavPlan, check_reachable};

/// Legs one walk may take: the approach, a provisional map every 0.6 m of the upper half of
/// a flight, the floor at the end.
const MAX_LEGS: u32 = 8;
/// A leg that moves the body less than this (and changes no map) ends the walk, metres.
const MIN_LEG_MOVE_M: f64 = 0.25;
/// With no stairs end seen on a provisional map, the walk goes on this far along the
/// flight's heading (the body's at the last map swap), metres.
const STRAIGHT_ON_M: f64 = 1.0;
/// Forward moves of one leg that feels its way (0.75 m: about three 0.27 m treads).
const FEEL_MOVES: u32 = 3;

/// Walk the stairs whose seen end is `goal` (planned as `plan`); `rise_m` says up (+) or
/// down (-). `inject_collisions` applies to the first leg, as for any drive.
pub fn walk_stairs(
    h: &mut Harness,
    tool: &str,
    (goal, plan): ([f64; 2], NavPlan),
    rise_m: f64,
    inject_collisions: u32,
) -> Result<Feedback, HarnessError> {
    let up = rise_m > 0.0;
    let start_xy = h.pose().xy();
    let start_z = h.floors().z_m();
    let steps_before = h.steps();
    let mut fb = drive(
        h,
        tool,
        goal,
        plan,
        inject_collisions,
        DriveEnd::FloorChange,
    )?;
    // The flight's heading: the body's when a map last changed (the swap follows a move
    // up or down the flight), else the heading the first leg ends with.
    let mut flight_yaw = h.pose().yaw_rad;
    let mut legs = 1;
    let mut felt = 0;
    loop {
        if on_another_floor(h, start_z) || legs >= MAX_LEGS || h.budget_left() == 0 {
            break;
        }
        // A failed leg partway up the flight is the map's doing as often as the world's.
        let failed = !fb.is_ok() && fb.failure_kind() != Some("no_progress");
        if failed && !h.floors().on_stairs() {
            break;
        }
        let (from, changes) = (h.pose().xy(), h.floors().changes());
        match if failed {
            Leg::Feel
        } else {
            next_leg(h, up, flight_yaw)
        } {
            Leg::Drive(goal, plan) => {
                fb = drive(h, tool, goal, *plan, 0, DriveEnd::FloorChange)?;
            }
            Leg::Feel => {
                let (moves, blocked_by) = feel_forward(h, flight_yaw)?;
                felt += moves;
                // What the world allowed is the leg's outcome.
                fb = Feedback::ok(tool).with("outcome", "felt_forward");
                if let Some(why) = blocked_by {
                    fb = fb.with("blocked_by", why);
                }
            }
            Leg::None => break,
        }
        legs += 1;
        if h.floors().changes() != changes {
            flight_yaw = h.pose().yaw_rad;
        }
        let moved = h.pose().dist_to(from) >= MIN_LEG_MOVE_M || h.floors().changes() != changes;
        // A leg that failed on the stairs without moving still leaves the feel to try.
        let feel_next = !fb.is_ok() && h.floors().on_stairs();
        if !moved && !feel_next {
            break;
        }
    }
    let reached = on_another_floor(h, start_z);
    Ok(fb
        .steps(h.steps() - steps_before)
        .with("moved_m", h.pose().dist_to(start_xy))
        .with("legs", legs)
        .with("felt_moves", felt)
        .with("floor_reached", reached)
        .with("floor", h.floors().label()))
}

/// The body stands on a known floor at another height than the walk began on.
fn on_another_floor(h: &Harness, start_z: f64) -> bool {
    !h.floors().on_stairs() && (h.floors().z_m() - start_z).abs() >= STAIRS_RISE_M
}

/// What the walk does next.
enum Leg {
    Drive([f64; 2], Box<NavPlan>),
    Feel,
    None,
}

/// The next leg: the first reachable stairs end seen in the walk's direction; else, on a
/// provisional map (which may not see the floor it leads to), straight on along the
/// flight's heading, by the executor if the map shows the way, else feeling forward.
fn next_leg(h: &Harness, up: bool, flight_yaw: f64) -> Leg {
    let ends = h.stairs();
    let ways = ends
        .iter()
        .enumerate()
        .filter(|(_, e)| (e.rise_m > 0.0) == up)
        .map(|(i, _)| json!({ "stairs": i }));
    let pose = h.pose();
    let (s, c) = flight_yaw.sin_cos();
    let ahead = json!({ "target": [pose.x_m + STRAIGHT_ON_M * c, pose.y_m + STRAIGHT_ON_M * s] });
    let on_stairs = h.floors().on_stairs();
    let planned = ways
        .chain(on_stairs.then_some(ahead))
        .find_map(|args: Value| {
            let target = resolve_target(h, &args, None).ok()?;
            let plan = check_reachable(h, &target).ok()?;
            Some(Leg::Drive(target.goal_xy, Box::new(plan)))
        });
    match planned {
        Some(leg) => leg,
        None if on_stairs => Leg::Feel,
        None => Leg::None,
    }
}

/// Turn to the flight's heading, then up to `FEEL_MOVES` forward moves, each view mapped,
/// until one is refused or the active map changes. Returns the forward moves made and why
/// the world refused the last one, if it says.
fn feel_forward(h: &mut Harness, flight_yaw: f64) -> Result<(u32, Option<String>), HarnessError> {
    let half_turn = 0.5 * h.cfg().sim.turn_deg.to_radians();
    loop {
        let err = normalize_angle(flight_yaw - h.pose().yaw_rad);
        if err.abs() <= half_turn || h.budget_left() == 0 {
            break;
        }
        let turn = if err > 0.0 {
            Action::TurnLeft
        } else {
            Action::TurnRight
        };
        h.env_step(turn, false)?;
    }
    let changes = h.floors().changes();
    let mut moves = 0;
    while moves < FEEL_MOVES && h.budget_left() > 0 && h.floors().changes() == changes {
        let step = h.env_step(Action::MoveForward, false)?;
        if step.collided {
            return Ok((moves, step.blocked_by));
        }
        moves += 1;
        h.capture_navigation()?;
    }
    Ok((moves, None))
}
