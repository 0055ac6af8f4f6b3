//! `show_map`: the next plan prompt carries the engine-rendered map image (explored space,
//! trajectory, pose, frontiers, places and entities labelled with their ids). Offered when
//! the run's map image mode is `on_request`; refused (`map_image_off`) when it is `off`.

use serde_json::{Value, json};

use super::tool::{Builtin, spec};
use crate::harness::{Harness, HarnessError};
use crate::planner::MapImageMode;
use crate::tool_api::{Feedback, ToolName, ToolSpec};
use crate::validate::{RejectReason, Rejection};

pub struct ShowMap;

impl Builtin for ShowMap {
    type Plan = ();

    fn spec(&self) -> ToolSpec {
        spec(
            ToolName::ShowMap.as_str(),
            "Show a top-down map of the explored area in the next prompt: free and occupied space, your path, pose and heading, frontiers, places and entities labelled with their ids.",
            json!({"type": "object", "properties": {}, "additionalProperties": false}),
        )
    }

    fn check(&self, h: &Harness, _args: &Value) -> Result<(), Rejection> {
        if h.map_image_mode() == MapImageMode::Off {
            return Err(Rejection::new(
                RejectReason::MapImageOff,
                "this run's planner block sets map_image: off",
            ));
        }
        Ok(())
    }

    fn run(&self, h: &mut Harness, _args: &Value, _plan: ()) -> Result<Feedback, HarnessError> {
        h.request_map();
        Ok(Feedback::ok(ToolName::ShowMap.as_str()).with("shown_in", "the next prompt"))
    }
}
