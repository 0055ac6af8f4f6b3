//! Subgoal consistency: the proposal serves the active subgoal, and an approach during the
//! object stage goes to an entity of the target category.

use serde_json::Value;

use super::reason::{RejectReason, Rejection};
use crate::harness::Harness;
use crate::tool_api::ToolName;

pub fn check_subgoal(h: &Harness, tool: &str, args: &Value) -> Result<(), Rejection> {
    let active = h.progress().active();
    if let (Some(todo), Some(a)) = (args.get("todo_id").and_then(Value::as_str), active)
        && todo != a.todo_id
    {
        return Err(Rejection::new(
            RejectReason::SubgoalMismatch,
            format!(
                "the proposal serves {todo} but the active subgoal is {}",
                a.todo_id
            ),
        ));
    }
    if ToolName::NavigateTo.is(tool)
        && let (Some(entity), Some(target)) = (
            args.get("entity_id").and_then(Value::as_str),
            &h.task().target,
        )
        && let Some(e) = h.graph().entity_by_id(entity)
    {
        let object_stage = active.is_none_or(|a| a.kind == "object");
        if object_stage && &e.category != target && !h.task().aliases.contains(&e.category) {
            return Err(Rejection::new(
                RejectReason::SubgoalMismatch,
                format!(
                    "entity {entity} is a {} but the subgoal is to find a {target}",
                    e.category
                ),
            ));
        }
    }
    Ok(())
}
