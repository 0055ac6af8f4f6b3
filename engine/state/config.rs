//! Every fixed number of the paper's configuration table, as config values with the
//! paper's defaults. Nothing else in the engine should hard-code these.
//!
//! A scenario's `config:` overrides are range-checked at load against the bounds in
//! `engine/scenario/bounds.rs` (every field has one; a test there keeps it so).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Default, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(default, deny_unknown_fields)]
pub struct HarnessConfig {
    pub sim: SimConfig,
    pub map: MapConfig,
    pub memory: MemoryConfig,
    pub graph: GraphConfig,
    pub stop: StopConfig,
    pub executor: ExecutorConfig,
    pub context: ContextConfig,
    pub observe: ObserveConfig,
}

/// Simulator and sensor (paper: "Simulation and Harness configuration").
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(default, deny_unknown_fields)]
pub struct SimConfig {
    pub max_steps: u32,
    /// Success radius for ObjectNav (and the object stage of combined tasks), metres.
    pub success_distance_objectnav_m: f64,
    /// Success radius for instruction following, metres.
    pub success_distance_instruction_m: f64,
    pub forward_step_m: f64,
    pub turn_deg: f64,
    pub sensor_height_m: f64,
    pub agent_radius_m: f64,
    /// Body height, metres (habitat-sim's default agent): what must fit under a flight of
    /// stairs or a slab for the agent to stand there.
    pub agent_height_m: f64,
    /// Highest step the agent climbs (or steps down), metres: habitat's navmesh
    /// `agent_max_climb` as VLN-CE and OVON configure it.
    pub max_climb_m: f64,
    /// Steepest walkable slope, degrees (habitat's `agent_max_slope`).
    pub max_slope_deg: f64,
    pub image_width: u32,
    pub image_height: u32,
    pub hfov_deg: f64,
    pub depth_min_m: f64,
    pub depth_max_m: f64,
    /// What draws observation frames (navigation depth frames are always TinyRenderer).
    pub renderer: Renderer,
}

/// The pybullet renderer for observation frames: `tiny` (TinyRenderer, CPU, always there),
/// `egl` (the EGL plugin inside the pybullet wheel; the episode fails if it cannot run) or
/// `auto` (EGL when it loads and passes a self-check on the scene, else TinyRenderer with a
/// one-line notice).
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Renderer {
    #[default]
    Auto,
    Tiny,
    Egl,
}

impl Renderer {
    pub const ALL: [Renderer; 3] = [Renderer::Auto, Renderer::Tiny, Renderer::Egl];

    pub fn as_str(self) -> &'static str {
        match self {
            Renderer::Auto => "auto",
            Renderer::Tiny => "tiny",
            Renderer::Egl => "egl",
        }
    }

    /// The `--renderer` value: one of `auto`, `tiny`, `egl`.
    pub fn parse(s: &str) -> Result<Self, UnknownRenderer> {
        Self::ALL
            .into_iter()
            .find(|r| r.as_str() == s)
            .ok_or_else(|| UnknownRenderer(s.to_string()))
    }
}

/// A `--renderer` value that names no renderer.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("expected auto, tiny or egl, got `{0}`")]
pub struct UnknownRenderer(pub String);

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            max_steps: 500,
            success_distance_objectnav_m: 1.0,
            success_distance_instruction_m: 3.0,
            forward_step_m: 0.25,
            turn_deg: 30.0,
            sensor_height_m: 0.88,
            agent_radius_m: 0.10,
            agent_height_m: 1.5,
            max_climb_m: 0.2,
            max_slope_deg: 45.0,
            image_width: 640,
            image_height: 480,
            hfov_deg: 79.0,
            depth_min_m: 0.1,
            depth_max_m: 5.0,
            renderer: Renderer::Auto,
        }
    }
}

/// What the decision loop's observation takes (`observe` without `views`), and when a
/// `novel` observation skips a side view: it would show fewer than `novel_min_cells`
/// never-observed cells, or they are less than `novel_min_fraction` of the cells it reaches
/// (and no remembered target lies in it). The four views leave 11-degree gaps between them,
/// so after a walk a view back often has a third of its cells "unseen" in those slivers
/// alone: half is the default share (docs/results.md: "Observation rotations").
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(default, deny_unknown_fields)]
pub struct ObserveConfig {
    pub views: ObserveViews,
    pub novel_min_cells: u32,
    pub novel_min_fraction: f64,
}

impl Default for ObserveConfig {
    fn default() -> Self {
        Self {
            views: ObserveViews::Novel,
            novel_min_cells: 100,
            novel_min_fraction: 0.5,
        }
    }
}

/// `novel` (default): the forward view, plus each side view (left, behind, right) whose
/// wedge the agent's map says still holds space no observation has shown, or a remembered
/// target; taken in the fewest turns, without turning back to the start heading; at a pose
/// already observed, all four. `four`: always the four views at 0/90/180/270 degrees, then
/// back to the start heading (12 turns at 30 degrees).
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum ObserveViews {
    #[default]
    Novel,
    Four,
}

/// The agent's own occupancy map.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(default, deny_unknown_fields)]
pub struct MapConfig {
    pub cell_m: f64,
    /// Extra clearance added to the agent radius when inflating obstacles.
    pub inflation_margin_m: f64,
    /// Depth points between these heights above the floor count as obstacles.
    pub obstacle_min_height_m: f64,
    pub obstacle_max_height_m: f64,
    /// Stairs: occupied cells whose depth hits form a surface joined to the free floor by
    /// steps of at most `sim.max_climb_m` are planned through as free, and the harness keeps
    /// one map per floor. Off by default: one-storey worlds plan exactly as before.
    pub climb_steps: bool,
}

impl Default for MapConfig {
    fn default() -> Self {
        Self {
            cell_m: 0.05,
            inflation_margin_m: 0.05,
            obstacle_min_height_m: 0.1,
            obstacle_max_height_m: 1.8,
            climb_steps: false,
        }
    }
}

/// Working memory bounds (sizes are config, not trajectory length).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(default, deny_unknown_fields)]
pub struct MemoryConfig {
    pub panorama_history: usize,
    pub feedback_history: usize,
}

impl Default for MemoryConfig {
    fn default() -> Self {
        Self {
            panorama_history: 3,
            feedback_history: 6,
        }
    }
}

/// ST graph consolidation and retrieval (paper Appendix "Memory retrieval").
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(default, deny_unknown_fields)]
pub struct GraphConfig {
    pub place_merge_m: f64,
    pub entity_merge_m: f64,
    pub retrieval_seeds: usize,
    pub retrieval_place_limit: usize,
    pub recency_weight: f64,
    pub salience_weight: f64,
    pub failure_penalty: f64,
    pub penalty_cap: f64,
    /// Multiplier applied to a failure annotation's weight when the subgoal changes
    /// or newer evidence contradicts it.
    pub failure_decay: f64,
    /// Added to the weight when the same failure recurs (capped at 1.0).
    pub failure_reinforce: f64,
    /// Recency half-life in decision steps.
    pub recency_half_life_steps: f64,
    /// Weight a fresh failure annotation starts with (in (0, 1]).
    pub failure_initial_weight: f64,
    /// An annotation counts against a place only while its weight is at least this.
    pub failure_applicable_min: f64,
    /// Traversable waypoints kept per place (observation positions at least
    /// `waypoint_spacing_m` apart); bounds the node, not the trajectory.
    pub max_waypoints_per_place: usize,
    pub waypoint_spacing_m: f64,
    /// Prompt-size bounds of one retrieved place (independent of graph size).
    pub retrieval_tokens_per_place: usize,
    pub retrieval_entities_per_place: usize,
    pub retrieval_evidence_per_place: usize,
    pub retrieval_failures_per_place: usize,
}

impl Default for GraphConfig {
    fn default() -> Self {
        Self {
            place_merge_m: 0.75,
            entity_merge_m: 1.0,
            retrieval_seeds: 3,
            retrieval_place_limit: 5,
            recency_weight: 0.3,
            salience_weight: 0.3,
            failure_penalty: 0.5,
            penalty_cap: 1.0,
            failure_decay: 0.5,
            failure_reinforce: 0.5,
            recency_half_life_steps: 20.0,
            failure_initial_weight: 1.0,
            failure_applicable_min: 0.5,
            max_waypoints_per_place: 4,
            waypoint_spacing_m: 0.25,
            retrieval_tokens_per_place: 8,
            retrieval_entities_per_place: 4,
            retrieval_evidence_per_place: 3,
            retrieval_failures_per_place: 3,
        }
    }
}

/// Evidence-based stop (paper Appendix "Geometric stop validation").
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(default, deny_unknown_fields)]
pub struct StopConfig {
    pub depth_patch_px: u32,
    pub depth_std_max_m: f64,
    pub depth_pass_m: f64,
    pub projected_target_pass_m: f64,
    /// Depth at or beyond this is the sensor's clipped far plane: no evidence either way.
    pub depth_clip_m: f64,
    /// The projected-target fallback counts only for a target seen this many steps ago at most.
    pub projected_max_age_steps: u32,
    /// After a rejected stop, further requests within this many steps are refused unmeasured.
    pub cooldown_steps: u32,
    /// With this many steps left, the loop asks for a stop itself (still checked).
    pub budget_auto_stop_steps: u32,
    /// A grounding within this distance of an object the verifier refused is that object.
    pub not_target_radius_m: f64,
}

impl Default for StopConfig {
    fn default() -> Self {
        Self {
            depth_patch_px: 5,
            depth_std_max_m: 0.5,
            depth_pass_m: 2.5,
            projected_target_pass_m: 1.0,
            depth_clip_m: 4.95,
            projected_max_age_steps: 150,
            cooldown_steps: 5,
            budget_auto_stop_steps: 10,
            not_target_radius_m: 0.75,
        }
    }
}

/// Navigation Executor thresholds.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(default, deny_unknown_fields)]
pub struct ExecutorConfig {
    pub arrive_tolerance_m: f64,
    /// Give up with `no_progress` after this many actions without getting closer.
    pub no_progress_actions: u32,
    pub max_actions_per_call: u32,
    pub max_replans: u32,
    pub backtrack_tolerance_m: f64,
    /// The local controller steers toward the farthest path point up to this far ahead that
    /// the agent can reach in a straight line.
    pub lookahead_m: f64,
    /// Turn (one `turn_deg` step) while the heading error exceeds this, else move forward.
    pub heading_tolerance_deg: f64,
    /// Give up with `collision` after this many collisions in one call.
    pub max_collisions: u32,
    /// A target inside an obstacle is moved to the nearest traversable cell within this.
    pub target_snap_m: f64,
    /// FMM speed through unknown cells relative to known free ones (1.0 = optimistic).
    pub unknown_speed: f64,
    /// The FMM distance must drop by at least this to count as progress.
    pub progress_epsilon_m: f64,
}

impl Default for ExecutorConfig {
    fn default() -> Self {
        Self {
            arrive_tolerance_m: 0.3,
            no_progress_actions: 12,
            max_actions_per_call: 60,
            max_replans: 20,
            backtrack_tolerance_m: 0.5,
            lookahead_m: 0.75,
            heading_tolerance_deg: 15.0,
            max_collisions: 3,
            target_snap_m: 0.5,
            unknown_speed: 1.0,
            progress_epsilon_m: 0.02,
        }
    }
}

/// Planner context budget (paper: history every 2 steps, at most 50 images a request).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema, PartialEq)]
#[serde(default, deny_unknown_fields)]
pub struct ContextConfig {
    pub history_interval_steps: u32,
    pub max_images: usize,
    pub max_request_bytes: usize,
    pub image_max_side_px: u32,
}

impl Default for ContextConfig {
    fn default() -> Self {
        Self {
            history_interval_steps: 2,
            max_images: 50,
            max_request_bytes: 8 * 1024 * 1024,
            image_max_side_px: 320,
        }
    }
}
