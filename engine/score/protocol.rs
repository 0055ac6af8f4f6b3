//! Benchmark scoring protocols (docs/design.md §12): each named rule fixes what counts as the
//! goal, the success radius, whether STOP is required and the agent size the distances are
//! measured for. One episode may be scored by several; metrics.json keeps each under
//! `protocols` and summary.json records every rule's parameters.

use serde::Serialize;
use serde_json::{Value, json};

use super::goal_field::{GoalBox, GoalField};
use super::metrics::{
    EpisodeInput, EpisodeMetrics, GoalDistance, MetricsParams, episode_metrics_with,
};
use super::span_goal_field::SpanGoalField;
use crate::geometry::SpanField;
use crate::python::GtOccupancy;
use crate::scenario::{ProtocolName, Scenario, TaskKind};

/// A position off the reachable cells is measured from the nearest reachable cell this close,
/// as habitat snaps a point to its navmesh before measuring.
pub const SNAP_M: f64 = 0.5;

/// What a rule measures the distance to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum GoalRule {
    /// The instruction's endpoint (`goals[0].position` of a VLN-CE episode).
    InstructionGoal,
    /// Every view point of every goal object (an episode without view points: the goal
    /// objects' footprints).
    ViewPoints,
}

/// The parameters of one rule, as recorded in summary.json.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProtocolRule {
    pub name: &'static str,
    pub description: &'static str,
    pub goal: GoalRule,
    pub distance: &'static str,
    pub success_distance_m: f64,
    pub stop_required: bool,
    /// Radius of the agent free space is measured for; `None` = the simulator's.
    pub agent_radius_m: Option<f64>,
    /// Whether a blocked forward step slides along the obstacle (our simulator never does).
    pub allow_sliding: bool,
    /// nDTW's normalising distance, when the rule reports nDTW.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ndtw_distance_m: Option<f64>,
}

pub fn rule(name: ProtocolName) -> ProtocolRule {
    match name {
        ProtocolName::Vlnce => ProtocolRule {
            name: name.as_str(),
            description: "VLN-CE: success needs STOP within 3.0 m (geodesic) of the goal; nDTW normalised by 3.0 m",
            goal: GoalRule::InstructionGoal,
            distance: "geodesic",
            success_distance_m: 3.0,
            stop_required: true,
            agent_radius_m: None,
            allow_sliding: false,
            ndtw_distance_m: Some(3.0),
        },
        ProtocolName::VlnceNostop => ProtocolRule {
            name: name.as_str(),
            description: "VLN-CE radius without STOP: ending within 3.0 m of the goal succeeds, as the HarnessVLN authors' code scores",
            goal: GoalRule::InstructionGoal,
            distance: "geodesic",
            success_distance_m: 3.0,
            stop_required: false,
            agent_radius_m: None,
            allow_sliding: false,
            ndtw_distance_m: Some(3.0),
        },
        ProtocolName::ObjectnavPaper => ProtocolRule {
            name: name.as_str(),
            description: "HarnessVLN paper: STOP within 1.0 m (geodesic) of a view point of a goal object",
            goal: GoalRule::ViewPoints,
            distance: "geodesic",
            success_distance_m: 1.0,
            stop_required: true,
            agent_radius_m: None,
            allow_sliding: false,
            ndtw_distance_m: None,
        },
        ProtocolName::ObjectnavHabitat => ProtocolRule {
            name: name.as_str(),
            description: "habitat HM3D ObjectNav: STOP within 0.1 m (geodesic) of a view point, free space for a 0.18 m agent, no sliding",
            goal: GoalRule::ViewPoints,
            distance: "geodesic",
            success_distance_m: 0.1,
            stop_required: true,
            agent_radius_m: Some(0.18),
            allow_sliding: false,
            ndtw_distance_m: None,
        },
    }
}

/// One rule, ready to measure: its distance field on the true map.
pub struct ProtocolScorer {
    pub name: ProtocolName,
    pub rule: ProtocolRule,
    field: RuleField,
}

/// Where a rule measures: the flat map, or across storeys the walkable spans.
enum RuleField {
    Flat(Option<GoalField>),
    Storeys(Option<SpanGoalField>),
}

/// A rule's goal points with their floor heights across storeys: the instruction's
/// endpoint at `task.goal_z`, each view point at the episode's floor plus its
/// `view_points_z`; `None` means the goal objects' footprints.
fn goal_points_3d(rule: &ProtocolRule, scenario: &Scenario) -> Option<Vec<[f64; 3]>> {
    let start_z = scenario.agent.start.z;
    match rule.goal {
        GoalRule::InstructionGoal => {
            let z = scenario.task.goal_z.unwrap_or(start_z);
            Some(scenario.task.goal.iter().map(|g| [g[0], g[1], z]).collect())
        }
        GoalRule::ViewPoints => {
            let points: Vec<[f64; 3]> = scenario
                .goal_labels()
                .iter()
                .flat_map(|label| {
                    label.view_points.iter().enumerate().map(|(i, v)| {
                        let dz = label.view_points_z.get(i).copied().unwrap_or(0.0);
                        [v[0], v[1], start_z + dz]
                    })
                })
                .collect();
            (!points.is_empty()).then_some(points)
        }
    }
}

/// The goal points of a rule in a scenario; `None` means the goal objects' footprints
/// (an ObjectNav episode without view points).
fn goal_points(rule: &ProtocolRule, scenario: &Scenario) -> Option<Vec<[f64; 2]>> {
    match rule.goal {
        GoalRule::InstructionGoal => Some(scenario.task.goal.iter().copied().collect()),
        GoalRule::ViewPoints => {
            let points: Vec<[f64; 2]> = scenario
                .goal_labels()
                .iter()
                .flat_map(|label| label.view_points.iter().copied())
                .collect();
            (!points.is_empty()).then_some(points)
        }
    }
}

struct Measured<'a>(&'a ProtocolScorer);

impl GoalDistance for Measured<'_> {
    fn distance(&self, p: [f64; 3]) -> f64 {
        self.0.distance(p)
    }
}

impl ProtocolScorer {
    pub fn new(
        name: ProtocolName,
        scenario: &Scenario,
        occ: &GtOccupancy,
        sim_radius_m: f64,
        objects: &[GoalBox],
    ) -> ProtocolScorer {
        let rule = rule(name);
        let radius = rule.agent_radius_m.unwrap_or(sim_radius_m);
        let field = match goal_points(&rule, scenario) {
            Some(points) => GoalField::build_points(occ, radius, &points),
            None => GoalField::build(occ, radius, objects),
        };
        ProtocolScorer {
            name,
            rule,
            field: RuleField::Flat(field),
        }
    }

    /// The rule across storeys: geodesics over the world's walkable spans (the simulator's
    /// body radius: the spans are the world's standable cells), goals on their floors
    /// (`objects`: footprints with the height of the floor each stands on).
    pub fn across_storeys(
        name: ProtocolName,
        scenario: &Scenario,
        walkable: &SpanField,
        max_climb_m: f64,
        sim_radius_m: f64,
        objects: &[(GoalBox, f64)],
    ) -> ProtocolScorer {
        let rule = rule(name);
        let spans = walkable.clone();
        let field = match goal_points_3d(&rule, scenario) {
            Some(points) => SpanGoalField::build_points(spans, max_climb_m, &points),
            None => SpanGoalField::build_objects(spans, max_climb_m, sim_radius_m, objects),
        };
        ProtocolScorer {
            name,
            rule,
            field: RuleField::Storeys(field),
        }
    }

    /// Geodesic metres from `[x, y, z]` (z the feet) to the nearest goal point, snapped onto
    /// the walkable within `SNAP_M` as habitat snaps to its navmesh; infinite when none can
    /// be reached. On the flat map z is ignored.
    pub fn distance(&self, p: [f64; 3]) -> f64 {
        match &self.field {
            RuleField::Flat(field) => field
                .as_ref()
                .and_then(|f| f.at_snapped([p[0], p[1]], SNAP_M)),
            RuleField::Storeys(field) => field.as_ref().and_then(|f| f.at_snapped(p, SNAP_M)),
        }
        .unwrap_or(f64::INFINITY)
    }

    /// The episode's metrics under this rule (`input` as the default scoring sees it) and
    /// the rule's start-goal distance.
    pub fn score(
        &self,
        input: &EpisodeInput,
        task: TaskKind,
        start: [f64; 3],
    ) -> (EpisodeMetrics, f64) {
        let l = self.distance(start);
        let scored = EpisodeInput {
            shortest_path_length: l,
            success_distance: self.rule.success_distance_m,
            stopped: input.stopped || !self.rule.stop_required,
            reference_path: match (self.rule.ndtw_distance_m, task) {
                (Some(_), TaskKind::Instruction) => input.reference_path.clone(),
                _ => Vec::new(),
            },
            ..input.clone()
        };
        let params = MetricsParams {
            ndtw_distance_m: self.rule.ndtw_distance_m.unwrap_or(3.0),
        };
        (episode_metrics_with(&scored, &Measured(self), &params), l)
    }
}

/// One rule's numbers as metrics.json keeps them under `protocols.<name>`.
pub fn metrics_json(m: &EpisodeMetrics, shortest_path_length: f64) -> Value {
    json!({
        "success": u8::from(m.success),
        "oracle_success": u8::from(m.oracle_success),
        "spl": m.spl,
        "ne": m.ne,
        "oracle_ne": m.oracle_ne,
        "ndtw": m.ndtw,
        "sdtw": m.sdtw,
        "shortest_path_length": shortest_path_length,
    })
}
