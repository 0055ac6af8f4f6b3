//! `navigate_to`: the Navigation Executor to a validated target — a world point, the floor
//! point under a pixel of a recorded view, a grounded entity, a frontier, a map direction or
//! a graph place. Validation resolves the target and plans the route; the run drives that plan.

use serde_json::{Value, json};

use super::cross_floor::{Flight, climb_and_go, flight_for};
use super::drive::{DriveEnd, drive};
use super::nav_target::resolve_target;
use super::pixel_target::{PixelPoint, is_pixel_target, resolve_pixel};
use super::python_faults::python_fault;
use super::stairs_walk::walk_stairs;
use super::tool::{Builtin, spec};
use crate::geometry::line_of_sight;
use crate::graph::FailureTarget;
use crate::harness::{Harness, HarnessError, injects};
use crate::scenario::FaultKind;
use crate::tool_api::{Feedback, ToolName, ToolSpec};
use crate::validate::{NavPlan, NavTarget, Rejection, check_reachable};

pub struct NavigateTo;

impl Builtin for NavigateTo {
    /// The target, the route (onto the stairs for a target on another floor), the pixel
    /// read for a pixel target, and the flight for a target on another floor.
    type Plan = (NavTarget, NavPlan, Option<PixelPoint>, Option<Flight>);

    fn spec(&self) -> ToolSpec {
        let evidence = json!({"type": "array", "items": {"type": "string"}});
        spec(
            ToolName::NavigateTo.as_str(),
            "Invoke the Navigation Executor for a validated target: a world point, a grounded entity, a frontier, a staircase seen (stairs, on maps that climb steps: walked on past the end seen, leg by leg, until another floor), a map direction, a graph place, or the floor point under a pixel of a recorded view (observation_id with pixel [u, v] in that view's full-size pixels, u right, v down; refused with the measured reason when the pixel is outside the image, has no valid depth or shows a wall).",
            json!({"type": "object", "properties": {
                "target": {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2},
                "observation_id": {"type": "string", "pattern": "^ob-[0-9]{6}$"},
                "pixel": {"type": "array", "items": {"type": "integer"}, "minItems": 2, "maxItems": 2},
                "entity_id": {"type": "string", "pattern": "^en-[0-9]+$"},
                "frontier": {"type": "integer", "minimum": 0},
                "stairs": {"type": "integer", "minimum": 0},
                "floor": {"type": "integer", "minimum": 0},
                "direction": {"enum": ["forward", "left", "right", "behind"]},
                "place_id": {"type": "string", "pattern": "^pl-[0-9]+$"},
                "distance_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 20},
                "standoff_m": {"type": "number", "minimum": 0, "maximum": 3},
                "evidence_ids": evidence,
                "todo_id": {"type": "string"}
            }, "additionalProperties": false, "minProperties": 1}),
        )
    }

    fn check(&self, h: &Harness, args: &Value) -> Result<Self::Plan, Rejection> {
        let target = resolve_target(h, args, None)?;
        if let Some((flight, plan)) = flight_for(h, &target)? {
            return Ok((target, plan, None, Some(flight)));
        }
        let plan = check_reachable(h, &target)?;
        Ok((target, plan, None, None))
    }

    /// A pixel target reads its depth first; then the checks every target passes.
    fn check_sensing(&self, h: &mut Harness, args: &Value) -> Result<Self::Plan, Rejection> {
        if !is_pixel_target(args) {
            return Builtin::check(self, h, args);
        }
        let pixel = resolve_pixel(h, args)?;
        let target = resolve_target(h, args, Some(&pixel))?;
        let plan = check_reachable(h, &target).map_err(|r| {
            let [x, y] = pixel.xy();
            let [u, v] = pixel.pixel;
            let detail = format!(
                "pixel ({u}, {v}) of {} is the floor point ({x:.2}, {y:.2}): {}",
                pixel.observation_id, r.detail
            );
            Rejection::new(r.reason, detail)
        })?;
        Ok((target, plan, Some(pixel), None))
    }

    fn run(
        &self,
        h: &mut Harness,
        args: &Value,
        (mut target, plan, pixel, flight): Self::Plan,
    ) -> Result<Feedback, HarnessError> {
        let tool = ToolName::NavigateTo.as_str();
        let faults = h.take_faults(tool);
        let mut fb = if injects(&faults, FaultKind::Unreachable) {
            Feedback::failed(
                tool,
                "unreachable",
                "the executor found no route (injected)",
            )
            .with("injected", true)
        } else if injects(&faults, FaultKind::PythonException) {
            python_fault(h, tool)
        } else {
            // magnitude = how many forward moves are reported blocked (default one).
            let collide = faults
                .iter()
                .filter(|f| f.inject == FaultKind::Collision)
                .map(|f| f.magnitude.unwrap_or(1.0).max(1.0) as u32)
                .sum();
            let stairs_rise = args
                .get("stairs")
                .and_then(Value::as_u64)
                .and_then(|i| h.stairs().get(i as usize).map(|e| e.rise_m));
            match (flight, stairs_rise) {
                (Some(flight), _) => {
                    let replan = |h: &Harness| resolve_target(h, args, None);
                    let (fb, upstairs) = climb_and_go(h, tool, (flight, plan), collide, replan)?;
                    // Aimed and recorded as resolved on the target's floor.
                    target = upstairs.unwrap_or(target);
                    fb
                }
                (None, Some(rise)) => walk_stairs(h, tool, (target.goal_xy, plan), rise, collide)?,
                (None, None) => drive(h, tool, target.goal_xy, plan, collide, DriveEnd::Outcome)?,
            }
        };
        fb = fb
            .with("kind", target.kind)
            .with("target_xy", json!(target.goal_xy))
            .with("requested_xy", json!(target.requested_xy));
        if let Some(p) = &pixel {
            fb = p.describe(fb);
        }
        if let Some(e) = &target.entity_id {
            fb = fb.with("entity_id", e.clone());
        }
        if let Some(p) = &target.place_id {
            fb = fb.with("place_id", p.clone());
        }
        if let Some(todo) = args.get("todo_id").and_then(Value::as_str) {
            fb = fb.with("todo_id", todo.to_string());
        }
        if let Some(s) = target.standoff_m {
            fb = fb.with("standoff_m", s);
        }
        fb = fb.with(
            "line_of_sight",
            line_of_sight(h.map(), h.pose().xy(), target.requested_xy),
        );
        // A target left on another floor (the stairs walk did not get there) keeps its height.
        let floor_z = target
            .floor
            .and_then(|f| h.floors().z_of(f))
            .unwrap_or(h.floors().z_m());
        h.targets_mut()
            .aim(target.goal_xy, target.requested_xy, floor_z);
        if fb.is_ok() && target.standoff_m.is_some() {
            // An approach that arrived: the next grounding tells whether it is still there.
            h.targets_mut().arrived_at(target.requested_xy);
        }
        if fb.is_ok()
            && let Some(entity_id) = &target.entity_id
        {
            // Arriving at an entity is newer evidence against old failures there.
            h.contradict_failures(&FailureTarget::Entity {
                entity_id: entity_id.clone(),
            });
        }
        Ok(fb)
    }
}
