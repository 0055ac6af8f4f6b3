//! What one dashboard frame shows: plain input structs the loop (or a replay, or a test)
//! fills each decision, read by the panels and the renderer.

use crate::state::{Frame, Pose2};

/// Everything one dashboard frame shows. Plain data so that the loop, a replay or a
/// test can fill it without the engine's live objects.
#[derive(Debug, Clone, Default)]
pub struct DashboardInput {
    pub status: RunStatus,
    pub rgb: RgbView,
    pub map: NavMapView,
    pub harness: HarnessView,
    pub task: TaskView,
    pub todos: Vec<TodoView>,
}

/// Panel 1. `goal_distance_m` comes from the evaluator and is drawn labelled as a
/// diagnostic: it is never an agent input.
#[derive(Debug, Clone, Default)]
pub struct RunStatus {
    pub planner: String,
    pub episode_id: String,
    pub decision: u32,
    pub step: u32,
    pub max_steps: u32,
    pub action: String,
    pub goal_distance_m: Option<f64>,
}

/// Panel 2: RGB bytes row-major HxWx3; `box_px` = [x1, y1, x2, y2] in pixels of this image.
#[derive(Debug, Clone, Default)]
pub struct RgbView {
    pub width: u32,
    pub height: u32,
    pub rgb: Vec<u8>,
    pub box_px: Option<[f64; 4]>,
    pub box_label: String,
}

impl RgbView {
    /// The RGB of an observation frame, with the grounding box of this step in pixels.
    pub fn from_frame(frame: &Frame, box_px: Option<[f64; 4]>, box_label: &str) -> Self {
        Self {
            width: frame.width,
            height: frame.height,
            rgb: frame.rgb.clone(),
            box_px,
            box_label: box_label.to_string(),
        }
    }
}

/// Occupancy grid: row-major, row = y index, cell (i, j) covers
/// [origin + (i, j) * cell_m, origin + (i + 1, j + 1) * cell_m).
#[derive(Debug, Clone, Default)]
pub struct MapGrid {
    pub width: u32,
    pub height: u32,
    pub cell_m: f64,
    pub origin: [f64; 2],
    pub cells: Vec<u8>,
}

pub const CELL_UNKNOWN: u8 = 0;
pub const CELL_FREE: u8 = 1;
pub const CELL_OCCUPIED: u8 = 2;

/// Panel 3: world-frame x/y in metres.
#[derive(Debug, Clone, Default)]
pub struct NavMapView {
    pub grid: MapGrid,
    pub trajectory: Vec<[f64; 2]>,
    pub current_target: Option<[f64; 2]>,
    pub past_targets: Vec<[f64; 2]>,
    pub path: Vec<[f64; 2]>,
    pub frontiers: Vec<[f64; 2]>,
    pub agent: Option<Pose2>,
    /// The floor the map is of ("floor 1 (z 2.80 m)"), once the agent has walked several.
    pub floor: Option<String>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CheckResult {
    Pass,
    Fail,
    #[default]
    NotRun,
}

/// One stop check with its measured value as text (e.g. "median 0.64 m, std 0.03 m").
#[derive(Debug, Clone, Default)]
pub struct StopCheckView {
    pub name: String,
    pub result: CheckResult,
    pub value: String,
}

/// Panel 5.
#[derive(Debug, Clone, Default)]
pub struct HarnessView {
    pub decision: String,
    pub validation: String,
    pub stop_checks: Vec<StopCheckView>,
    pub places: u32,
    pub entities: u32,
    pub edges: u32,
    pub failure_annotations: u32,
    pub executor_actions: u32,
    pub executor_replans: u32,
    pub executor_collisions: u32,
}

/// Panel 6: `kind` "objectnav" | "instruction" | "combined"; `text` the instruction or
/// target category; `action` the current navigation choice (tool and arguments).
#[derive(Debug, Clone, Default)]
pub struct TaskView {
    pub kind: String,
    pub text: String,
    pub action: String,
}

/// Panel 7: one subgoal of the progress memory.
#[derive(Debug, Clone, Default)]
pub struct TodoView {
    pub id: String,
    pub text: String,
    pub status: String,
    pub evidence_ids: Vec<String>,
}
