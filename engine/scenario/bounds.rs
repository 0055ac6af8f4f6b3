//! Every bound a scenario value must satisfy, named in one place. The loader checks them
//! (`validate.rs`), `scenarios/README.md` prints them (its table is generated from this file
//! and kept current by a test), and nothing else should repeat these numbers.
//!
//! The bounds are wide enough for any plausible indoor episode and narrow enough that no
//! accepted value can hang the renderer or the planner or exhaust memory: sizes bound the
//! maps, steps bound the loops, counts and lengths bound the document.

use crate::geometry::{GROW_BLOCK_CELLS, INITIAL_SIDE_M, MAX_CELLS};
use crate::state::HarnessConfig;

/// An interval of allowed values: `[min, max]`, or `(min, max]` when `min_exclusive`.
/// Every value must also be finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub min: f64,
    pub min_exclusive: bool,
    pub max: f64,
}

impl Range {
    /// `[min, max]`.
    pub const fn closed(min: f64, max: f64) -> Self {
        Self {
            min,
            min_exclusive: false,
            max,
        }
    }

    /// `(0, max]`: a positive quantity.
    pub const fn positive(max: f64) -> Self {
        Self {
            min: 0.0,
            min_exclusive: true,
            max,
        }
    }

    pub fn contains(&self, value: f64) -> bool {
        let above = if self.min_exclusive {
            value > self.min
        } else {
            value >= self.min
        };
        value.is_finite() && above && value <= self.max
    }

    /// `(0, 1]`, `[1, 10000]`: the interval as a reader writes it.
    pub fn describe(&self) -> String {
        let open = if self.min_exclusive { '(' } else { '[' };
        format!("{open}{}, {}]", number(self.min), number(self.max))
    }
}

/// A value as a message shows it: `1e308`, not 309 digits.
pub fn show(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// `16000000` as `16e6`-free text with thousands kept readable for the table.
fn number(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() >= 1e4 {
        let digits = format!("{}", v as i64);
        let mut out = String::new();
        for (i, c) in digits.chars().enumerate() {
            if i > 0 && (digits.len() - i) % 3 == 0 {
                out.push('_');
            }
            out.push(c);
        }
        out
    } else {
        format!("{v}")
    }
}

/// One bounded field: its path (`[]` stands for any index), allowed range, unit and reason.
#[derive(Debug, Clone, Copy)]
pub struct FieldBound {
    pub field: &'static str,
    pub range: Range,
    pub unit: &'static str,
    pub why: &'static str,
}

const fn bound(
    field: &'static str,
    range: Range,
    unit: &'static str,
    why: &'static str,
) -> FieldBound {
    FieldBound {
        field,
        range,
        unit,
        why,
    }
}

// ---- the world -------------------------------------------------------------------------

/// Any coordinate of a room corner, door, object, start, goal or route point.
pub const COORD_M: Range = Range::closed(-1000.0, 1000.0);
/// The world's bounding box (all rooms, walls included), per axis.
pub const WORLD_EXTENT_M: f64 = 200.0;
pub const WALL_HEIGHT_M: Range = Range::closed(0.1, 10.0);
pub const WALL_THICKNESS_M: Range = Range::closed(0.01, 1.0);
pub const DOOR_WIDTH_M: Range = Range::closed(0.2, 20.0);
/// Box extents on the floor plane.
pub const OBJECT_EXTENT_M: Range = Range::closed(0.01, 20.0);
/// Half the box extents.
pub const CYLINDER_RADIUS_M: Range = Range::closed(0.005, 10.0);
/// Box and cylinder heights.
pub const OBJECT_HEIGHT_M: Range = Range::closed(0.01, 10.0);
pub const MESH_SCALE: Range = Range::closed(0.01, 10.0);
/// Yaw angles of objects and the start, degrees.
pub const YAW_DEG: Range = Range::closed(-360.0, 360.0);

// ---- the episode -----------------------------------------------------------------------

/// Environment-step budgets: `config.sim.max_steps`, `limits.max_steps`.
pub const STEPS: Range = Range::closed(1.0, 10_000.0);
/// Steps counted from the start: `faults[].at_step`, `expect.min_steps`, `expect.max_steps`.
pub const AT_STEP: Range = Range::closed(0.0, 10_000.0);
/// Success radii: `limits.success_distance` and both `config.sim.success_distance_*`.
pub const SUCCESS_DISTANCE_M: Range = Range::positive(20.0);
pub const FAULT_CALL: Range = Range::closed(1.0, 10_000.0);
pub const FAULT_MAGNITUDE: Range = Range::closed(0.0, 20.0);
pub const DEPTH_NOISE_M: Range = Range::closed(0.0, 5.0);
pub const PLANNER_TIMEOUT_S: Range = Range::positive(3600.0);
pub const PLANNER_MAX_TOKENS: Range = Range::closed(1.0, 1_000_000.0);
pub const PLANNER_MAX_RETRIES: Range = Range::closed(0.0, 20.0);
/// One planner call, every attempt and wait included.
pub const PLANNER_CALL_TIMEOUT_S: Range = Range::positive(3600.0);
pub const PLANNER_MAX_CONSECUTIVE_FAILURES: Range = Range::closed(1.0, 100.0);
pub const TEMPERATURE: Range = Range::closed(0.0, 2.0);

// ---- counts and lengths (memory bounded by construction) -------------------------------

/// A scenario file larger than this is refused before it is parsed.
pub const FILE_BYTES_MAX: usize = 1 << 20;
/// Nodes (scalars, sequences, mappings) after every alias is expanded.
pub const EXPANDED_NODES_MAX: u64 = 100_000;
/// Scalar text after every alias is expanded.
pub const EXPANDED_BYTES_MAX: u64 = 4 << 20;
/// Nesting of sequences and mappings (the format itself needs 5).
pub const NESTING_MAX: usize = 32;
pub const ROOMS_MAX: usize = 200;
pub const DOORS_MAX: usize = 400;
pub const OBJECTS_MAX: usize = 2000;
/// `task.aliases`, and `aliases` of each object.
pub const ALIASES_MAX: usize = 32;
pub const REFERENCE_POINTS_MAX: usize = 10_000;
pub const FAULTS_MAX: usize = 100;
pub const TOOLS_MAX: usize = 32;
pub const EXPECT_EVENTS_MAX: usize = 100;
/// `name` (also a folder name and an episode id).
pub const NAME_CHARS_MAX: usize = 128;
/// `description` and `task.instruction`.
pub const TEXT_CHARS_MAX: usize = 8192;
/// Every other string: room names and types, categories, aliases, paths, URLs, model names.
pub const LABEL_CHARS_MAX: usize = 512;

/// Counts and lengths for the README table: what, the limit, why.
pub const LIMITS: &[(&str, usize, &str)] = &[
    (
        "scenario file size, bytes",
        FILE_BYTES_MAX,
        "refused before parsing; the largest generated scenario is 6 KB",
    ),
    (
        "nodes after alias expansion",
        EXPANDED_NODES_MAX as usize,
        "a small file with many aliases of one anchor would otherwise expand to gigabytes",
    ),
    (
        "scalar bytes after alias expansion",
        EXPANDED_BYTES_MAX as usize,
        "same, for aliases of a long string",
    ),
    ("nesting depth", NESTING_MAX, "the format needs 5 levels"),
    ("world.rooms", ROOMS_MAX, "rooms are checked pairwise"),
    ("world.doors", DOORS_MAX, "two per room is plenty"),
    (
        "world.objects",
        OBJECTS_MAX,
        "every object is a pybullet body",
    ),
    (
        "task.aliases, world.objects[].aliases",
        ALIASES_MAX,
        "names matched per detection",
    ),
    (
        "task.reference_path points",
        REFERENCE_POINTS_MAX,
        "nDTW is quadratic in the route length",
    ),
    ("faults", FAULTS_MAX, "checked on every tool call"),
    ("tools", TOOLS_MAX, "each is loaded at episode start"),
    (
        "expect.events",
        EXPECT_EVENTS_MAX,
        "checked against the log",
    ),
    (
        "name, characters",
        NAME_CHARS_MAX,
        "also a file name and an episode id; no control characters",
    ),
    (
        "description, task.instruction, characters",
        TEXT_CHARS_MAX,
        "the instruction goes into every prompt",
    ),
    (
        "any other string, characters",
        LABEL_CHARS_MAX,
        "names, categories, paths, URLs",
    ),
];

// ---- the harness configuration ---------------------------------------------------------

/// `turn_deg` must divide 90 so that a four-view observation faces its start heading again.
pub const TURN_DIVIDES_DEG: f64 = 90.0;
/// The obstacle inflation disk, in cells (`(agent_radius_m + inflation_margin_m) / cell_m`):
/// it is stamped on every occupied cell, so its cost grows with the square of this.
pub const INFLATION_RADIUS_CELLS_MAX: f64 = 25.0;

/// The bound of every `config:` value, by path. A test checks that every field of
/// [`HarnessConfig`] has an entry and that every default lies inside it.
pub const CONFIG: &[FieldBound] = &[
    bound(
        "config.sim.max_steps",
        STEPS,
        "steps",
        "an episode must end",
    ),
    bound(
        "config.sim.success_distance_objectnav_m",
        SUCCESS_DISTANCE_M,
        "m",
        "a radius around the goal",
    ),
    bound(
        "config.sim.success_distance_instruction_m",
        SUCCESS_DISTANCE_M,
        "m",
        "a radius around the goal",
    ),
    bound(
        "config.sim.forward_step_m",
        Range::closed(0.01, 1.0),
        "m",
        "collision is swept along the step in 2 cm samples",
    ),
    bound(
        "config.sim.turn_deg",
        Range::closed(1.0, 90.0),
        "deg",
        "must also divide 90; the controller tries every turn of a full circle",
    ),
    bound(
        "config.sim.sensor_height_m",
        Range::closed(0.05, 3.0),
        "m",
        "a camera on an indoor robot",
    ),
    bound(
        "config.sim.agent_radius_m",
        Range::closed(0.02, 1.0),
        "m",
        "an indoor robot fits through a door",
    ),
    bound(
        "config.sim.agent_height_m",
        Range::closed(0.2, 3.0),
        "m",
        "a robot or a person indoors",
    ),
    bound(
        "config.sim.max_climb_m",
        Range::closed(0.0, 0.5),
        "m",
        "a step, not a wall",
    ),
    bound(
        "config.sim.max_slope_deg",
        Range::closed(0.0, 60.0),
        "deg",
        "a ramp, not a wall",
    ),
    bound(
        "config.sim.image_width",
        Range::closed(32.0, 1024.0),
        "px",
        "render time and memory grow with the pixel count",
    ),
    bound(
        "config.sim.image_height",
        Range::closed(32.0, 1024.0),
        "px",
        "render time and memory grow with the pixel count",
    ),
    bound(
        "config.sim.hfov_deg",
        Range::closed(10.0, 150.0),
        "deg",
        "wider views reach far sideways and grow the map",
    ),
    bound(
        "config.sim.depth_min_m",
        Range::closed(0.01, 2.0),
        "m",
        "must also be below depth_max_m",
    ),
    bound(
        "config.sim.depth_max_m",
        Range::closed(0.5, 20.0),
        "m",
        "every frame grows the map to cover this range",
    ),
    bound(
        "config.map.cell_m",
        Range::closed(0.01, 0.5),
        "m",
        "the map of the world must also fit the cell cap below",
    ),
    bound(
        "config.map.inflation_margin_m",
        Range::closed(0.0, 1.0),
        "m",
        "the inflation disk is stamped on every obstacle cell",
    ),
    bound(
        "config.map.obstacle_min_height_m",
        Range::closed(0.0, 3.0),
        "m",
        "must also be below obstacle_max_height_m",
    ),
    bound(
        "config.map.obstacle_max_height_m",
        Range::closed(0.05, 10.0),
        "m",
        "walls are at most 10 m tall",
    ),
    bound(
        "config.memory.panorama_history",
        Range::closed(0.0, 100.0),
        "",
        "entries kept in working memory",
    ),
    bound(
        "config.memory.feedback_history",
        Range::closed(0.0, 100.0),
        "",
        "entries kept in working memory",
    ),
    bound(
        "config.graph.place_merge_m",
        Range::closed(0.05, 10.0),
        "m",
        "also the cell of the place index",
    ),
    bound(
        "config.graph.entity_merge_m",
        Range::closed(0.05, 10.0),
        "m",
        "also the cell of the entity index",
    ),
    bound(
        "config.graph.retrieval_seeds",
        Range::closed(1.0, 50.0),
        "",
        "retrieval needs a seed",
    ),
    bound(
        "config.graph.retrieval_place_limit",
        Range::closed(1.0, 50.0),
        "",
        "places per prompt",
    ),
    bound(
        "config.graph.recency_weight",
        Range::closed(0.0, 10.0),
        "",
        "a score weight",
    ),
    bound(
        "config.graph.salience_weight",
        Range::closed(0.0, 10.0),
        "",
        "a score weight",
    ),
    bound(
        "config.graph.failure_penalty",
        Range::closed(0.0, 10.0),
        "",
        "a score weight",
    ),
    bound(
        "config.graph.penalty_cap",
        Range::closed(0.0, 10.0),
        "",
        "a score weight",
    ),
    bound(
        "config.graph.failure_decay",
        Range::closed(0.0, 1.0),
        "",
        "a multiplier of a weight in [0, 1]",
    ),
    bound(
        "config.graph.failure_reinforce",
        Range::closed(0.0, 1.0),
        "",
        "added to a weight in [0, 1]",
    ),
    bound(
        "config.graph.recency_half_life_steps",
        Range::closed(0.1, 100_000.0),
        "steps",
        "divides the age",
    ),
    bound(
        "config.graph.failure_initial_weight",
        Range::positive(1.0),
        "",
        "a weight in (0, 1]",
    ),
    bound(
        "config.graph.failure_applicable_min",
        Range::closed(0.0, 1.0),
        "",
        "compared with a weight in [0, 1]",
    ),
    bound(
        "config.graph.max_waypoints_per_place",
        Range::closed(1.0, 100.0),
        "",
        "bounds a place node",
    ),
    bound(
        "config.graph.waypoint_spacing_m",
        Range::closed(0.01, 10.0),
        "m",
        "a distance on the floor",
    ),
    bound(
        "config.graph.retrieval_tokens_per_place",
        Range::closed(1.0, 100.0),
        "",
        "prompt size per place",
    ),
    bound(
        "config.graph.retrieval_entities_per_place",
        Range::closed(1.0, 100.0),
        "",
        "prompt size per place",
    ),
    bound(
        "config.graph.retrieval_evidence_per_place",
        Range::closed(1.0, 100.0),
        "",
        "prompt size per place",
    ),
    bound(
        "config.graph.retrieval_failures_per_place",
        Range::closed(1.0, 100.0),
        "",
        "prompt size per place",
    ),
    bound(
        "config.stop.depth_patch_px",
        Range::closed(1.0, 51.0),
        "px",
        "a patch around one pixel",
    ),
    bound(
        "config.stop.depth_std_max_m",
        Range::closed(0.0, 20.0),
        "m",
        "within the depth range",
    ),
    bound(
        "config.stop.depth_pass_m",
        Range::positive(20.0),
        "m",
        "within the depth range",
    ),
    bound(
        "config.stop.projected_target_pass_m",
        Range::positive(20.0),
        "m",
        "a radius around the target",
    ),
    bound(
        "config.stop.depth_clip_m",
        Range::positive(20.0),
        "m",
        "within the depth range",
    ),
    bound(
        "config.stop.projected_max_age_steps",
        Range::closed(0.0, 100_000.0),
        "steps",
        "within an episode",
    ),
    bound(
        "config.stop.cooldown_steps",
        Range::closed(0.0, 1_000.0),
        "steps",
        "a short pause after a rejection",
    ),
    bound(
        "config.stop.budget_auto_stop_steps",
        Range::closed(0.0, 1_000.0),
        "steps",
        "the end of the step budget",
    ),
    bound(
        "config.stop.not_target_radius_m",
        Range::positive(5.0),
        "m",
        "a radius around an object",
    ),
    bound(
        "config.executor.arrive_tolerance_m",
        Range::closed(0.01, 5.0),
        "m",
        "a radius around the waypoint",
    ),
    bound(
        "config.executor.no_progress_actions",
        Range::closed(1.0, 10_000.0),
        "actions",
        "a navigation call must end",
    ),
    bound(
        "config.executor.max_actions_per_call",
        Range::closed(1.0, 10_000.0),
        "actions",
        "a navigation call must end",
    ),
    bound(
        "config.executor.max_replans",
        Range::closed(0.0, 1000.0),
        "",
        "each replan runs the fast marching method",
    ),
    bound(
        "config.executor.backtrack_tolerance_m",
        Range::closed(0.01, 5.0),
        "m",
        "a radius around the waypoint",
    ),
    bound(
        "config.executor.lookahead_m",
        Range::closed(0.05, 10.0),
        "m",
        "a distance along the path",
    ),
    bound(
        "config.executor.heading_tolerance_deg",
        Range::closed(1.0, 180.0),
        "deg",
        "an angle",
    ),
    bound(
        "config.executor.max_collisions",
        Range::closed(1.0, 1000.0),
        "",
        "a navigation call must end",
    ),
    bound(
        "config.executor.target_snap_m",
        Range::closed(0.0, 5.0),
        "m",
        "cells within it are searched",
    ),
    bound(
        "config.executor.unknown_speed",
        Range::closed(0.001, 1.0),
        "",
        "a speed relative to free cells",
    ),
    bound(
        "config.executor.progress_epsilon_m",
        Range::closed(0.0, 1.0),
        "m",
        "a distance",
    ),
    bound(
        "config.context.history_interval_steps",
        Range::closed(1.0, 1000.0),
        "steps",
        "an interval",
    ),
    bound(
        "config.context.max_images",
        Range::closed(1.0, 200.0),
        "",
        "images per request",
    ),
    bound(
        "config.context.max_request_bytes",
        Range::closed(65_536.0, 67_108_864.0),
        "bytes",
        "one request, 64 KiB to 64 MiB",
    ),
    bound(
        "config.context.image_max_side_px",
        Range::closed(32.0, 2048.0),
        "px",
        "images sent to the planner",
    ),
    bound(
        "config.observe.novel_min_cells",
        Range::closed(0.0, 1_000_000.0),
        "cells",
        "a count of map cells",
    ),
    bound(
        "config.observe.novel_min_fraction",
        Range::closed(0.0, 1.0),
        "",
        "a share of a view's cells",
    ),
];

/// World and episode values for the README table (the checks use the constants directly).
pub const WORLD: &[FieldBound] = &[
    bound(
        "world.rooms[].min, .max, and every other [x, y]",
        COORD_M,
        "m",
        "an indoor world near the origin",
    ),
    bound(
        "world: bounding box of all rooms, per axis",
        Range::positive(WORLD_EXTENT_M),
        "m",
        "bounds the maps built of the world",
    ),
    bound(
        "world.wall.height",
        WALL_HEIGHT_M,
        "m",
        "the renderer stalls on very large faces",
    ),
    bound(
        "world.wall.thickness",
        WALL_THICKNESS_M,
        "m",
        "a wall, not a slab",
    ),
    bound(
        "world.doors[].width",
        DOOR_WIDTH_M,
        "m",
        "an opening an agent can pass",
    ),
    bound(
        "world.objects[].size[0], size[1]",
        OBJECT_EXTENT_M,
        "m",
        "must also fit inside its room",
    ),
    bound(
        "world.objects[].radius",
        CYLINDER_RADIUS_M,
        "m",
        "must also fit inside its room",
    ),
    bound(
        "world.objects[].size[2], .height",
        OBJECT_HEIGHT_M,
        "m",
        "no taller than a wall can be",
    ),
    bound(
        "world.objects[].scale",
        MESH_SCALE,
        "",
        "a mesh from pybullet_data at a plausible size",
    ),
    bound(
        "world.objects[].yaw, agent.start.yaw",
        YAW_DEG,
        "deg",
        "an angle",
    ),
    bound("limits.max_steps", STEPS, "steps", "an episode must end"),
    bound(
        "expect.min_steps, expect.max_steps, faults[].at_step",
        AT_STEP,
        "steps",
        "within the largest budget",
    ),
    bound(
        "limits.success_distance",
        SUCCESS_DISTANCE_M,
        "m",
        "a radius around the goal",
    ),
    bound("faults[].call", FAULT_CALL, "", "counts calls of one tool"),
    bound(
        "faults[].magnitude",
        FAULT_MAGNITUDE,
        "",
        "depth noise in metres at most",
    ),
    bound(
        "perception.depth_noise_m",
        DEPTH_NOISE_M,
        "m",
        "noise within the depth range",
    ),
];

/// The bound of every number of a `planner:` block and a `--planner-config` file, by key
/// (`planner.` + the key). A test checks that every number field of `PlannerSpec` has one.
/// [`PLANNER_ROLE_KEYS`] are also allowed under `roles.<role>.` with the same bound.
pub const PLANNER: &[FieldBound] = &[
    bound(
        "planner.timeout_s",
        PLANNER_TIMEOUT_S,
        "s",
        "a request must end",
    ),
    bound(
        "planner.call_timeout_s",
        PLANNER_CALL_TIMEOUT_S,
        "s",
        "one planner call, every attempt and wait included",
    ),
    bound(
        "planner.max_retries",
        PLANNER_MAX_RETRIES,
        "",
        "each retry waits up to timeout_s",
    ),
    bound(
        "planner.max_consecutive_failures",
        PLANNER_MAX_CONSECUTIVE_FAILURES,
        "",
        "failed calls in a row before the episode ends",
    ),
    bound(
        "planner.max_tokens",
        PLANNER_MAX_TOKENS,
        "",
        "a reply budget",
    ),
    bound("planner.temperature", TEMPERATURE, "", "the API's range"),
];

/// Planner keys a role (`planner.roles.<role>.`) may set too, under the same bound.
pub const PLANNER_ROLE_KEYS: &[&str] = &["max_tokens", "temperature"];

/// The bound of a planner number by its key (`timeout_s`, `temperature`).
pub fn planner_bound(key: &str) -> Option<&'static FieldBound> {
    PLANNER
        .iter()
        .find(|b| b.field.strip_prefix("planner.") == Some(key))
}

/// Rules that tie fields together, for the README: fields, rule.
pub const RULES: &[(&str, &str)] = &[
    (
        "config.sim.turn_deg",
        "divides 90 (a four-view observation turns 90 / turn_deg times per view)",
    ),
    (
        "config.sim.depth_min_m, depth_max_m",
        "depth_min_m < depth_max_m",
    ),
    (
        "config.map.obstacle_min_height_m, obstacle_max_height_m",
        "min < max",
    ),
    (
        "config.map.cell_m, inflation_margin_m, config.sim.agent_radius_m",
        "(agent_radius_m + inflation_margin_m) / cell_m <= 25 cells",
    ),
    (
        "config.map.cell_m, config.sim.depth_max_m, hfov_deg, world",
        "the agent map of the world (its bounding box plus the sensor reach on each side, at least the 20 m start square) needs at most 16_000_000 cells",
    ),
    (
        "world.objects[]",
        "a box or cylinder footprint (rotated by yaw) lies inside the room holding its centre, inside the walls' inner faces",
    ),
    (
        "agent.start.at",
        "inside a room and the agent's disk clear of every box and cylinder",
    ),
];

/// The bound of a `config:` field by its path, e.g. `config.sim.turn_deg`.
pub fn config_bound(path: &str) -> Option<&'static FieldBound> {
    CONFIG.iter().find(|b| b.field == path)
}

/// How far one frame can reach sideways: the map grows to cover this around the camera.
pub fn sensor_reach_m(config: &HarnessConfig) -> f64 {
    let half_fov = (config.sim.hfov_deg / 2.0).to_radians();
    config.sim.depth_max_m * 1.0f64.hypot(half_fov.tan()) + 2.0 * config.map.cell_m
}

/// Cells of the agent map once it has seen every corner of a world of `extent_m` (its
/// bounding box), per `AgentMap`'s growth rule: the start square, grown by whole blocks to
/// cover the sensor reach around every pose.
pub fn agent_map_cells(extent_m: [f64; 2], config: &HarnessConfig) -> f64 {
    let cell = config.map.cell_m;
    let reach = sensor_reach_m(config);
    let side = |extent: f64| {
        let needed = (extent + 2.0 * reach) / cell + 2.0;
        needed.max(INITIAL_SIDE_M / cell).ceil() + 2.0 * GROW_BLOCK_CELLS as f64
    };
    side(extent_m[0]) * side(extent_m[1])
}

/// The cap on map cells (agent map and ground-truth occupancy alike).
pub const MAP_CELLS_MAX: usize = MAX_CELLS;

/// The generated section of `scenarios/README.md` (between its `bounds` markers).
pub fn readme_section() -> String {
    let mut out = String::from("| field | allowed | unit | why |\n| --- | --- | --- | --- |\n");
    for b in WORLD.iter().chain(PLANNER).chain(CONFIG) {
        let key = b.field.strip_prefix("planner.").unwrap_or("");
        let field = if PLANNER_ROLE_KEYS.contains(&key) {
            format!("{}, planner.roles.*.{key}", b.field)
        } else {
            b.field.to_string()
        };
        out.push_str(&format!(
            "| `{field}` | {} | {} | {} |\n",
            b.range.describe(),
            b.unit,
            b.why
        ));
    }
    out.push_str("\nRules between fields:\n\n| fields | rule |\n| --- | --- |\n");
    for (fields, rule) in RULES {
        out.push_str(&format!("| `{fields}` | {rule} |\n"));
    }
    out.push_str("\nCounts and lengths:\n\n| what | at most | why |\n| --- | --- | --- |\n");
    for (what, max, why) in LIMITS {
        out.push_str(&format!("| {what} | {} | {why} |\n", number(*max as f64)));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every leaf of the default config as `(config.a.b, value)`.
    fn leaves(value: &serde_json::Value, path: String, out: &mut Vec<(String, f64)>) {
        match value {
            serde_json::Value::Object(map) => {
                for (k, v) in map {
                    leaves(v, format!("{path}.{k}"), out);
                }
            }
            // Named choices (sim.renderer) are enums, checked when the YAML is parsed.
            serde_json::Value::String(_) | serde_json::Value::Bool(_) => {}
            other => out.push((path, other.as_f64().unwrap_or(f64::NAN))),
        }
    }

    #[test]
    fn every_config_field_has_a_bound_holding_its_default() {
        let value = serde_json::to_value(HarnessConfig::default()).unwrap();
        let mut all = Vec::new();
        leaves(&value, "config".into(), &mut all);
        assert!(all.len() > 50, "{all:?}");
        for (path, default) in &all {
            let b = config_bound(path).unwrap_or_else(|| panic!("{path} has no bound"));
            assert!(
                b.range.contains(*default),
                "{path}: default {default} outside {}",
                b.range.describe()
            );
        }
        assert_eq!(all.len(), CONFIG.len(), "a bound names no config field");
    }

    #[test]
    fn ranges_read_as_intervals() {
        assert_eq!(Range::positive(1.0).describe(), "(0, 1]");
        assert_eq!(Range::closed(1.0, 10_000.0).describe(), "[1, 10_000]");
        assert!(!Range::positive(1.0).contains(0.0));
        assert!(!Range::closed(0.0, 1.0).contains(f64::NAN));
        assert!(Range::closed(0.0, 1.0).contains(1.0));
    }

    #[test]
    fn the_default_map_of_a_plausible_house_fits_the_cap() {
        let cfg = HarnessConfig::default();
        assert!(agent_map_cells([30.0, 30.0], &cfg) < MAP_CELLS_MAX as f64);
        // 150 m is fine at 5 cm cells; 200 m is not.
        assert!(agent_map_cells([150.0, 150.0], &cfg) < MAP_CELLS_MAX as f64);
        assert!(agent_map_cells([200.0, 200.0], &cfg) > MAP_CELLS_MAX as f64);
    }
}
