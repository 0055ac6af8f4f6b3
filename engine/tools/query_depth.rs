//! `query_depth`: median and std of the depth patch at a box anchor (or pixel) of a view —
//! the uncertainty the stop check trusts or not.

use serde_json::{Value, json};

use super::depth::{depth_feedback, pixel_arg};
use super::python_faults::{python_failure, python_fault};
use super::tool::{Builtin, spec};
use crate::harness::{Harness, HarnessError, injects, magnitude};
use crate::scenario::FaultKind;
use crate::tool_api::{Feedback, ToolName, ToolSpec};
use crate::validate::Rejection;

pub struct QueryDepth;

impl Builtin for QueryDepth {
    type Plan = ();

    fn spec(&self) -> ToolSpec {
        let bbox = json!({"type": "array", "items": {"type": "number", "minimum": 0, "maximum": 1000}, "minItems": 4, "maxItems": 4});
        spec(
            ToolName::QueryDepth.as_str(),
            "Estimate the depth and its uncertainty (median and std of a 5x5 patch) at a grounded region.",
            json!({"type": "object", "properties": {
                "observation_id": {"type": "string", "pattern": "^ob-[0-9]{6}$"},
                "bbox_2d": bbox,
                "pixel": {"type": "array", "items": {"type": "integer", "minimum": 0}, "minItems": 2, "maxItems": 2}
            }, "additionalProperties": false}),
        )
    }

    // Provenance and recency (the view exists and is pose-aligned) are shared checks.
    fn check(&self, _h: &Harness, _args: &Value) -> Result<(), Rejection> {
        Ok(())
    }

    fn run(&self, h: &mut Harness, args: &Value, _plan: ()) -> Result<Feedback, HarnessError> {
        let tool = ToolName::QueryDepth.as_str();
        let faults = h.take_faults(tool);
        if injects(&faults, FaultKind::PythonException) {
            return Ok(python_fault(h, tool));
        }
        let obs_id = args
            .get("observation_id")
            .and_then(Value::as_str)
            .map(str::to_string)
            .or_else(|| h.targets().grounding().map(|g| g.observation_id.clone()));
        let Some(obs_id) = obs_id else {
            return Ok(Feedback::failed(
                tool,
                "no_observation",
                "no observation to measure",
            ));
        };
        let Some(frame) = h.views().frame(&obs_id) else {
            return Ok(Feedback::failed(
                tool,
                "frame_evicted",
                format!("{obs_id} is no longer in memory; observe again"),
            ));
        };
        if injects(&faults, FaultKind::DepthUnavailable) {
            return Ok(Feedback::failed(
                tool,
                "depth_unavailable",
                "the depth sensor returned no data (injected)",
            ));
        }
        let noise = magnitude(&faults, FaultKind::DepthNoise).unwrap_or(0.0);
        let px = pixel_arg(args, &frame, h.targets().grounding());
        let seed = h.seed() + h.steps() as u64;
        match h.measure_depth(&frame, px, noise, seed) {
            Ok(s) => Ok(depth_feedback(
                tool,
                &obs_id,
                px,
                s,
                h.cfg().stop.depth_std_max_m,
            )),
            Err(e) => Ok(python_failure(h, tool, &e)),
        }
    }
}
