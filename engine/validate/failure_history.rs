//! Failure history: a target that carries an applicable failure annotation needs new
//! evidence before the same proposal is tried again.

use serde_json::Value;

use super::reason::{RejectReason, Rejection};
use crate::graph::FailureTarget;
use crate::harness::Harness;

pub fn check_failure_history(h: &Harness, tool: &str, args: &Value) -> Result<(), Rejection> {
    if !h.switches().graph {
        return Ok(());
    }
    let key = h.subgoal_key();
    let target = match (
        args.get("entity_id").and_then(Value::as_str),
        args.get("place_id").and_then(Value::as_str),
    ) {
        (Some(e), _) => FailureTarget::Entity {
            entity_id: e.to_string(),
        },
        (None, Some(p)) => FailureTarget::Place {
            place_id: p.to_string(),
        },
        _ => return Ok(()),
    };
    let Ok(annotations) = h.graph().annotations(&target) else {
        return Ok(());
    };
    if let Some(a) = annotations
        .iter()
        .find(|a| h.graph().is_applicable(a, &key))
    {
        return Err(Rejection::new(
            RejectReason::FailureHistory,
            format!(
                "{tool} target carries an applicable `{}` failure (event {}); gather new evidence first",
                a.failure_type,
                a.event_ids.join(", ")
            ),
        ));
    }
    Ok(())
}
