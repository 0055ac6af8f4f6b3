//! Validate, then dispatch: a proposal becomes a checked, stamped token only through the
//! checks, in order — the call it names, its arguments, evidence provenance and recency,
//! subgoal consistency, failure history, then the tool's own check (e.g. geometric
//! feasibility with the route planned) — and a token runs its tool once, against the state
//! it was checked on.

use std::cell::RefCell;
use std::rc::Rc;

use serde_json::{Value, json};

use super::offered::offered_actions;
use super::registry::ToolRegistry;
use crate::harness::{Harness, HarnessError};
use crate::memory::FailureKind;
use crate::record::Validation;
use crate::tool_api::Feedback;
use crate::validate::{
    Checked, Rejection, Stamp, check_failure_history, check_provenance, check_subgoal, resolve_call,
};

/// Validation before dispatch; every refusal has a reason code and is recorded.
pub fn validate(h: &mut Harness, registry: &ToolRegistry, proposal: &Value) -> Checked {
    h.record_mut().proposal = Some(proposal.clone());
    // Offered ids are only looked up for an id; computing them costs a frontier pass.
    let offered = if proposal.get("action").is_some_and(Value::is_string) {
        offered_actions(h, registry)
    } else {
        Vec::new()
    };
    let (tool, args) = match resolve_call(proposal, &offered) {
        Ok(call) => call,
        Err(rejection) => return reject(h, "?", json!({}), rejection),
    };
    let shared = registry
        .check_args(&tool, &args)
        .and_then(|()| check_provenance(h, &tool, &args))
        .and_then(|()| check_subgoal(h, &tool, &args))
        .and_then(|()| check_failure_history(h, &tool, &args));
    let verdict = shared.and_then(|()| match registry.get(&tool) {
        Some(t) => t.tool().check_sensing(h, &args),
        None => unreachable_tool(&tool),
    });
    match verdict {
        Ok(plan) => {
            h.record_mut().validation = Some(Validation {
                accepted: true,
                reason: "ok".into(),
                detail: String::new(),
            });
            Checked::accepted(&tool, args, Stamp::now(h), plan)
        }
        Err(rejection) => reject(h, &tool, args, rejection),
    }
}

fn unreachable_tool(tool: &str) -> Result<crate::validate::Plan, Rejection> {
    // check_args already refused unknown names; kept so a registry change cannot panic.
    Err(Rejection::new(
        crate::validate::RejectReason::UnknownTool,
        format!("no tool named `{tool}`"),
    ))
}

fn reject(h: &mut Harness, tool: &str, args: Value, rejection: Rejection) -> Checked {
    record_rejection(h, tool, &args, &rejection);
    Checked::rejected(tool, args, Stamp::now(h), rejection)
}

/// A refusal goes to the decision record and reflection memory (the planner sees it next).
fn record_rejection(h: &mut Harness, tool: &str, args: &Value, rejection: &Rejection) {
    h.record_mut().call(tool, args);
    h.record_mut().validation = Some(Validation {
        accepted: false,
        reason: rejection.code().into(),
        detail: rejection.detail.clone(),
    });
    let fb = Feedback::rejected(tool, rejection.code(), rejection.detail.clone());
    h.record_failure(
        FailureKind::ProposalRejected,
        fb.to_json(),
        None,
        &format!("{}: {}", rejection.code(), rejection.detail),
    );
    h.record_mut().reason_last_event(rejection.code());
}

/// What dispatch returned: the feedback of one call, applied to the harness once by
/// `update`. Scripts hold it as an opaque value they can read but not make.
#[derive(Clone)]
pub struct Dispatched {
    feedback: Feedback,
    pending: Rc<RefCell<bool>>,
}

impl Dispatched {
    fn new(feedback: Feedback) -> Self {
        Self {
            feedback,
            pending: Rc::new(RefCell::new(true)),
        }
    }

    pub fn feedback(&self) -> &Feedback {
        &self.feedback
    }

    /// The feedback to apply, once; `None` if this result was already applied.
    pub(crate) fn take(&self) -> Option<Feedback> {
        std::mem::replace(&mut *self.pending.borrow_mut(), false).then(|| self.feedback.clone())
    }
}

/// Dispatch a checked proposal through the registry; a rejection (at validation, or now for
/// a stale or used token) comes back as feedback.
pub fn dispatch(
    h: &mut Harness,
    registry: &ToolRegistry,
    checked: &Checked,
) -> Result<Dispatched, HarnessError> {
    let tool = checked.tool();
    if let Some(r) = checked.rejection() {
        return Ok(Dispatched::new(Feedback::rejected(
            tool,
            r.code(),
            r.detail.clone(),
        )));
    }
    let plan = match checked.redeem(Stamp::now(h)) {
        Ok(plan) => plan,
        Err(r) => {
            record_rejection(h, tool, checked.args(), &r);
            return Ok(Dispatched::new(Feedback::rejected(
                tool,
                r.code(),
                r.detail.clone(),
            )));
        }
    };
    let Some(entry) = registry.get(tool) else {
        return Ok(Dispatched::new(Feedback::failed(
            tool,
            "no_executor",
            format!("tool `{tool}` is not registered"),
        )));
    };
    h.record_mut().call(tool, checked.args());
    h.count_call(tool);
    let mut fb = entry.tool().run(h, checked.args(), plan)?;
    h.register_result(&mut fb);
    Ok(Dispatched::new(fb))
}
