//! Validation before dispatch (paper §3.1): the checks a proposal passes — arguments (in the
//! tool registry), evidence provenance and recency, subgoal consistency, failure history,
//! geometric feasibility — each a function of the harness state and the proposal returning
//! a reason-coded verdict, and the single-use token a passing proposal becomes.

mod evidence;
mod failure_history;
mod proposal;
mod reachable;
mod reason;
mod subgoal;
mod token;

pub use evidence::check_provenance;
pub use failure_history::check_failure_history;
pub use proposal::{OfferedAction, resolve_call};
pub use reachable::{NavPlan, NavTarget, check_reachable};
pub use reason::{RejectReason, Rejection};
pub use subgoal::check_subgoal;
pub use token::{Checked, Plan, Stamp};

#[cfg(test)]
mod tests;
