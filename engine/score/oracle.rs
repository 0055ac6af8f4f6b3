//! Ground truth for evaluation only: goal positions, geodesic distances on the world's
//! true occupancy, the reference path. The harness and scripts never hold an `Oracle`.

use serde_json::{Value, json};

use super::goal_field::{GoalBox, GoalField};
use super::metrics::{EpisodeInput, GoalDistance, MetricsParams, episode_metrics_with};
use super::protocol::{ProtocolScorer, metrics_json};
use super::span_goal_field::SpanGoalField;
use crate::geometry::SpanField;
use crate::python::PyGroundTruth;
use crate::scenario::{Scenario, TaskKind};
use crate::state::{HarnessConfig, Pose2};
use crate::state::{SensorError, SensorTimers};

/// Evaluation ground truth for one episode.
pub struct Oracle {
    kind: TaskKind,
    goals: Vec<[f64; 2]>,
    field: Option<GoalField>,
    /// Multi-storey worlds: the field over the walkable spans (then `field` is `None`).
    spans: Option<SpanGoalField>,
    /// Floor height of each goal (0 in a single-storey world).
    goal_heights: Vec<f64>,
    /// Feet height at the start, metres.
    start_z: f64,
    reference_path: Vec<[f64; 3]>,
    shortest_path_length: f64,
    success_distance: f64,
    /// Objects near which a stop counts as "stopped at a look-alike".
    lookalikes: Vec<[f64; 2]>,
    /// The scenario's benchmark rules, the first the primary one.
    protocols: Vec<ProtocolScorer>,
}

struct FieldDistance<'a>(&'a Oracle);

impl GoalDistance for FieldDistance<'_> {
    fn distance(&self, p: [f64; 3]) -> f64 {
        self.0.default_goal_distance_at(p)
    }
}

impl Oracle {
    pub fn new(
        truth: &PyGroundTruth,
        scenario: &Scenario,
        cfg: &HarnessConfig,
    ) -> Result<Self, SensorError> {
        let occ = truth.gt_occupancy(cfg.map.cell_m)?;
        let objects = truth.gt_objects()?;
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
        // A built house says so in its scenario; a scan only once the world has read it.
        let multi = scenario.world.is_multi_storey() || truth.has_storeys()?;
        let start_z = scenario.agent.start.z;
        // Each goal with the floor height it stands on (the object's storey, gt_objects' z).
        let goal_z = scenario.task.goal_z.unwrap_or(start_z);
        let floor = |o: &Value| o.get("z").and_then(Value::as_f64).unwrap_or(0.0);
        let placed: Vec<(GoalBox, f64)> = match scenario.task.kind {
            TaskKind::Instruction => scenario
                .task
                .goal
                .iter()
                .map(|g| ((*g, [0.0, 0.0]), goal_z))
                .collect(),
            _ => object_list
                .iter()
                .filter(|o| is_goal(o))
                .filter_map(|o| footprint(o).map(|b| (b, floor(o))))
                .collect(),
        };
        let goal_boxes: Vec<GoalBox> = placed.iter().map(|(b, _)| *b).collect();
        let goals: Vec<[f64; 2]> = goal_boxes.iter().map(|(at, _)| *at).collect();
        let goal_heights = placed
            .iter()
            .map(|(_, z)| if multi { *z } else { 0.0 })
            .collect();
        let lookalikes = object_list
            .iter()
            .filter(|o| !is_goal(o))
            .filter_map(|o| footprint(o).map(|f| f.0))
            .collect();

        // Passable: free cells at least an agent radius from any obstacle that is not a goal.
        // Across storeys the walkable spans replace the flat map (single storey: untouched).
        // The benchmark rules measure over the same spans.
        let walkable = if multi {
            Some(truth.gt_walkable(cfg.map.cell_m)?)
        } else {
            None
        };
        let (radius, climb) = (cfg.sim.agent_radius_m, cfg.sim.max_climb_m);
        let (field, spans) = match &walkable {
            Some(w) => (None, storey_field(w.clone(), scenario, cfg, &placed)),
            None => (GoalField::build(&occ, radius, &goal_boxes), None),
        };
        let protocols = scenario
            .protocols
            .iter()
            .map(|&name| match &walkable {
                Some(w) => {
                    ProtocolScorer::across_storeys(name, scenario, w, climb, radius, &placed)
                }
                None => ProtocolScorer::new(name, scenario, &occ, radius, &goal_boxes),
            })
            .collect();
        let start = [scenario.agent.start.at[0], scenario.agent.start.at[1]];
        let mut oracle = Self {
            kind: scenario.task.kind,
            goals,
            field,
            spans,
            goal_heights,
            start_z,
            reference_path: Vec::new(),
            shortest_path_length: 0.0,
            success_distance: scenario.success_distance_m(),
            lookalikes,
            protocols,
        };
        let start3 = [start[0], start[1], start_z];
        oracle.shortest_path_length = oracle.default_goal_distance_at(start3);
        let flat = |p: &[[f64; 2]]| p.iter().map(|q| [q[0], q[1], 0.0]).collect::<Vec<_>>();
        oracle.reference_path = match (scenario.reference_path(), &oracle.spans) {
            // A route across floors gives its heights; else across storeys a 2-D route
            // climbs with the spans.
            (Some(p), Some(spans)) => match &scenario.task.reference_path_z {
                Some(z) => p
                    .iter()
                    .zip(z)
                    .map(|(q, z)| [q[0], q[1], start_z + z])
                    .collect(),
                None => spans.lift(p, start_z),
            },
            (Some(p), None) => flat(p),
            (None, Some(spans)) => spans.descend(start3),
            (None, None) => oracle
                .field
                .as_ref()
                .map(|f| flat(&f.descend(start)))
                .unwrap_or_else(|| vec![[start[0], start[1], 0.0]]),
        };
        Ok(oracle)
    }

    /// Distance to the goal as the episode is scored: the primary protocol's when the
    /// scenario names one, else [`Self::default_goal_distance`].
    pub fn goal_distance(&self, pose: Pose2) -> f64 {
        match self.protocols.first() {
            Some(p) => p.distance([pose.x_m, pose.y_m, self.start_z]),
            None => self.default_goal_distance(pose),
        }
    }

    /// [`Self::goal_distance`] from a position `[x, y, z]` (z the feet height): the primary
    /// protocol's distance when the scenario names one, else the default.
    pub fn goal_distance_at(&self, p: [f64; 3]) -> f64 {
        match self.protocols.first() {
            Some(rule) => rule.distance(p),
            None => self.default_goal_distance_at(p),
        }
    }

    /// [`Self::default_goal_distance`] from `[x, y, z]`: across storeys over the walkable
    /// spans (the surface of that column nearest z), Euclidean in 3D off them.
    pub fn default_goal_distance_at(&self, p: [f64; 3]) -> f64 {
        let Some(spans) = &self.spans else {
            return self.default_goal_distance(Pose2::new(p[0], p[1], 0.0));
        };
        if let Some(d) = spans.at(p) {
            return d;
        }
        self.goals
            .iter()
            .zip(&self.goal_heights)
            .map(|(g, z)| {
                ((g[0] - p[0]).powi(2) + (g[1] - p[1]).powi(2) + (z - p[2]).powi(2)).sqrt()
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// Geodesic distance to the nearest goal; Euclidean where the true map has no path
    /// (e.g. a position inside an inflated obstacle). A `Pose2` has no height: across
    /// storeys it is taken on the start's floor (callers that know z use the `_at` form).
    pub fn default_goal_distance(&self, pose: Pose2) -> f64 {
        if self.spans.is_some() {
            return self.default_goal_distance_at([pose.x_m, pose.y_m, self.start_z]);
        }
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
            reference_path: self.reference_path.clone(),
            goals: self
                .goals
                .iter()
                .zip(&self.goal_heights)
                .map(|(g, z)| [g[0], g[1], *z])
                .collect(),
            shortest_path_length: self.shortest_path_length,
            success_distance: self.success_distance,
            stopped,
            steps: Some(t.steps as u64),
        };
        let mut m = episode_metrics_with(&input, &FieldDistance(self), &MetricsParams::default());
        let mut shortest_path_length = self.shortest_path_length;
        let mut by_protocol = serde_json::Map::new();
        for (k, p) in self.protocols.iter().enumerate() {
            let [x, y] = scenario.agent.start.at;
            let (pm, l) = p.score(&input, self.kind, [x, y, self.start_z]);
            by_protocol.insert(p.name.as_str().into(), metrics_json(&pm, l));
            if k == 0 {
                // The primary rule is what `success`, `spl` and `ne` report; nDTW stays the
                // route measure it is (the rule's own when it has one).
                m.success = pm.success;
                m.oracle_success = pm.oracle_success;
                m.ne = pm.ne;
                m.oracle_ne = pm.oracle_ne;
                m.spl = pm.spl;
                if p.rule.ndtw_distance_m.is_some() {
                    m.ndtw = pm.ndtw;
                }
                m.sdtw = if m.ndtw.is_finite() {
                    f64::from(u8::from(m.success)) * m.ndtw
                } else {
                    f64::NAN
                };
                shortest_path_length = l;
            }
        }
        let category = self.failure_category(t, m.success, stopped);
        let py = t.py_timers;
        let render_s = py.render.as_secs_f64();
        let python_s = py.other.as_secs_f64();
        let planner_s = t.planner_s;
        let harness_s = (wall_s - render_s - python_s - planner_s).max(0.0);
        let mut obj = m.to_json_map();
        let extra = json!({
            "task_kind": self.kind.as_str(),
            "stopped": stopped,
            "terminal_reason": t.terminal_reason,
            "failure_category": category,
            "trajectory": input.trajectory,
            "reference_path": input.reference_path,
            "goals": input.goals,
            "shortest_path_length": shortest_path_length,
            "success_distance": self.scored_success_distance(),
            "max_steps": t.max_steps,
            "rotation_steps": t.rotation_steps,
            "collisions": t.collisions,
            "decisions": t.decisions,
            "stop_rejections": t.stop_rejections,
            "stop_counts": t.stop_counts,
            "timing": {"render_s": render_s, "python_s": python_s, "planner_s": planner_s, "harness_s": harness_s, "total_s": wall_s,
                       "frames": py.frames, "renderer": t.renderer},
        });
        if let Value::Object(more) = extra {
            obj.extend(more);
        }
        if let Some(primary) = self.protocols.first() {
            obj.insert("protocol".into(), primary.name.as_str().into());
            obj.insert("protocols".into(), Value::Object(by_protocol));
        }
        Value::Object(obj)
    }

    /// The success radius of the rule `success` reports.
    fn scored_success_distance(&self) -> f64 {
        self.protocols
            .first()
            .map_or(self.success_distance, |p| p.rule.success_distance_m)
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
                    .any(|o| t.final_pose.dist_to(*o) < self.scored_success_distance() + 0.5)
                && self.goal_distance(t.final_pose) >= self.scored_success_distance();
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

/// The multi-storey goal field: over `gt_walkable` at the map's cell size, to the goal
/// objects on their floors or to the instruction's endpoint at its height.
fn storey_field(
    walkable: SpanField,
    scenario: &Scenario,
    cfg: &HarnessConfig,
    placed: &[(GoalBox, f64)],
) -> Option<SpanGoalField> {
    let climb = cfg.sim.max_climb_m;
    match scenario.task.kind {
        TaskKind::Instruction => {
            let points: Vec<[f64; 3]> = placed.iter().map(|((g, _), z)| [g[0], g[1], *z]).collect();
            SpanGoalField::build_points(walkable, climb, &points)
        }
        _ => SpanGoalField::build_objects(walkable, climb, cfg.sim.agent_radius_m, placed),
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
    /// Stop requests, rejections by reason, verifier calls, backtracks.
    pub stop_counts: Value,
    pub py_timers: SensorTimers,
    pub planner_s: f64,
    /// What drew the observation frames (`tiny` or `egl`).
    pub renderer: String,
}
