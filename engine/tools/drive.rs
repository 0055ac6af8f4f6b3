//! Driving the Navigation Executor along a validated plan: each action goes to the world,
//! each new forward view into the map so replanning sees new obstacles.

use crate::executor::{Bump, ExecOutcome, ExecStep, NavigationExecutor};
use crate::harness::{Harness, HarnessError};
use crate::state::Action;
use crate::tool_api::Feedback;
use crate::validate::NavPlan;

/// Run `plan` to its goal. `inject_collisions` forward moves are reported blocked and do not
/// happen (a scenario fault).
pub fn drive(
    h: &mut Harness,
    tool: &str,
    goal: [f64; 2],
    plan: NavPlan,
    inject_collisions: u32,
) -> Result<Feedback, HarnessError> {
    let steps_before = h.steps();
    let start_pose = h.pose();
    let NavPlan {
        executor: mut exec,
        plan,
    } = plan;
    h.targets_mut().set_planned_path(exec.path());
    let mut bump = Bump::Clear;
    let mut injected = inject_collisions;
    let max_actions = h.cfg().executor.max_actions_per_call;
    let mut actions = 0u32;
    let outcome = loop {
        match exec.next_action(h.map(), h.pose(), bump) {
            ExecStep::Done(outcome) => break outcome,
            ExecStep::Act(action) => {
                if h.budget_left() == 0 {
                    break ExecOutcome::NoProgress {
                        actions_without_progress: 0,
                        best_dist_m: h.pose().dist_to(goal),
                        detail: "step budget exhausted".into(),
                    };
                }
                if actions >= max_actions {
                    break ExecOutcome::NoProgress {
                        actions_without_progress: actions,
                        best_dist_m: h.pose().dist_to(goal),
                        detail: format!("{max_actions} actions without arriving"),
                    };
                }
                actions += 1;
                bump = if injected > 0 && action == Action::MoveForward {
                    injected -= 1;
                    h.injected_blocked_move();
                    Bump::Unlocated
                } else {
                    match h.env_step(action, false)? {
                        r if !r.collided => Bump::Clear,
                        r if r.contact_xy.is_some() => Bump::Mapped,
                        _ => Bump::Unlocated,
                    }
                };
                if bump == Bump::Clear {
                    h.capture_navigation()?;
                }
                h.targets_mut().set_planned_path(exec.path());
            }
        }
    };
    let c = exec.counters();
    h.add_executor_call(c);
    let mut fb = outcome_feedback(tool, &outcome, h.steps() - steps_before)?
        .with("path_length_m", plan.path_length_m)
        .with("fmm_distance_m", plan.fmm_distance_m)
        .with("moved_m", start_pose.dist_to(h.pose().xy()))
        .with("replans", c.replans)
        .with("collisions", c.collisions);
    if let Some(s) = plan.snapped_m {
        fb = fb.with("snapped_m", s);
    }
    // Once a second floor was reached the feedback says which one the agent is on.
    if h.floors().several() {
        fb = fb.with("floor", h.floors().label());
    }
    Ok(fb)
}

/// The executor's outcome goes into the feedback as `executor`; one that does not serialise
/// is an error of the call, not a null.
fn outcome_feedback(
    tool: &str,
    outcome: &ExecOutcome,
    steps: u32,
) -> Result<Feedback, serde_json::Error> {
    let fb = match outcome.failure_type() {
        None => Feedback::ok(tool).with("outcome", "arrived"),
        Some(kind) => Feedback::failed(tool, kind, outcome.detail()).with("outcome", kind),
    };
    Ok(fb
        .with("executor", serde_json::to_value(outcome)?)
        .steps(steps))
}
