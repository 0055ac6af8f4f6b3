//! `backtrack`: return to a previously visited graph place and verify arrival (within the
//! tolerance, with a fresh observation).

use serde_json::{Value, json};

use super::cross_floor::{Flight, climb_and_go, flight_for};
use super::drive::{DriveEnd, drive};
use super::tool::{Builtin, spec};
use super::views::{ViewSet, observe_views};
use crate::graph::FailureTarget;
use crate::harness::{Harness, HarnessError};
use crate::record::EventNote;
use crate::tool_api::{Feedback, ToolName, ToolSpec};
use crate::validate::{NavPlan, NavTarget, RejectReason, Rejection, check_reachable};

pub struct Backtrack;

impl Builtin for Backtrack {
    /// The place, the route planned to it (onto the stairs for a place on another floor)
    /// and the flight for a place on another floor.
    type Plan = (String, [f64; 2], NavPlan, Option<Flight>);

    fn spec(&self) -> ToolSpec {
        spec(
            ToolName::Backtrack.as_str(),
            "Return to a previously visited graph place and verify arrival with a fresh observation.",
            json!({"type": "object", "properties": {"place_id": {"type": "string", "pattern": "^pl-[0-9]+$"}}, "required": ["place_id"], "additionalProperties": false}),
        )
    }

    fn check(&self, h: &Harness, args: &Value) -> Result<Self::Plan, Rejection> {
        let p = args.get("place_id").and_then(Value::as_str).unwrap_or("");
        let place = h
            .graph()
            .place_by_id(p)
            .ok_or_else(|| Rejection::new(RejectReason::UnknownPlace, format!("no place `{p}`")))?;
        let floor = Some(place.floor).filter(|&f| h.floors().elsewhere(f));
        let target = place_target(p, place.position, floor);
        if let Some((flight, plan)) = flight_for(h, &target)? {
            return Ok((p.to_string(), place.position, plan, Some(flight)));
        }
        let plan = check_reachable(h, &target)?;
        Ok((p.to_string(), place.position, plan, None))
    }

    fn run(
        &self,
        h: &mut Harness,
        _args: &Value,
        (place_id, position, plan, flight): Self::Plan,
    ) -> Result<Feedback, HarnessError> {
        let tool = ToolName::Backtrack.as_str();
        h.stops_mut().backtracked(&place_id);
        h.targets_mut().moved_away();
        let driven = match flight {
            Some(flight) => {
                let replan = |_: &Harness| Ok(place_target(&place_id, position, None));
                climb_and_go(h, tool, (flight, plan), 0, replan)?.0
            }
            None => drive(h, tool, position, plan, 0, DriveEnd::Outcome)?,
        };
        let dist = h.pose().dist_to(position);
        let observed = observe_views(h, ViewSet::Forward)?;
        let fresh = observed.evidence_ids.first().cloned();
        let arrived = dist <= h.cfg().executor.backtrack_tolerance_m && fresh.is_some();
        let mut fb = if arrived {
            let mut f = Feedback::ok(tool)
                .with("place_id", place_id.clone())
                .with("dist_m", dist);
            if let Some(id) = fresh {
                f = f.evidence(id);
            }
            f
        } else {
            Feedback::failed(
                tool,
                "backtrack_failed",
                format!(
                    "{:.2} m from {place_id} after the executor: {}",
                    dist,
                    driven
                        .failure
                        .as_ref()
                        .map(|f| f.detail.clone())
                        .unwrap_or_default()
                ),
            )
            .with("place_id", place_id.clone())
            .with("dist_m", dist)
        };
        fb.steps_used = driven.steps_used;
        if let Some(walk) = driven.measurements.get("stairs") {
            fb = fb.with("stairs", walk.clone());
        }
        // An event, so a scenario can expect a return to a remembered place.
        h.record_mut().note(
            EventNote::new("backtracked")
                .reason(if arrived { "arrived" } else { "not_arrived" })
                .detail(format!("to {place_id} ({dist:.2} m away after the drive)")),
        );
        if arrived {
            h.contradict_failures(&FailureTarget::Place { place_id });
        }
        Ok(fb)
    }
}

fn place_target(place_id: &str, xy: [f64; 2], floor: Option<usize>) -> NavTarget {
    NavTarget {
        goal_xy: xy,
        requested_xy: xy,
        kind: "place",
        entity_id: None,
        place_id: Some(place_id.into()),
        standoff_m: None,
        floor,
    }
}
