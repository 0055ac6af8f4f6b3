//! Ground truth for evaluation only: goal positions, geodesic distances on the world's
//! true occupancy, the reference path. The harness and scripts never hold an `Oracle`.

use serde_json::{Value, json};

use super::metrics::{EpisodeInput, GoalDistance, MetricsParams, episode_metrics_with};
use crate::geometry::{FmmOrder, fast_march};
use crate::python::{PyTimers, PyToolError, PyWorld};
use crate::scenario::{Scenario, TaskKind};
use crate::state::{HarnessConfig, Pose2};

/// Geodesic distance field to the goal region on the true map (metres; inf unreachable).
struct GoalField {
    origin: [f64; 2],
    cell_m: f64,
    width: usize,
    height: usize,
    dist: Vec<f64>,
}

impl GoalField {
    fn cell(&self, xy: [f64; 2]) -> Option<usize> {
        let c = ((xy[0] - self.origin[0]) / self.cell_m).floor();
        let r = ((xy[1] - self.origin[1]) / self.cell_m).floor();
        if c < 0.0 || r < 0.0 || c as usize >= self.width || r as usize >= self.height {
            return None;
        }
        Some(r as usize * self.width + c as usize)
    }

    fn at(&self, xy: [f64; 2]) -> Option<f64> {
        self.cell(xy)
            .map(|i| self.dist[i])
            .filter(|d| d.is_finite())
    }

    fn center(&self, i: usize) -> [f64; 2] {
        let (r, c) = (i / self.width, i % self.width);
        [
            self.origin[0] + (c as f64 + 0.5) * self.cell_m,
            self.origin[1] + (r as f64 + 0.5) * self.cell_m,
        ]
    }

    /// Steepest descent from `start` to the goal region, one waypoint per cell.
    fn descend(&self, start: [f64; 2]) -> Vec<[f64; 2]> {
        let Some(mut i) = self.cell(start) else {
            return vec![start];
        };
        let mut path = vec![start];
        for _ in 0..(self.width * self.height) {
            if self.dist[i] <= 0.0 || !self.dist[i].is_finite() {
                break;
            }
            let (r, c) = ((i / self.width) as i64, (i % self.width) as i64);
            let mut best = (self.dist[i], i);
            for dr in -1..=1i64 {
                for dc in -1..=1i64 {
                    let (nr, nc) = (r + dr, c + dc);
                    if nr < 0 || nc < 0 || nr as usize >= self.height || nc as usize >= self.width {
                        continue;
                    }
                    let j = nr as usize * self.width + nc as usize;
                    if self.dist[j] < best.0 {
                        best = (self.dist[j], j);
                    }
                }
            }
            if best.1 == i {
                break;
            }
            i = best.1;
            path.push(self.center(i));
        }
        path
    }
}

/// Evaluation ground truth for one episode.
pub struct Oracle {
    kind: TaskKind,
    goals: Vec<[f64; 2]>,
    field: Option<GoalField>,
    reference_path: Vec<[f64; 2]>,
    shortest_path_length: f64,
    success_distance: f64,
    /// Objects near which a stop counts as "stopped at a look-alike".
    lookalikes: Vec<[f64; 2]>,
}

struct FieldDistance<'a>(&'a Oracle);

impl GoalDistance for FieldDistance<'_> {
    fn distance(&self, p: [f64; 3]) -> f64 {
        self.0.goal_distance(Pose2::new(p[0], p[1], 0.0))
    }
}

impl Oracle {
    pub fn new(
        world: &PyWorld,
        scenario: &Scenario,
        cfg: &HarnessConfig,
    ) -> Result<Self, PyToolError> {
        let occ = world.gt_occupancy(cfg.map.cell_m)?;
        let objects = world.gt_objects()?;
        let names: Vec<String> = scenario
            .target_names()
            .iter()
            .map(|s| s.to_lowercase())
            .collect();
        let object_list: Vec<&Value> = objects
            .as_array()
            .map(|a| a.iter().collect())
            .unwrap_or_default();
        let is_goal = |o: &Value| {
            let cat = o
                .get("category")
                .and_then(Value::as_str)
                .unwrap_or("")
                .to_lowercase();
            names.contains(&cat)
        };
        let footprint = |o: &Value| -> Option<([f64; 2], [f64; 2])> {
            let at: [f64; 2] = serde_json::from_value(o.get("at")?.clone()).ok()?;
            let he: [f64; 2] = serde_json::from_value(o.get("half_extents")?.clone()).ok()?;
            Some((at, he))
        };
        let goal_boxes: Vec<([f64; 2], [f64; 2])> = match scenario.task.kind {
            TaskKind::Instruction => scenario
                .task
                .goal
                .iter()
                .map(|g| (*g, [0.0, 0.0]))
                .collect(),
            _ => object_list
                .iter()
                .filter(|o| is_goal(o))
                .filter_map(|o| footprint(o))
                .collect(),
        };
        let goals: Vec<[f64; 2]> = goal_boxes.iter().map(|(at, _)| *at).collect();
        let lookalikes = object_list
            .iter()
            .filter(|o| !is_goal(o))
            .filter_map(|o| footprint(o).map(|f| f.0))
            .collect();

        // Passable: free cells at least an agent radius from any obstacle that is not a goal.
        let (w, hgt) = (occ.width, occ.height);
        let in_box = |xy: [f64; 2], (at, he): &([f64; 2], [f64; 2]), pad: f64| {
            (xy[0] - at[0]).abs() <= he[0] + pad && (xy[1] - at[1]).abs() <= he[1] + pad
        };
        let center = |i: usize| {
            [
                occ.origin_xy[0] + ((i % w) as f64 + 0.5) * occ.cell_m,
                occ.origin_xy[1] + ((i / w) as f64 + 0.5) * occ.cell_m,
            ]
        };
        let r_cells = (cfg.sim.agent_radius_m / occ.cell_m).ceil() as i64;
        let mut blocked = vec![false; w * hgt];
        for i in 0..w * hgt {
            if !occ.occupied[i] || goal_boxes.iter().any(|b| in_box(center(i), b, occ.cell_m)) {
                continue;
            }
            let (r, c) = ((i / w) as i64, (i % w) as i64);
            for dr in -r_cells..=r_cells {
                for dc in -r_cells..=r_cells {
                    if (dr * dr + dc * dc) as f64 * occ.cell_m * occ.cell_m
                        > cfg.sim.agent_radius_m.powi(2) + 1e-9
                    {
                        continue;
                    }
                    let (nr, nc) = (r + dr, c + dc);
                    if nr >= 0 && nc >= 0 && (nr as usize) < hgt && (nc as usize) < w {
                        blocked[nr as usize * w + nc as usize] = true;
                    }
                }
            }
        }
        let sources: Vec<usize> = (0..w * hgt)
            .filter(|&i| {
                goal_boxes
                    .iter()
                    .any(|b| in_box(center(i), b, occ.cell_m * 0.5))
            })
            .collect();
        for &s in &sources {
            blocked[s] = false;
        }
        let speed: Vec<f64> = blocked.iter().map(|&b| if b { 0.0 } else { 1.0 }).collect();
        let field = if sources.is_empty() {
            None
        } else {
            fast_march(w, hgt, occ.cell_m, &speed, &sources, FmmOrder::Second)
                .ok()
                .map(|dist| GoalField {
                    origin: occ.origin_xy,
                    cell_m: occ.cell_m,
                    width: w,
                    height: hgt,
                    dist,
                })
        };
        let start = [scenario.agent.start.at[0], scenario.agent.start.at[1]];
        let mut oracle = Self {
            kind: scenario.task.kind,
            goals,
            field,
            reference_path: Vec::new(),
            shortest_path_length: 0.0,
            success_distance: scenario.success_distance_m(),
            lookalikes,
        };
        oracle.shortest_path_length = oracle.goal_distance(Pose2::new(start[0], start[1], 0.0));
        oracle.reference_path = match scenario.reference_path() {
            Some(p) => p.to_vec(),
            None => oracle
                .field
                .as_ref()
                .map(|f| f.descend(start))
                .unwrap_or_else(|| vec![start]),
        };
        Ok(oracle)
    }

    /// Geodesic distance to the nearest goal; Euclidean where the true map has no path
    /// (e.g. a position inside an inflated obstacle).
    pub fn goal_distance(&self, pose: Pose2) -> f64 {
        let xy = pose.xy();
        if let Some(d) = self.field.as_ref().and_then(|f| f.at(xy)) {
            return d;
        }
        self.goals
            .iter()
            .map(|g| pose.dist_to(*g))
            .fold(f64::INFINITY, f64::min)
    }

    /// metrics.json of the episode, with the failure category and the time split.
    pub fn episode_metrics(&self, t: &EpisodeTrace, scenario: &Scenario, wall_s: f64) -> Value {
        let stopped = t.stopped;
        let input = EpisodeInput {
            episode_id: scenario.name.clone(),
            trajectory: t.trajectory.clone(),
            reference_path: self
                .reference_path
                .iter()
                .map(|p| [p[0], p[1], 0.0])
                .collect(),
            goals: self.goals.iter().map(|g| [g[0], g[1], 0.0]).collect(),
            shortest_path_length: self.shortest_path_length,
            success_distance: self.success_distance,
            stopped,
            steps: Some(t.steps as u64),
        };
        let m = episode_metrics_with(&input, &FieldDistance(self), &MetricsParams::default());
        let category = self.failure_category(t, m.success, stopped);
        let py = t.py_timers;
        let render_s = py.render.as_secs_f64();
        let python_s = py.other.as_secs_f64();
        let planner_s = t.planner_s;
        let harness_s = (wall_s - render_s - python_s - planner_s).max(0.0);
        let mut v = serde_json::to_value(&m).unwrap_or(Value::Null);
        let extra = json!({
            "task_kind": self.kind.as_str(),
            "stopped": stopped,
            "terminal_reason": t.terminal_reason,
            "failure_category": category,
            "trajectory": input.trajectory,
            "reference_path": input.reference_path,
            "goals": input.goals,
            "shortest_path_length": self.shortest_path_length,
            "success_distance": self.success_distance,
            "max_steps": t.max_steps,
            "rotation_steps": t.rotation_steps,
            "collisions": t.collisions,
            "decisions": t.decisions,
            "stop_rejections": t.stop_rejections,
            "timing": {"render_s": render_s, "python_s": python_s, "planner_s": planner_s, "harness_s": harness_s, "total_s": wall_s},
        });
        if let (Some(obj), Some(more)) = (v.as_object_mut(), extra.as_object()) {
            for (k, val) in more {
                obj.insert(k.clone(), val.clone());
            }
        }
        v
    }

    fn failure_category(&self, t: &EpisodeTrace, success: bool, stopped: bool) -> &'static str {
        if success {
            return "success";
        }
        let reason = t.terminal_reason.as_deref().unwrap_or("");
        if reason == "script_error" {
            return "error";
        }
        if reason == "planner_unavailable" {
            return "planner_unavailable";
        }
        if stopped {
            let near_lookalike = self.kind != TaskKind::Instruction
                && self
                    .lookalikes
                    .iter()
                    .any(|o| t.final_pose.dist_to(*o) < self.success_distance + 0.5)
                && self.goal_distance(t.final_pose) >= self.success_distance;
            return if near_lookalike {
                "stopped_at_lookalike"
            } else {
                "stopped_early"
            };
        }
        if reason == "step_budget" || t.steps >= t.max_steps {
            return "step_budget";
        }
        if reason == "decision_limit" || reason == "no_progress" {
            return "stuck";
        }
        "never_stopped"
    }
}

/// What the episode runner hands the oracle once an episode ends: the agent's trajectory and
/// counters, nothing of the harness itself.
#[derive(Debug, Clone)]
pub struct EpisodeTrace {
    pub trajectory: Vec<[f64; 3]>,
    pub final_pose: Pose2,
    pub stopped: bool,
    pub terminal_reason: Option<String>,
    pub steps: u32,
    pub max_steps: u32,
    pub rotation_steps: u32,
    pub collisions: u32,
    pub decisions: u32,
    pub stop_rejections: usize,
    pub py_timers: PyTimers,
    pub planner_s: f64,
}
