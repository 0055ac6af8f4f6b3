//! The one interface every tool implements — the eight built-ins, Python and Rhai tools
//! alike: a check step that reads the state and resolves the arguments into the call to
//! run (refusing with a reason), and a run step that acts and returns feedback.

use std::any::Any;

use serde_json::Value;

use crate::harness::{Harness, HarnessError};
use crate::tool_api::{Feedback, ToolSpec};
use crate::validate::{Plan, Rejection};

pub trait Tool {
    fn spec(&self) -> ToolSpec;
    /// Tool-specific checks after the shared ones (arguments, provenance, subgoal, failure
    /// history) passed; the returned plan is what `run` gets.
    fn check(&self, h: &Harness, args: &Value) -> Result<Plan, Rejection>;
    /// The check as validation calls it. A tool whose check must read a sensor first (a
    /// pixel target reads the depth under its pixel) overrides this; the harness is mutable
    /// for that reading only, which changes nothing a token is stamped with.
    fn check_sensing(&self, h: &mut Harness, args: &Value) -> Result<Plan, Rejection> {
        self.check(h, args)
    }
    fn run(&self, h: &mut Harness, args: &Value, plan: Plan) -> Result<Feedback, HarnessError>;
}

/// A built-in tool with its own plan type; `Tool` is implemented for it, so a tool's check
/// and run agree on what passes between them.
pub trait Builtin {
    type Plan: Any;
    fn spec(&self) -> ToolSpec;
    fn check(&self, h: &Harness, args: &Value) -> Result<Self::Plan, Rejection>;
    /// See [`Tool::check_sensing`].
    fn check_sensing(&self, h: &mut Harness, args: &Value) -> Result<Self::Plan, Rejection> {
        Builtin::check(self, h, args)
    }
    fn run(
        &self,
        h: &mut Harness,
        args: &Value,
        plan: Self::Plan,
    ) -> Result<Feedback, HarnessError>;
}

impl<T: Builtin> Tool for T {
    fn spec(&self) -> ToolSpec {
        Builtin::spec(self)
    }

    fn check(&self, h: &Harness, args: &Value) -> Result<Plan, Rejection> {
        Builtin::check(self, h, args).map(|p| Box::new(p) as Plan)
    }

    fn check_sensing(&self, h: &mut Harness, args: &Value) -> Result<Plan, Rejection> {
        Builtin::check_sensing(self, h, args).map(|p| Box::new(p) as Plan)
    }

    fn run(&self, h: &mut Harness, args: &Value, plan: Plan) -> Result<Feedback, HarnessError> {
        match plan.downcast::<T::Plan>() {
            Ok(plan) => Builtin::run(self, h, args, *plan),
            // Dispatch looks the tool up by the token's name, so this means a bug, not input.
            Err(_) => Ok(Feedback::failed(
                &Builtin::spec(self).name,
                "internal_error",
                "the checked call was made by another tool",
            )),
        }
    }
}

pub(crate) fn spec(name: &str, description: &str, parameters: Value) -> ToolSpec {
    ToolSpec {
        name: name.into(),
        description: description.into(),
        parameters,
    }
}
