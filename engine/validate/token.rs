//! The checked proposal: a single-use token that carries the resolved call (with the plan
//! validation made) and a stamp of the state it was checked against. Only validation makes
//! one; dispatch consumes it and refuses it when stale or already used.

use std::any::Any;
use std::cell::RefCell;
use std::rc::Rc;

use serde_json::Value;

use super::reason::{RejectReason, Rejection};
use crate::harness::Harness;

/// What a check was made against: the decision, the environment step and the map.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Stamp {
    pub decision: u32,
    pub step: u32,
    pub map_revision: u64,
}

impl Stamp {
    pub fn now(h: &Harness) -> Self {
        Self {
            decision: h.decision(),
            step: h.steps(),
            map_revision: h.map().revision(),
        }
    }
}

/// A tool's resolved call, in the tool's own type (e.g. navigate_to's target and plan).
pub type Plan = Box<dyn Any>;

struct Inner {
    tool: String,
    args: Value,
    rejection: Option<Rejection>,
    stamp: Stamp,
    plan: RefCell<Option<Plan>>,
}

/// Clones share one token: dispatching any clone uses it up for all.
#[derive(Clone)]
pub struct Checked(Rc<Inner>);

impl Checked {
    pub(crate) fn accepted(tool: &str, args: Value, stamp: Stamp, plan: Plan) -> Self {
        Self(Rc::new(Inner {
            tool: tool.to_string(),
            args,
            rejection: None,
            stamp,
            plan: RefCell::new(Some(plan)),
        }))
    }

    pub(crate) fn rejected(tool: &str, args: Value, stamp: Stamp, rejection: Rejection) -> Self {
        Self(Rc::new(Inner {
            tool: tool.to_string(),
            args,
            rejection: Some(rejection),
            stamp,
            plan: RefCell::new(None),
        }))
    }

    pub fn is_accepted(&self) -> bool {
        self.0.rejection.is_none()
    }
    pub fn tool(&self) -> &str {
        &self.0.tool
    }
    pub fn args(&self) -> &Value {
        &self.0.args
    }
    pub fn rejection(&self) -> Option<&Rejection> {
        self.0.rejection.as_ref()
    }
    pub fn reason(&self) -> &str {
        self.0.rejection.as_ref().map(|r| r.code()).unwrap_or("ok")
    }
    pub fn detail(&self) -> &str {
        self.0
            .rejection
            .as_ref()
            .map(|r| r.detail.as_str())
            .unwrap_or("")
    }
    pub fn stamp(&self) -> Stamp {
        self.0.stamp
    }

    /// Take the plan to run it, if the token is still good for `now`.
    pub(crate) fn redeem(&self, now: Stamp) -> Result<Plan, Rejection> {
        if self.0.stamp != now {
            return Err(Rejection::new(
                RejectReason::StaleProposal,
                format!(
                    "checked at decision {} step {} (map revision {}), now decision {} step {} (map revision {}); validate again",
                    self.0.stamp.decision,
                    self.0.stamp.step,
                    self.0.stamp.map_revision,
                    now.decision,
                    now.step,
                    now.map_revision
                ),
            ));
        }
        self.0.plan.borrow_mut().take().ok_or_else(|| {
            Rejection::new(
                RejectReason::AlreadyDispatched,
                "this checked proposal was already dispatched",
            )
        })
    }
}
