//! `observe`: the current RGB-D observation — the forward view, four views at 0/90/180/270
//! degrees, or the novel ones of them (each 30-degree turn costs a step). Without `views`,
//! the scenario's `config.observe.views` (novel unless set).

use serde_json::{Value, json};

use super::python_faults::python_fault;
use super::tool::{Builtin, spec};
use super::views::{ViewSet, observe_views};
use crate::harness::{Harness, HarnessError, injects};
use crate::scenario::FaultKind;
use crate::state::ObserveViews;
use crate::tool_api::{Feedback, ToolName, ToolSpec};
use crate::validate::Rejection;

pub struct Observe;

impl Builtin for Observe {
    type Plan = ViewSet;

    fn spec(&self) -> ToolSpec {
        spec(
            ToolName::Observe.as_str(),
            "Capture the current RGB-D observation and agent pose (forward view; four views at 0/90/180/270 degrees; or novel: forward plus the side views that would show unexplored space or a remembered target, all four at a pose already observed; each 30-degree turn costs one step).",
            json!({"type": "object", "properties": {"views": {"enum": ["forward", "four", "novel"]}}, "additionalProperties": false}),
        )
    }

    fn check(&self, h: &Harness, args: &Value) -> Result<ViewSet, Rejection> {
        let configured = match h.cfg().observe.views {
            ObserveViews::Novel => ViewSet::Novel,
            ObserveViews::Four => ViewSet::Four,
        };
        Ok(args
            .get("views")
            .and_then(Value::as_str)
            .and_then(ViewSet::parse)
            .unwrap_or(configured))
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
