//! The default executor: FMM from the target over the inflated agent map, gradient-descent
//! path, and a discrete pure-pursuit controller (turn while the heading error is large, else
//! step forward) toward the farthest path point it can reach in a straight line.
//!
//! Unknown cells are planned through at `unknown_speed` (1.0 by default, i.e. optimistic):
//! the map is built as the agent moves, a target is usually beyond what has been seen, and a
//! pessimistic planner could not plan into unexplored space at all. Wrong optimism is
//! corrected by replanning as soon as newly seen obstacles touch the path.

use super::marked::MarkedMap;
use super::outcome::{ExecCounters, ExecOutcome, ExecStep, PlanInfo, UnreachableReason};
use super::{Bump, NavigationExecutor};
use crate::geometry::{
    AgentMap, CellState, FmmOrder, GridSpec, MarchBound, Traversability, descend, disk_free,
    disk_kernel, fast_march_until, path_length, sweep_free,
};
use crate::state::{Action, ExecutorConfig, HarnessConfig, Pose2, SimConfig, normalize_angle};

/// Margin of unknown space the planning window keeps around the agent and the target, so
/// routes may bend around obstacles beyond the map edge.
const WINDOW_MARGIN_M: f64 = 2.0;
/// How far past the agent's own arrival time (in metres of free space) the target's field is
/// computed.
const FIELD_MARGIN_M: f64 = 1.5;
/// Path points ahead of the last matched one searched when tracking the agent on the path.
const TRACK_WINDOW: usize = 80;
const HEADING_SLACK_RAD: f64 = 1e-3;
/// Added to the agent radius when checking that a forward step is clear of known obstacles.
const FORWARD_CHECK_MARGIN_M: f64 = 0.01;

#[derive(Debug, Clone)]
struct Plan {
    spec: GridSpec,
    field: Vec<f64>,
    path: Vec<[f64; 2]>,
    /// Global cells under the path, in order, consecutive duplicates removed.
    path_cells: Vec<[i64; 2]>,
    /// Index into `path` of the point nearest the agent.
    cursor: usize,
}

#[derive(Debug, Clone)]
pub struct FmmExecutor {
    cfg: ExecutorConfig,
    sim: SimConfig,
    requested: [f64; 2],
    target: Option<[f64; 2]>,
    snapped_m: Option<f64>,
    plan: Option<Plan>,
    marks: Vec<[i64; 2]>,
    counters: ExecCounters,
    best_dist: f64,
    since_progress: u32,
    checked_revision: Option<u64>,
    /// Heading chosen to get around a known obstacle right ahead: the controller turns to
    /// it and steps forward before steering by the path again (no turning back and forth).
    escape_yaw: Option<f64>,
    last_action: Option<Action>,
    done: Option<ExecOutcome>,
}

impl FmmExecutor {
    pub fn new(config: &HarnessConfig) -> Self {
        Self::with_config(config.executor.clone(), config.sim.clone())
    }

    pub fn with_config(cfg: ExecutorConfig, sim: SimConfig) -> Self {
        Self {
            cfg,
            sim,
            requested: [0.0, 0.0],
            target: None,
            snapped_m: None,
            plan: None,
            marks: Vec::new(),
            counters: ExecCounters::default(),
            best_dist: f64::INFINITY,
            since_progress: 0,
            checked_revision: None,
            escape_yaw: None,
            last_action: None,
            done: None,
        }
    }

    /// Cells the executor marked as obstacles after collisions (global lattice indices).
    pub fn marks(&self) -> &[[i64; 2]] {
        &self.marks
    }

    /// FMM distance (metres at unit speed) from a point to the target on the current plan.
    pub fn distance_to_target(&self, xy: [f64; 2]) -> f64 {
        self.plan
            .as_ref()
            .map_or(f64::INFINITY, |p| field_at(p, xy))
    }

    fn finish(&mut self, outcome: ExecOutcome) -> ExecStep {
        self.done = Some(outcome.clone());
        ExecStep::Done(outcome)
    }

    /// Plan from `pose` to the target; on failure the outcome to report.
    fn replan(&mut self, map: &AgentMap, pose: Pose2) -> Result<PlanInfo, ExecOutcome> {
        let requested = self.requested;
        let radius = map.planning_radius_m();
        let m = WINDOW_MARGIN_M;
        let (ms, cell) = (map.spec(), map.spec().cell_m);
        let lo = [
            ms.min_xy()[0].min(pose.x_m - m).min(requested[0] - m),
            ms.min_xy()[1].min(pose.y_m - m).min(requested[1] - m),
        ];
        let hi = [
            (ms.max_xy()[0] - cell / 2.0)
                .max(pose.x_m + m)
                .max(requested[0] + m),
            (ms.max_xy()[1] - cell / 2.0)
                .max(pose.y_m + m)
                .max(requested[1] + m),
        ];
        let invalid = |detail: String| ExecOutcome::Unreachable {
            reason: UnreachableReason::InvalidInput,
            detail,
        };
        let spec = GridSpec::covering(cell, lo, hi).map_err(|e| invalid(e.to_string()))?;
        if spec.len() > crate::geometry::MAX_CELLS {
            return Err(invalid(format!(
                "planning window of {} cells is too large",
                spec.len()
            )));
        }
        let mut grid = map
            .inflated_in(radius, spec, &self.marks)
            .map_err(|e| invalid(e.to_string()))?;
        // The agent is where it is: inflation must not wall it in. Cells around it that are
        // blocked only by inflation (not occupied, not marked) become traversable.
        let view = MarkedMap {
            map,
            marks: &self.marks,
        };
        relieve_disk(&mut grid, &view, pose.xy(), radius);
        let target = snap_target(&grid, requested, self.cfg.target_snap_m).ok_or_else(|| {
            ExecOutcome::Unreachable {
                reason: UnreachableReason::TargetBlocked,
                detail: format!(
                    "target ({:.2}, {:.2}) is inside an obstacle with no free cell within {:.2} m",
                    requested[0], requested[1], self.cfg.target_snap_m
                ),
            }
        })?;
        let snap = (target[0] - requested[0]).hypot(target[1] - requested[1]);
        self.snapped_m = if snap > 0.0 { Some(snap) } else { None };
        self.target = Some(target);
        let src = spec
            .cell_of(target)
            .map(|c| spec.index(c))
            .ok_or_else(|| invalid("target outside the window".into()))?;
        let unknown_speed = self.cfg.unknown_speed.clamp(1e-3, 1.0);
        let speed = grid.speed_field(unknown_speed);
        // March from the target only until the agent's cell is settled, plus a margin in
        // which the agent may stray (a collision, a controller detour) and still read the
        // field; straying farther makes the field infinite there and triggers a replan.
        let bound = spec.cell_of(pose.xy()).map(|c| MarchBound {
            cell: spec.index(c),
            margin: FIELD_MARGIN_M / unknown_speed,
        });
        let field = fast_march_until(
            spec.width,
            spec.height,
            cell,
            &speed,
            &[src],
            FmmOrder::Second,
            bound,
        )
        .map_err(|e| invalid(e.to_string()))?;
        let no_path = || ExecOutcome::Unreachable {
            reason: UnreachableReason::NoPath,
            detail: format!(
                "no traversable route from ({:.2}, {:.2}) to ({:.2}, {:.2})",
                pose.x_m, pose.y_m, target[0], target[1]
            ),
        };
        let path = descend(&field, &spec, pose.xy()).map_err(|_| no_path())?;
        let mut path_cells: Vec<[i64; 2]> = Vec::with_capacity(path.len());
        for p in &path {
            let g = spec.global_cell(*p);
            if path_cells.last() != Some(&g) {
                path_cells.push(g);
            }
        }
        let plan = Plan {
            spec,
            field,
            path,
            path_cells,
            cursor: 0,
        };
        let info = PlanInfo {
            requested_xy: requested,
            target_xy: target,
            snapped_m: self.snapped_m,
            fmm_distance_m: field_at(&plan, pose.xy()),
            path_length_m: path_length(&plan.path),
            waypoints: plan.path.len(),
        };
        self.best_dist = info.fmm_distance_m;
        self.since_progress = 0;
        self.checked_revision = Some(map.revision());
        self.plan = Some(plan);
        Ok(info)
    }

    /// Does any remaining path cell now lie within the inflation radius of an obstacle?
    fn path_blocked(&self, map: &AgentMap) -> bool {
        let Some(plan) = &self.plan else { return false };
        let view = MarkedMap {
            map,
            marks: &self.marks,
        };
        let kernel = disk_kernel(map.planning_radius_m(), map.spec().cell_m);
        // Skip the cells the agent stands on: relief makes them legal even near walls.
        let start = plan
            .path
            .get(plan.cursor)
            .map(|p| plan.spec.global_cell(*p));
        let from = start
            .and_then(|s| plan.path_cells.iter().position(|c| *c == s))
            .unwrap_or(0);
        let skip = (map.planning_radius_m() / map.spec().cell_m).ceil() as usize + 1;
        plan.path_cells.iter().skip(from + skip).any(|g| {
            kernel.iter().any(|k| {
                crate::geometry::OccupancyView::occupied_global(&view, [g[0] + k[0], g[1] + k[1]])
            })
        })
    }

    fn control(&mut self, map: &AgentMap, pose: Pose2) -> Action {
        let view = MarkedMap {
            map,
            marks: &self.marks,
        };
        let step = self.sim.forward_step_m;
        let turn = self.sim.turn_deg.to_radians();
        // The forward check uses the bare agent disk (plus a hair for the map's cell
        // rounding); aiming keeps the full planning clearance.
        let body = map.agent_radius_m() + FORWARD_CHECK_MARGIN_M;
        let radius = map.planning_radius_m();
        // Already touching something (map noise, a mark): only ask that the step ends clear,
        // or the agent could never move away from it.
        let touching = !disk_free(&view, pose.xy(), body);
        let forward_free = |yaw: f64| {
            let end = [pose.x_m + step * yaw.cos(), pose.y_m + step * yaw.sin()];
            let free = if touching {
                disk_free(&view, end, map.agent_radius_m())
            } else {
                sweep_free(&view, pose.xy(), end, body)
            };
            (free, end)
        };
        // The slack keeps an aim exactly between two reachable headings from being chased
        // back and forth (15 deg tolerance, 30 deg turns).
        let tol = self.cfg.heading_tolerance_deg.to_radians() + HEADING_SLACK_RAD;
        if let Some(yaw) = self.escape_yaw {
            let err = normalize_angle(yaw - pose.yaw_rad);
            if err > tol {
                return Action::TurnLeft;
            }
            if err < -tol {
                return Action::TurnRight;
            }
            self.escape_yaw = None;
            if forward_free(pose.yaw_rad).0 {
                return Action::MoveForward;
            }
        }
        let Some(plan) = self.plan.as_mut() else {
            return Action::TurnLeft;
        };
        // Track the agent along the path (monotone, within a window).
        let end = (plan.cursor + TRACK_WINDOW).min(plan.path.len());
        let mut best = (plan.cursor, f64::INFINITY);
        for (i, p) in plan.path.iter().enumerate().take(end).skip(plan.cursor) {
            let d = pose.dist_to(*p);
            if d < best.1 {
                best = (i, d);
            }
        }
        plan.cursor = best.0;
        // The farthest point within the lookahead that a straight sweep of the agent disk
        // reaches; the next path point otherwise.
        let mut aim = None;
        let mut fallback = None;
        let mut along = 0.0;
        for i in plan.cursor + 1..plan.path.len() {
            along += dist(plan.path[i - 1], plan.path[i]);
            if along > self.cfg.lookahead_m {
                break;
            }
            if fallback.is_none() && along >= step {
                fallback = Some(plan.path[i]);
            }
            if sweep_free(&view, pose.xy(), plan.path[i], radius) {
                aim = Some(plan.path[i]);
            }
        }
        // Nothing in straight reach (hugging an obstacle): steer by the path a step ahead.
        let last = plan.path[plan.path.len() - 1];
        let aim = aim.or(fallback).unwrap_or(last);
        let desired = (aim[1] - pose.y_m).atan2(aim[0] - pose.x_m);
        let err = normalize_angle(desired - pose.yaw_rad);
        let reverses = |a: Action| {
            matches!(
                (self.last_action, a),
                (Some(Action::TurnLeft), Action::TurnRight)
                    | (Some(Action::TurnRight), Action::TurnLeft)
            )
        };
        let wanted = if err > tol {
            Some(Action::TurnLeft)
        } else if err < -tol {
            Some(Action::TurnRight)
        } else {
            None
        };
        // Undoing the previous turn means the aim sits between two headings; step instead.
        if let Some(a) = wanted.filter(|a| !(reverses(*a) && forward_free(pose.yaw_rad).0)) {
            return a;
        }
        if forward_free(pose.yaw_rad).0 {
            return Action::MoveForward;
        }
        // A known obstacle is in the way of the forward step (the heading is only within
        // the tolerance of the aim): pick the reachable heading whose step ends lowest on the
        // distance field, nearest headings first on ties, and commit to it.
        let plan = &*plan;
        let turns_in_circle = (std::f64::consts::TAU / turn).round() as i64;
        let mut best: Option<(f64, i64)> = None;
        for k in (1..=turns_in_circle / 2).flat_map(|k| [k, -k]) {
            let yaw = pose.yaw_rad + k as f64 * turn;
            let (free, end) = forward_free(yaw);
            let score = if free {
                field_at(plan, end)
            } else {
                f64::INFINITY
            };
            if score.is_finite() && best.is_none_or(|(b, _)| score < b - 1e-9) {
                best = Some((score, k));
            }
        }
        match best {
            Some((_, k)) => {
                self.escape_yaw = Some(normalize_angle(pose.yaw_rad + k as f64 * turn));
                if k > 0 {
                    Action::TurnLeft
                } else {
                    Action::TurnRight
                }
            }
            None if err >= 0.0 => Action::TurnLeft,
            None => Action::TurnRight,
        }
    }
}

impl NavigationExecutor for FmmExecutor {
    fn begin(
        &mut self,
        map: &AgentMap,
        pose: Pose2,
        target_xy: [f64; 2],
    ) -> Result<PlanInfo, ExecOutcome> {
        *self = Self::with_config(self.cfg.clone(), self.sim.clone());
        let finite = [pose.x_m, pose.y_m, pose.yaw_rad, target_xy[0], target_xy[1]]
            .iter()
            .all(|v| v.is_finite());
        if !finite {
            let outcome = ExecOutcome::Unreachable {
                reason: UnreachableReason::InvalidInput,
                detail: format!("non-finite pose {pose:?} or target {target_xy:?}"),
            };
            self.done = Some(outcome.clone());
            return Err(outcome);
        }
        self.requested = target_xy;
        self.replan(map, pose)
            .inspect_err(|o| self.done = Some(o.clone()))
    }

    fn next_action(&mut self, map: &AgentMap, pose: Pose2, bump: Bump) -> ExecStep {
        if let Some(done) = &self.done {
            return ExecStep::Done(done.clone());
        }
        let Some(target) = self.target else {
            return self.finish(ExecOutcome::Unreachable {
                reason: UnreachableReason::NotStarted,
                detail: "next_action called before begin".into(),
            });
        };
        let mut need_replan = false;
        if bump != Bump::Clear {
            self.counters.collisions += 1;
            if self.counters.collisions >= self.cfg.max_collisions {
                return self.finish(ExecOutcome::Collision {
                    collisions: self.counters.collisions,
                    at_xy: pose.xy(),
                });
            }
            if bump == Bump::Unlocated {
                // Whatever stopped us lies within one step beyond the agent disk; mark the
                // middle. (A located bump is in the map already, at the point touched: a
                // mark ahead of the agent could close a passage beside the obstacle.)
                let ahead = map.agent_radius_m() + 0.5 * self.sim.forward_step_m;
                let (s, c) = pose.yaw_rad.sin_cos();
                let g = map
                    .spec()
                    .global_cell([pose.x_m + ahead * c, pose.y_m + ahead * s]);
                if !self.marks.contains(&g) {
                    self.marks.push(g);
                }
            }
            need_replan = true;
        }
        let dist_m = pose.dist_to(target);
        if dist_m <= self.cfg.arrive_tolerance_m {
            return self.finish(ExecOutcome::Arrived { dist_m });
        }
        if self.counters.actions >= self.cfg.max_actions_per_call {
            return self.finish(ExecOutcome::NoProgress {
                actions_without_progress: self.since_progress,
                best_dist_m: self.best_dist,
                detail: format!(
                    "action budget of {} spent, {dist_m:.2} m from the target",
                    self.cfg.max_actions_per_call
                ),
            });
        }
        if !need_replan && self.checked_revision != Some(map.revision()) {
            need_replan = self.path_blocked(map);
            self.checked_revision = Some(map.revision());
        }
        if need_replan {
            self.counters.replans += 1;
            if self.counters.replans > self.cfg.max_replans {
                return self.finish(ExecOutcome::NoProgress {
                    actions_without_progress: self.since_progress,
                    best_dist_m: self.best_dist,
                    detail: format!(
                        "replan limit of {} reached, {dist_m:.2} m from the target",
                        self.cfg.max_replans
                    ),
                });
            }
            if let Err(outcome) = self.replan(map, pose) {
                return self.finish(outcome);
            }
        }
        let mut d = self.distance_to_target(pose.xy());
        if !d.is_finite() {
            // Strayed beyond the part of the field the bounded march computed.
            self.counters.replans += 1;
            if let Err(outcome) = self.replan(map, pose) {
                return self.finish(outcome);
            }
            d = self.distance_to_target(pose.xy());
        }
        if d < self.best_dist - self.cfg.progress_epsilon_m {
            self.best_dist = d;
            self.since_progress = 0;
        } else if self.counters.actions > 0 {
            self.since_progress += 1;
        }
        if self.since_progress >= self.cfg.no_progress_actions {
            return self.finish(ExecOutcome::NoProgress {
                actions_without_progress: self.since_progress,
                best_dist_m: self.best_dist,
                detail: format!(
                    "{} actions without getting closer than {:.2} m (geodesic)",
                    self.since_progress, self.best_dist
                ),
            });
        }
        let action = self.control(map, pose);
        self.last_action = Some(action);
        self.counters.actions += 1;
        ExecStep::Act(action)
    }

    fn counters(&self) -> ExecCounters {
        self.counters
    }

    fn path(&self) -> &[[f64; 2]] {
        self.plan.as_ref().map_or(&[], |p| &p.path)
    }
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Field value at a point: its cell, or (standing next to a wall) the best neighbour plus the
/// step to it.
fn field_at(plan: &Plan, xy: [f64; 2]) -> f64 {
    let Some(c) = plan.spec.cell_of(xy) else {
        return f64::INFINITY;
    };
    let v = plan.field[plan.spec.index(c)];
    if v.is_finite() {
        return v;
    }
    let h = plan.spec.cell_m;
    let mut best = f64::INFINITY;
    for dr in -2i64..=2 {
        for dc in -2i64..=2 {
            if let Some(n) = plan.spec.checked(c[0] as i64 + dc, c[1] as i64 + dr) {
                best = best
                    .min(plan.field[plan.spec.index(n)] + h * ((dc * dc + dr * dr) as f64).sqrt());
            }
        }
    }
    best
}

fn relieve_disk(
    grid: &mut crate::geometry::InflatedGrid,
    view: &MarkedMap<'_>,
    xy: [f64; 2],
    radius: f64,
) {
    let spec = *grid.spec();
    let lo = spec.global_cell([xy[0] - radius, xy[1] - radius]);
    let hi = spec.global_cell([xy[0] + radius, xy[1] + radius]);
    for gy in lo[1]..=hi[1] {
        for gx in lo[0]..=hi[0] {
            let Some(c) = spec.local_of_global([gx, gy]) else {
                continue;
            };
            let centre = spec.center(c);
            if dist(centre, xy) > radius
                || crate::geometry::OccupancyView::occupied_global(view, [gx, gy])
            {
                continue;
            }
            if grid.is_blocked(c) {
                let class = if view.map.state_global([gx, gy]) == CellState::Free {
                    Traversability::Free
                } else {
                    Traversability::Unknown
                };
                grid.set(c, class);
            }
        }
    }
}

/// The target itself when traversable, else the centre of the nearest traversable cell
/// within `snap_m`.
fn snap_target(
    grid: &crate::geometry::InflatedGrid,
    xy: [f64; 2],
    snap_m: f64,
) -> Option<[f64; 2]> {
    let spec = grid.spec();
    let c = spec.cell_of(xy)?;
    if !grid.is_blocked(c) {
        return Some(xy);
    }
    let reach = (snap_m / spec.cell_m).ceil() as i64;
    let mut best: Option<([f64; 2], f64)> = None;
    for dr in -reach..=reach {
        for dc in -reach..=reach {
            let Some(n) = spec.checked(c[0] as i64 + dc, c[1] as i64 + dr) else {
                continue;
            };
            if grid.is_blocked(n) {
                continue;
            }
            let p = spec.center(n);
            let d = dist(p, xy);
            if d <= snap_m && best.is_none_or(|(_, bd)| d < bd) {
                best = Some((p, d));
            }
        }
    }
    best.map(|(p, _)| p)
}
