//! UpdateHarnessState: a dispatched call's feedback into working memory, its failure into
//! reflection memory and a graph annotation, then the decision's line in events.jsonl.

use serde_json::Value;

use super::pipeline::Dispatched;
use crate::graph::FailureTarget;
use crate::harness::{Harness, HarnessError};
use crate::memory::FailureKind;
use crate::tool_api::{Feedback, Status};

/// Apply what `dispatch` returned, once. `Ok(false)` means it was applied already.
pub fn update(h: &mut Harness, dispatched: &Dispatched) -> Result<bool, HarnessError> {
    let Some(fb) = dispatched.take() else {
        return Ok(false);
    };
    apply(h, fb)?;
    Ok(true)
}

fn apply(h: &mut Harness, fb: Feedback) -> Result<(), HarnessError> {
    // Even the base agent sees its last feedback; the history beyond it is event memory.
    let step = h.steps();
    h.working_mut().push_feedback(&fb.tool, step, fb.to_json());
    if fb.status == Status::Failed {
        let kind = match fb.failure_kind() {
            Some("unreachable") => Some(FailureKind::UnreachableTarget),
            Some("collision") => Some(FailureKind::Collision),
            Some("no_progress") => Some(FailureKind::NoProgress),
            Some("backtrack_failed") => Some(FailureKind::FailedBacktrack),
            Some("python_exception") => None, // recorded where it was raised
            Some(_) => Some(FailureKind::ToolFailed),
            None => None,
        };
        if let Some(kind) = kind {
            let detail = fb
                .failure
                .as_ref()
                .map(|f| f.detail.clone())
                .unwrap_or_default();
            let observation = h.views().latest().first().cloned();
            let event_id = h.record_failure(kind, fb.to_json(), observation, &detail);
            annotate_navigation_failure(h, &fb, &event_id);
        }
    }
    if h.steps() >= h.max_steps() {
        h.end(false, "step_budget");
    }
    h.finish_decision(Some(fb))
}

/// A failure with a spatial meaning is annotated where it happened: the entity or place it
/// was about, else the current place.
fn annotate_navigation_failure(h: &mut Harness, fb: &Feedback, event_id: &str) {
    let target = if let Some(e) = fb.measurements.get("entity_id").and_then(Value::as_str) {
        FailureTarget::Entity {
            entity_id: e.to_string(),
        }
    } else if let Some(p) = fb.measurements.get("place_id").and_then(Value::as_str) {
        FailureTarget::Place {
            place_id: p.to_string(),
        }
    } else if let Some(p) = h.current_place() {
        FailureTarget::Place {
            place_id: p.to_string(),
        }
    } else {
        return;
    };
    let failure = fb.failure_kind().unwrap_or("failure").to_string();
    h.annotate_failure(&target, &failure, event_id);
}
