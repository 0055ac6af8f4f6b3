use serde_json::{Value, json};

use super::core::{Harness, HarnessError, ValidatedPlan};
use super::observe::ViewSet;
use crate::executor::{ExecOutcome, ExecStep, FmmExecutor, NavigationExecutor};
use crate::geometry::{CellState, disk_free, frontiers, line_of_sight};
use crate::state::{Action, ViewLabel};
use crate::tools::{Feedback, Rejection};

/// Smallest frontier worth offering, in cells (5 cm cells: 8 cells = 40 cm of boundary).
const MIN_FRONTIER_CELLS: usize = 8;
/// Default walk length for `direction` targets.
const DIRECTION_DEFAULT_M: f64 = 2.0;

/// A resolved navigation target.
#[derive(Debug, Clone)]
struct NavTarget {
    /// Where the executor should go.
    goal_xy: [f64; 2],
    /// What the planner pointed at (an object surface, a frontier, a place).
    requested_xy: [f64; 2],
    kind: &'static str,
    entity_id: Option<String>,
    place_id: Option<String>,
    standoff_m: Option<f64>,
}

impl Harness {
    /// Frontiers of the agent's own map: (centroid, size in cells), largest first.
    pub fn frontiers(&self) -> Vec<([f64; 2], usize)> {
        let revision = self.map.revision();
        if let Some((r, list)) = self.frontier_cache.borrow().as_ref()
            && *r == revision
        {
            return list.clone();
        }
        let list: Vec<([f64; 2], usize)> = frontiers(&self.map, MIN_FRONTIER_CELLS)
            .into_iter()
            .map(|f| (f.centroid_xy, f.size_cells))
            .collect();
        *self.frontier_cache.borrow_mut() = Some((revision, list.clone()));
        list
    }

    fn resolve_target(&self, args: &Value) -> Result<NavTarget, Rejection> {
        let standoff = args.get("standoff_m").and_then(Value::as_f64);
        let (requested, kind, entity_id, place_id) = if let Some(t) = args.get("target") {
            let xy: [f64; 2] = serde_json::from_value(t.clone())
                .map_err(|e| Rejection::new("invalid_arguments", e.to_string()))?;
            (xy, "point", None, None)
        } else if let Some(e) = args.get("entity_id").and_then(Value::as_str) {
            let entity = self
                .graph
                .entity_by_id(e)
                .ok_or_else(|| Rejection::new("unknown_entity", format!("no entity `{e}`")))?;
            (entity.position, "entity", Some(e.to_string()), None)
        } else if let Some(i) = args.get("frontier").and_then(Value::as_u64) {
            let list = self.frontiers();
            let f = list.get(i as usize).ok_or_else(|| {
                Rejection::new(
                    "unknown_frontier",
                    format!("frontier {i} does not exist ({} known)", list.len()),
                )
            })?;
            (f.0, "frontier", None, None)
        } else if let Some(p) = args.get("place_id").and_then(Value::as_str) {
            let place = self
                .graph
                .place_by_id(p)
                .ok_or_else(|| Rejection::new("unknown_place", format!("no place `{p}`")))?;
            (place.position, "place", None, Some(p.to_string()))
        } else if let Some(d) = args.get("direction").and_then(Value::as_str) {
            let want = args
                .get("distance_m")
                .and_then(Value::as_f64)
                .unwrap_or(DIRECTION_DEFAULT_M);
            (self.direction_target(d, want)?, "direction", None, None)
        } else {
            return Err(Rejection::new(
                "invalid_arguments",
                "navigate_to needs target, entity_id, frontier, place_id or direction",
            ));
        };
        if !requested.iter().all(|v| v.is_finite()) {
            return Err(Rejection::new("invalid_arguments", "target is not finite"));
        }
        // Approaches stop short of the object: back off along the line to the agent.
        let goal_xy = match standoff.or(if kind == "entity" { Some(0.6) } else { None }) {
            Some(s) if s > 0.0 => {
                let (dx, dy) = (self.pose.x_m - requested[0], self.pose.y_m - requested[1]);
                let d = dx.hypot(dy);
                if d <= s {
                    [self.pose.x_m, self.pose.y_m]
                } else {
                    [requested[0] + dx / d * s, requested[1] + dy / d * s]
                }
            }
            _ => requested,
        };
        Ok(NavTarget {
            goal_xy,
            requested_xy: requested,
            kind,
            entity_id,
            place_id,
            standoff_m: standoff,
        })
    }

    /// The farthest known-free point up to `want_m` along a direction relative to the heading.
    fn direction_target(&self, dir: &str, want_m: f64) -> Result<[f64; 2], Rejection> {
        let offset = match dir {
            "forward" => 0.0,
            "left" => std::f64::consts::FRAC_PI_2,
            "behind" => std::f64::consts::PI,
            "right" => -std::f64::consts::FRAC_PI_2,
            other => {
                return Err(Rejection::new(
                    "invalid_arguments",
                    format!("unknown direction `{other}`"),
                ));
            }
        };
        let yaw = self.pose.yaw_rad + offset;
        let (c, s) = (yaw.cos(), yaw.sin());
        let clearance = self.cfg.sim.agent_radius_m + self.cfg.map.inflation_margin_m;
        let step = self.cfg.map.cell_m;
        let mut best = None;
        let mut d = step;
        while d <= want_m {
            let p = [self.pose.x_m + c * d, self.pose.y_m + s * d];
            if self.map.state_at(p) == CellState::Occupied || !disk_free(&self.map, p, clearance) {
                break;
            }
            if self.map.state_at(p) == CellState::Free {
                best = Some(p);
            }
            d += step;
        }
        match best {
            Some(p) if self.pose.dist_to(p) >= 0.25 => Ok(p),
            _ => Err(Rejection::new(
                "no_free_space",
                format!("no known free space {dir} of the agent"),
            )),
        }
    }

    /// Geometric feasibility on the agent's own map, before anything moves.
    pub fn check_navigation_target(&self, tool: &str, args: &Value) -> Result<(), Rejection> {
        let target = if tool == "backtrack" {
            let p = args.get("place_id").and_then(Value::as_str).unwrap_or("");
            let place = self
                .graph
                .place_by_id(p)
                .ok_or_else(|| Rejection::new("unknown_place", format!("no place `{p}`")))?;
            NavTarget {
                goal_xy: place.position,
                requested_xy: place.position,
                kind: "place",
                entity_id: None,
                place_id: Some(p.into()),
                standoff_m: None,
            }
        } else {
            self.resolve_target(args)?
        };
        if target.kind == "point" {
            let known = self.map.state_at(target.requested_xy) != CellState::Unknown
                || self.map.state_at(target.goal_xy) == CellState::Free;
            if !known {
                return Err(Rejection::new(
                    "target_unknown_space",
                    format!(
                        "({:.2}, {:.2}) is outside the known map; ground it on an observation first",
                        target.requested_xy[0], target.requested_xy[1]
                    ),
                ));
            }
        }
        let mut probe = FmmExecutor::new(&self.cfg);
        *self.validated_plan.borrow_mut() = None;
        match probe.begin(&self.map, self.pose, target.goal_xy) {
            Ok(plan) => {
                let radius = self.cfg.sim.agent_radius_m;
                if !disk_free(&self.map, plan.target_xy, radius) {
                    return Err(Rejection::new(
                        "target_in_obstacle",
                        format!(
                            "the agent disk does not fit at ({:.2}, {:.2})",
                            plan.target_xy[0], plan.target_xy[1]
                        ),
                    ));
                }
                *self.validated_plan.borrow_mut() = Some(ValidatedPlan {
                    pose: self.pose,
                    goal_xy: target.goal_xy,
                    map_revision: self.map.revision(),
                    executor: probe,
                    plan,
                });
                Ok(())
            }
            Err(ExecOutcome::Unreachable { reason, detail }) => {
                let code = match reason {
                    crate::executor::UnreachableReason::TargetBlocked => "target_in_obstacle",
                    _ => "unreachable_on_map",
                };
                Err(Rejection::new(code, detail))
            }
            Err(other) => Err(Rejection::new("unreachable_on_map", other.detail())),
        }
    }

    /// navigate_to: run the Navigation Executor to a validated target.
    pub fn navigate_to(&mut self, args: &Value) -> Result<Feedback, HarnessError> {
        let tool = "navigate_to";
        let target = match self.resolve_target(args) {
            Ok(t) => t,
            Err(r) => return Ok(Feedback::rejected(tool, &r.code, r.detail)),
        };
        let call = *self.tool_calls.get(tool).unwrap_or(&0);
        let faults = self.faults.take(tool, call, self.steps);
        let mut fb = if faults.iter().any(|f| f.inject == "unreachable") {
            Feedback::failed(
                tool,
                "unreachable",
                "the executor found no route (injected)",
            )
            .with("injected", true)
        } else if faults.iter().any(|f| f.inject == "python_exception") {
            self.python_fault(tool)
        } else {
            // magnitude = how many forward moves are reported blocked (default one).
            let collide = faults
                .iter()
                .filter(|f| f.inject == "collision")
                .map(|f| f.magnitude.unwrap_or(1.0).max(1.0) as u32)
                .sum();
            self.drive(tool, target.goal_xy, collide)?
        };
        fb = fb
            .with("kind", target.kind)
            .with("target_xy", json!(target.goal_xy))
            .with("requested_xy", json!(target.requested_xy));
        if let Some(e) = &target.entity_id {
            fb = fb.with("entity_id", e.clone());
        }
        if let Some(p) = &target.place_id {
            fb = fb.with("place_id", p.clone());
        }
        if let Some(todo) = args.get("todo_id").and_then(Value::as_str) {
            fb = fb.with("todo_id", todo.to_string());
        }
        if let Some(s) = target.standoff_m {
            fb = fb.with("standoff_m", s);
        }
        fb = fb.with(
            "line_of_sight",
            line_of_sight(&self.map, self.pose.xy(), target.requested_xy),
        );
        self.past_targets.extend(self.nav_target.take());
        self.nav_target = Some(target.goal_xy);
        self.nav_requested = Some(target.requested_xy);
        if self.switches.graph
            && fb.is_ok()
            && let Some(entity_id) = &target.entity_id
        {
            // Arriving at an entity is newer evidence against old failures there.
            let _ = self.graph.contradict(&crate::graph::FailureTarget::Entity {
                entity_id: entity_id.clone(),
            });
        }
        Ok(fb)
    }

    /// backtrack: return to a graph place and verify arrival (pose within tolerance and a
    /// fresh observation).
    pub fn backtrack(&mut self, args: &Value) -> Result<Feedback, HarnessError> {
        let tool = "backtrack";
        let place_id = args
            .get("place_id")
            .and_then(Value::as_str)
            .unwrap_or("")
            .to_string();
        let Some(place) = self.graph.place_by_id(&place_id).cloned() else {
            return Ok(Feedback::rejected(
                tool,
                "unknown_place",
                format!("no place `{place_id}`"),
            ));
        };
        let drive = self.drive(tool, place.position, 0)?;
        let dist = self.pose.dist_to(place.position);
        let observed = self.observe_views(ViewSet::Forward)?;
        let fresh = observed.evidence_ids.first().cloned();
        let arrived = dist <= self.cfg.executor.backtrack_tolerance_m && fresh.is_some();
        let mut fb = if arrived {
            let mut f = Feedback::ok(tool)
                .with("place_id", place_id.clone())
                .with("dist_m", dist);
            if let Some(id) = fresh {
                f = f.evidence(id);
            }
            f
        } else {
            Feedback::failed(
                tool,
                "backtrack_failed",
                format!(
                    "{:.2} m from {place_id} after the executor: {}",
                    dist,
                    drive
                        .failure
                        .as_ref()
                        .map(|f| f.detail.clone())
                        .unwrap_or_default()
                ),
            )
            .with("place_id", place_id.clone())
            .with("dist_m", dist)
        };
        fb.steps_used = drive.steps_used;
        if self.switches.graph && arrived {
            let _ = self
                .graph
                .contradict(&crate::graph::FailureTarget::Place { place_id });
        }
        Ok(fb)
    }

    /// Drive the executor to `goal`, applying its actions to the world and mapping each new
    /// forward view so replanning sees new obstacles.
    /// The plan validation made for this goal, if the pose and the map are unchanged since.
    fn take_validated_plan(&self, goal: [f64; 2]) -> Option<ValidatedPlan> {
        let v = self.validated_plan.borrow_mut().take()?;
        (v.pose == self.pose && v.goal_xy == goal && v.map_revision == self.map.revision())
            .then_some(v)
    }

    fn drive(
        &mut self,
        tool: &str,
        goal: [f64; 2],
        inject_collisions: u32,
    ) -> Result<Feedback, HarnessError> {
        let steps_before = self.steps;
        let start_pose = self.pose;
        let (mut exec, plan) = match self.take_validated_plan(goal) {
            Some(v) => (v.executor, v.plan),
            None => {
                let mut exec = FmmExecutor::new(&self.cfg);
                match exec.begin(&self.map, self.pose, goal) {
                    Ok(p) => (exec, p),
                    Err(outcome) => return Ok(outcome_feedback(tool, &outcome, 0)),
                }
            }
        };
        self.planned_path = exec.path().to_vec();
        let mut last_collided = false;
        let mut injected = inject_collisions;
        let max_actions = self.cfg.executor.max_actions_per_call;
        let mut actions = 0u32;
        let outcome = loop {
            match exec.next_action(&self.map, self.pose, last_collided) {
                ExecStep::Done(outcome) => break outcome,
                ExecStep::Act(action) => {
                    if self.budget_left() == 0 {
                        break ExecOutcome::NoProgress {
                            actions_without_progress: 0,
                            best_dist_m: self.pose.dist_to(goal),
                            detail: "step budget exhausted".into(),
                        };
                    }
                    if actions >= max_actions {
                        break ExecOutcome::NoProgress {
                            actions_without_progress: actions,
                            best_dist_m: self.pose.dist_to(goal),
                            detail: format!("{max_actions} actions without arriving"),
                        };
                    }
                    actions += 1;
                    last_collided = if injected > 0 && action == Action::MoveForward {
                        // Injected: the move is reported as blocked and does not happen.
                        injected -= 1;
                        self.steps += 1;
                        self.collisions += 1;
                        self.trajectory.push([self.pose.x_m, self.pose.y_m, 0.0]);
                        true
                    } else {
                        self.env_step(action, false)?
                    };
                    if !last_collided {
                        self.capture(ViewLabel::Forward, self.pose, false)?;
                    }
                    self.planned_path = exec.path().to_vec();
                }
            }
        };
        let c = exec.counters();
        self.executor_counters.actions += c.actions;
        self.executor_counters.replans += c.replans;
        self.executor_counters.collisions += c.collisions;
        self.executor_counters.calls += 1;
        let mut fb = outcome_feedback(tool, &outcome, self.steps - steps_before)
            .with("path_length_m", plan.path_length_m)
            .with("fmm_distance_m", plan.fmm_distance_m)
            .with("moved_m", start_pose.dist_to(self.pose.xy()))
            .with("replans", c.replans)
            .with("collisions", c.collisions);
        if let Some(s) = plan.snapped_m {
            fb = fb.with("snapped_m", s);
        }
        Ok(fb)
    }
}

fn outcome_feedback(tool: &str, outcome: &ExecOutcome, steps: u32) -> Feedback {
    let fb = match outcome.failure_type() {
        None => Feedback::ok(tool).with("outcome", "arrived"),
        Some(kind) => Feedback::failed(tool, kind, outcome.detail()).with("outcome", kind),
    };
    fb.with(
        "executor",
        serde_json::to_value(outcome).unwrap_or(Value::Null),
    )
    .steps(steps)
}
