//! An episode of a benchmark file, converted: everything in our frame, ready to be written as
//! a scenario. Readers make these; selection and the suite writer consume them.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde_json::Value;

use super::error::{ImportError, MissingScene, Result};
use super::habitat::OurPose;
use crate::scenario::{MeshLabel, MeshUp, ProtocolName};

/// A start or goal this far above or below the start's floor is on another floor.
pub const FLOOR_TOLERANCE_M: f64 = 0.5;

#[derive(Debug, Clone, PartialEq)]
pub enum ImportedTask {
    Instruction {
        text: String,
        goal: [f64; 2],
        /// The goal's floor above the start's, when it is on another floor.
        goal_z: Option<f64>,
        reference_path: Vec<[f64; 2]>,
        /// Each route point's floor above the start's, for a route across floors.
        reference_path_z: Option<Vec<f64>>,
    },
    Objectnav {
        target: String,
        aliases: Vec<String>,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub struct ImportedEpisode {
    /// Suite episode id: family, scene (ObjectNav, whose ids repeat across scenes) and the
    /// dataset's id.
    pub id: String,
    /// The dataset's `episode_id`.
    pub source_id: String,
    /// `r2r`, `rxr`, `objectnav` or `ovon`.
    pub family: &'static str,
    pub scene_id: String,
    pub scene_file: PathBuf,
    pub up: MeshUp,
    pub start: OurPose,
    pub description: String,
    pub task: ImportedTask,
    pub labels: Vec<MeshLabel>,
    pub protocols: Vec<ProtocolName>,
    /// Extra facts for the suite listing (trajectory id, language, geodesic distance, ...).
    pub meta: BTreeMap<String, Value>,
    /// The goal (or every view point of it) is on another floor than the start: the episode
    /// crosses floors (the mesh world climbs its stairs; VLN-CE carries it as task.goal_z).
    pub cross_floor: bool,
}

/// `[A-Za-z0-9_.-]` only, so an id can name a file and a run folder.
pub fn safe_id(text: &str) -> String {
    let s: String = text
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.') {
                c
            } else {
                '_'
            }
        })
        .collect();
    s.trim_start_matches('.').to_string()
}

/// The stem habitat's content files are named by: `mp3d/X/X.glb` -> `X`,
/// `hm3d/val/00800-T/T.basis.glb` -> `T`.
pub fn scene_stem(scene_id: &str) -> String {
    let base = scene_basename(scene_id);
    base.split('.').next().unwrap_or(base).to_string()
}

/// The file name of a scene id, as habitat's goal keys use it.
pub fn scene_basename(scene_id: &str) -> &str {
    scene_id.rsplit(['/', '\\']).next().unwrap_or(scene_id)
}

/// Habitat's default up axis for a scene: MP3D and Gibson meshes are stored z up, glTF
/// (HM3D's `.basis.glb` and everything else) y up.
pub fn default_up(scene_id: &str) -> MeshUp {
    let lower = scene_id.to_lowercase();
    if lower.contains("mp3d") || lower.contains("gibson") {
        MeshUp::Z
    } else {
        MeshUp::Y
    }
}

/// Finds scene files under the scenes folder, checking each once.
pub struct SceneResolver {
    root: PathBuf,
    known: BTreeMap<String, Option<PathBuf>>,
}

impl SceneResolver {
    pub fn new(root: &Path) -> Result<SceneResolver> {
        if !root.is_dir() {
            return Err(ImportError::Invalid(format!(
                "--scenes {}: not a folder",
                root.display()
            )));
        }
        let root = std::path::absolute(root).unwrap_or_else(|_| root.to_path_buf());
        Ok(SceneResolver {
            root,
            known: BTreeMap::new(),
        })
    }

    /// `DIR/<scene_id>` when that file exists.
    pub fn resolve(&mut self, scene_id: &str) -> std::result::Result<PathBuf, MissingScene> {
        let root = &self.root;
        let found = self
            .known
            .entry(scene_id.to_string())
            .or_insert_with(|| {
                let p = root.join(scene_id);
                p.is_file().then_some(p)
            })
            .clone();
        found.ok_or_else(|| MissingScene {
            path: self.root.join(scene_id),
        })
    }
}

/// Millimetres are far below the 5 cm map cells and keep the YAML short.
pub fn mm(v: f64) -> f64 {
    (v * 1000.0).round() / 1000.0
}

pub fn mm2(p: [f64; 2]) -> [f64; 2] {
    [mm(p[0]), mm(p[1])]
}
