//! `backtrack`: return to a previously visited graph place and verify arrival (within the
//! tolerance, with a fresh observation).

use serde_json::{Value, json};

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
    /// The place and the route planned to it.
    type Plan = (String, [f64; 2], NavPlan);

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
        let target = NavTarget {
            goal_xy: place.position,
            requested_xy: place.position,
            kind: "place",
            entity_id: None,
            place_id: Some(p.into()),
            standoff_m: None,
        };
        let plan = check_reachable(h, &target)?;
        Ok((p.to_string(), place.position, plan))
    }

    fn run(
        &self,
        h: &mut Harness,
        _args: &Value,
        (place_id, position, plan): Self::Plan,
    ) -> Result<Feedback, HarnessError> {
        let tool = ToolName::Backtrack.as_str();
        h.stops_mut().backtracked(&place_id);
        h.targets_mut().moved_away();
        let driven = drive(h, tool, position, plan, 0, DriveEnd::Outcome)?;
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
