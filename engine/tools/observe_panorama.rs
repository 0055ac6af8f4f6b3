//! `observe_panorama`: twelve views at 30-degree headings (twelve steps).

use serde_json::{Value, json};

use super::observe::observe_with_faults;
use super::tool::{Builtin, spec};
use super::views::ViewSet;
use crate::harness::{Harness, HarnessError};
use crate::tool_api::{Feedback, ToolName, ToolSpec};
use crate::validate::Rejection;

pub struct ObservePanorama;

impl Builtin for ObservePanorama {
    type Plan = ();

    fn spec(&self) -> ToolSpec {
        spec(
            ToolName::ObservePanorama.as_str(),
            "Capture a 12-view panorama at 30-degree headings (12 steps).",
            json!({"type": "object", "properties": {}, "additionalProperties": false}),
        )
    }

    fn check(&self, _h: &Harness, _args: &Value) -> Result<(), Rejection> {
        Ok(())
    }

    fn run(&self, h: &mut Harness, _args: &Value, _plan: ()) -> Result<Feedback, HarnessError> {
        observe_with_faults(h, ToolName::ObservePanorama, ViewSet::Panorama)
    }
}
