//! Driving the Navigation Executor along a validated plan: each action goes to the world,
//! each new forward view into the map so replanning sees new obstacles.

use crate::executor::{Bump, ExecOutcome, ExecStep, NavigationExecutor};
use crate::harness::{Harness, HarnessError};
use crate::state::Action;
use crate::tool_api::Feedback;
use crate::validate::NavPlan;

/// When a drive ends besides the executor's own outcome.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DriveEnd {
    /// Only the executor ends it.
    Outcome,
    /// Also when the active map changes for another floor's (or the stairs'): the plan was
    /// made on a map that is no longer the one the agent is on (engine/tools/stairs_walk.rs).
    FloorChange,
}

/// Run `plan` to its goal. `inject_collisions` forward moves are reported blocked and do not
/// happen (a scenario fault).
pub fn drive(
    h: &mut Harness,
    tool: &str,
    goal: [f64; 2],
    plan: NavPlan,
    inject_collisions: u32,
    end: DriveEnd,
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
    let mut blocked_by = None;
    let changes = h.floors().changes();
    let outcome = loop {
        if end == DriveEnd::FloorChange && h.floors().changes() != changes {
            break None;
        }
        match exec.next_action(h.map(), h.pose(), bump) {
            ExecStep::Done(outcome) => break Some(outcome),
            ExecStep::Act(action) => {
                if h.budget_left() == 0 {
                    break Some(ExecOutcome::NoProgress {
                        actions_without_progress: 0,
                        best_dist_m: h.pose().dist_to(goal),
                        detail: "step budget exhausted".into(),
                    });
                }
                if actions >= max_actions {
                    break Some(ExecOutcome::NoProgress {
                        actions_without_progress: actions,
                        best_dist_m: h.pose().dist_to(goal),
                        detail: format!("{max_actions} actions without arriving"),
                    });
                }
                actions += 1;
                bump = if injected > 0 && action == Action::MoveForward {
                    injected -= 1;
                    h.injected_blocked_move();
                    Bump::Unlocated
                } else {
                    let r = h.env_step(action, false)?;
                    if r.blocked_by.is_some() {
                        blocked_by = r.blocked_by.clone();
                    }
                    match r {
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
    let steps = h.steps() - steps_before;
    let mut fb = match &outcome {
        Some(outcome) => outcome_feedback(tool, outcome, steps)?,
        None => Feedback::ok(tool)
            .with("outcome", "floor_changed")
            .steps(steps),
    }
    .with("path_length_m", plan.path_length_m)
    .with("fmm_distance_m", plan.fmm_distance_m)
    .with("moved_m", start_pose.dist_to(h.pose().xy()))
    .with("replans", c.replans)
    .with("collisions", c.collisions);
    if let Some(s) = plan.snapped_m {
        fb = fb.with("snapped_m", s);
    }
    // The world's word on the last refused move (a step too high, a drop).
    if let Some(why) = blocked_by {
        fb = fb.with("blocked_by", why);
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
