//! Pictures the next plan prompt carries besides the current views: the engine-rendered map
//! image (when the mode says so, or `show_map` asked for it) and past observations brought
//! back by `recall`. A rendered map is an observation like any other: an `ob-` id from the
//! same counter, citable as evidence, its PNG in the run folder (`maps/<id>.png`), its
//! SHA-256 and size in the decision's events. The harness's methods on them are in
//! planner_image_ops.rs (so core.rs, which holds the state, does not import them back).

use std::collections::VecDeque;

use crate::planner::MapImageMode;

/// The view name of a rendered map in the observation metadata.
pub const MAP_VIEW: &str = "map";

/// A rendered image with its label, as the request sends it.
#[derive(Debug, Clone)]
pub struct RenderedImage {
    pub id: String,
    pub data_url: String,
    pub caption: String,
    pub sha256: String,
    pub width: u32,
    pub height: u32,
}

/// A past observation `recall` put into the next prompt, and what the planner named to get
/// it (the `ob-` id itself, or a place or entity id).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Recalled {
    pub observation_id: String,
    pub asked_for: String,
    pub view: String,
    pub step: u32,
}

/// The prompt extras' state: mode, a pending `show_map`, pending recalls, recent maps.
#[derive(Default)]
pub struct PlannerImages {
    pub(super) mode: MapImageMode,
    pub(super) map_requested: bool,
    pub(super) recalled: Vec<Recalled>,
    pub(super) rendered: VecDeque<RenderedImage>,
}
