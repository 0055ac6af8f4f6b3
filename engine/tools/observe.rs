//! `observe`: the current RGB-D observation — the forward view, or four views at 0/90/180/270
//! degrees (each 30-degree turn costs a step).

use serde_json::{Value, json};

use super::python_faults::python_fault;
use super::tool::{Builtin, spec};
use super::views::{ViewSet, observe_views};
use crate::harness::{Harness, HarnessError, injects};
use crate::scenario::FaultKind;
use crate::tool_api::{Feedback, ToolName, ToolSpec};
use crate::validate::Rejection;

pub struct Observe;

impl Builtin for Observe {
    type Plan = ViewSet;

    fn spec(&self) -> ToolSpec {
        spec(
            ToolName::Observe.as_str(),
            "Capture the current RGB-D observation and agent pose (forward view, or four views at 0/90/180/270 degrees; each 30-degree turn costs one step).",
            json!({"type": "object", "properties": {"views": {"enum": ["forward", "four"]}}, "additionalProperties": false}),
        )
    }

    fn check(&self, _h: &Harness, args: &Value) -> Result<ViewSet, Rejection> {
        Ok(args
            .get("views")
            .and_then(Value::as_str)
            .and_then(ViewSet::parse)
            .unwrap_or(ViewSet::Four))
    }

    fn run(&self, h: &mut Harness, _args: &Value, set: ViewSet) -> Result<Feedback, HarnessError> {
        observe_with_faults(h, ToolName::Observe, set)
    }
}

/// Observation with the scenario's injected Python exception, if one fires on this call.
pub(super) fn observe_with_faults(
    h: &mut Harness,
    tool: ToolName,
    set: ViewSet,
) -> Result<Feedback, HarnessError> {
    if injects(&h.take_faults(tool.as_str()), FaultKind::PythonException) {
        return Ok(python_fault(h, tool.as_str()));
    }
    observe_views(h, set)
}
