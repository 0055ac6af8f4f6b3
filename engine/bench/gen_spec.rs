//! The subset of the docs/design.md §9 scenario format the generator writes. Field names and order
//! follow §9 exactly; values are rounded at construction so the YAML is stable and readable.

use serde::Serialize;

use crate::scenario::StairSpec;

#[derive(Debug, Clone, Serialize)]
pub struct GenScenario {
    pub name: String,
    pub description: String,
    pub world: GenWorld,
    pub agent: GenAgent,
    pub task: GenTask,
    pub limits: GenLimits,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub perception: Option<GenPerception>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub config: Option<GenConfig>,
}

/// Harness settings a suite is meant to be run with: a two-storey house is for an agent
/// that climbs steps (`config.map.climb_steps`).
#[derive(Debug, Clone, Serialize)]
pub struct GenConfig {
    pub map: GenMapConfig,
}

#[derive(Debug, Clone, Serialize)]
pub struct GenMapConfig {
    pub climb_steps: bool,
}

/// The detector a furnished suite is meant to be run with (`perception.detector`).
#[derive(Debug, Clone, Serialize)]
pub struct GenPerception {
    pub detector: &'static str,
}

#[derive(Debug, Clone, Serialize)]
pub struct GenWorld {
    pub wall: GenWall,
    /// Floor heights of a two-storey house (absent for one storey).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub storeys: Vec<GenStorey>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub stairs: Vec<StairSpec>,
    pub rooms: Vec<GenRoom>,
    pub doors: Vec<GenDoor>,
    pub objects: Vec<GenObject>,
    /// `library` when the house is furnished from the furniture library.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub furniture: Option<&'static str>,
}

#[derive(Debug, Clone, Serialize)]
pub struct GenStorey {
    pub z: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct GenWall {
    pub height: f64,
    pub thickness: f64,
    pub color: [f64; 3],
}

#[derive(Debug, Clone, Serialize)]
pub struct GenRoom {
    pub name: String,
    #[serde(rename = "type")]
    pub room_type: String,
    pub min: [f64; 2],
    pub max: [f64; 2],
    #[serde(skip_serializing_if = "is_ground")]
    pub storey: usize,
}

#[derive(Debug, Clone, Serialize)]
pub struct GenDoor {
    pub between: [String; 2],
    pub at: [f64; 2],
    pub width: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct GenObject {
    pub category: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shape: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub size: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub height: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mesh: Option<String>,
    pub at: [f64; 2],
    pub yaw: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scale: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub color: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "is_ground")]
    pub storey: usize,
}

#[derive(Debug, Clone, Serialize)]
pub struct GenAgent {
    pub start: GenStart,
}

#[derive(Debug, Clone, Serialize)]
pub struct GenStart {
    pub at: [f64; 2],
    pub yaw: f64,
    /// Floor height of the start's storey (absent on the ground floor).
    #[serde(skip_serializing_if = "is_zero")]
    pub z: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct GenTask {
    pub kind: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub target: Option<String>,
    /// Canonical categories that also count as the target when `target` is an open-vocabulary
    /// name ("couch" for a `sofa`), so ground truth does not depend on a synonym table.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub aliases: Vec<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub instruction: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub goal: Option<[f64; 2]>,
    /// Floor height under `goal` when it differs from the start's.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub goal_z: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reference_path: Option<Vec<[f64; 2]>>,
}

#[derive(Debug, Clone, Serialize)]
pub struct GenLimits {
    pub max_steps: u32,
}

/// Centimetre rounding: positions are generated on a 5 cm grid anyway, and short decimals keep
/// the files diff-friendly.
pub fn r2(v: f64) -> f64 {
    let r = (v * 100.0).round() / 100.0;
    if r == 0.0 { 0.0 } else { r }
}

fn is_ground(storey: &usize) -> bool {
    *storey == 0
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}
