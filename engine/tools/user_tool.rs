//! A Python or Rhai tool as a registry tool: its arguments are checked by its schema only,
//! and it runs on a read-only copy of agent-visible state. Whatever it does wrong becomes
//! `failed` feedback, never an error of the episode.

use std::rc::Rc;

use serde_json::{Value, json};

use super::tool::Tool;
use crate::harness::{Harness, HarnessError};
use crate::memory::FailureKind;
use crate::tool_api::{Feedback, ToolContext, ToolExecutor, ToolSpec, feedback_from_output};
use crate::validate::{Plan, Rejection};

pub struct UserTool {
    spec: ToolSpec,
    executor: Rc<dyn ToolExecutor>,
}

impl UserTool {
    pub fn new(spec: ToolSpec, executor: Rc<dyn ToolExecutor>) -> Self {
        Self { spec, executor }
    }
}

impl Tool for UserTool {
    fn spec(&self) -> ToolSpec {
        self.spec.clone()
    }

    fn check(&self, _h: &Harness, _args: &Value) -> Result<Plan, Rejection> {
        Ok(Box::new(()))
    }

    fn run(&self, h: &mut Harness, args: &Value, _plan: Plan) -> Result<Feedback, HarnessError> {
        let tool = self.spec.name.as_str();
        let ctx = tool_context(h, self.executor.as_ref());
        Ok(match self.executor.run(args, &ctx) {
            Ok(body) => feedback_from_output(tool, &body, |id| h.is_evidence(id))
                .unwrap_or_else(|e| Feedback::failed(tool, "bad_tool_output", e.to_string())),
            Err(e) => {
                let mut fb = Feedback::failed(tool, e.kind, e.message.clone());
                if let Some(tb) = &e.traceback {
                    fb = fb.with("traceback", tb.clone());
                }
                // `update` skips python_exception (built-ins record it where raised), so the
                // reflection record is made here.
                if e.kind == "python_exception" {
                    h.record_failure(
                        FailureKind::ToolFailed,
                        fb.to_json(),
                        None,
                        &format!("{tool}: {}", e.message),
                    );
                }
                fb
            }
        })
    }
}

/// The read-only view a user tool receives (scalars; the frame only if asked for).
fn tool_context(h: &Harness, executor: &dyn ToolExecutor) -> ToolContext {
    let latest = h.views().latest().first();
    let meta = latest.and_then(|id| h.views().meta(id));
    // The heading the current views are labelled from (and `direction` targets resolve
    // against), so a tool's "left" is the planner's left view.
    let pose = h.reference_pose();
    let task = h.task();
    let info = json!({
        "pose": {"x": pose.x_m, "y": pose.y_m, "yaw_deg": pose.yaw_rad.to_degrees()},
        "step": h.steps(),
        "max_steps": h.max_steps(),
        "budget_left": h.budget_left(),
        "task": {
            "kind": task.kind,
            "text": task.summary(),
            "target": task.target,
            "instruction": task.instruction,
        },
        "observation_id": latest,
        "observation_view": meta.map(|m| m.view.clone()),
        "observation_step": meta.map(|m| m.step),
        "observation_fresh": latest.is_some_and(|id| h.is_fresh(id)),
    });
    let frame = if executor.needs().any() {
        latest.and_then(|id| h.views().frame(id))
    } else {
        None
    };
    ToolContext { info, frame }
}
