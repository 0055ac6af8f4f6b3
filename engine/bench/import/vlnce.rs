//! VLN-CE episode files: R2R-CE `{split}.json.gz` (`episodes` + `instruction_vocab`) and
//! RxR-Habitat `{split}_{role}.json.gz` (no vocab; instructions carry a language, an
//! annotator and word timings), told apart by those fields, plus the `{split}_gt.json.gz`
//! ground truth (`{"<episode_id>": {locations, actions, forward_steps}}`) whose locations are
//! the reference path nDTW is measured against.

use std::collections::BTreeMap;
use std::path::Path;

use serde::Deserialize;
use serde_json::{Value, json};

use super::episode::{
    FLOOR_TOLERANCE_M, ImportedEpisode, ImportedTask, SceneResolver, default_up, mm, mm2, safe_id,
};
use super::error::{ImportError, Result};
use super::habitat::{point_from_habitat, pose_from_habitat};
use super::read::{self, Id};
use crate::scenario::{MeshUp, ProtocolName};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VlnFormat {
    R2r,
    Rxr,
}

impl VlnFormat {
    pub fn family(self) -> &'static str {
        match self {
            VlnFormat::R2r => "r2r",
            VlnFormat::Rxr => "rxr",
        }
    }
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct VlnGoal {
    pub position: [f64; 3],
    #[serde(default)]
    pub radius: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct VlnInfo {
    #[serde(default)]
    pub geodesic_distance: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct TimedWord {
    pub word: String,
    #[serde(default)]
    pub start_time: Option<f64>,
    #[serde(default)]
    pub end_time: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct VlnInstruction {
    pub instruction_text: String,
    /// R2R: indices into `instruction_vocab.word_list`.
    #[serde(default)]
    pub instruction_tokens: Option<Vec<i64>>,
    /// RxR from here on.
    #[serde(default)]
    pub instruction_id: Option<Id>,
    #[serde(default)]
    pub language: Option<String>,
    #[serde(default)]
    pub annotator_id: Option<Id>,
    #[serde(default)]
    pub edit_distance: Option<f64>,
    #[serde(default)]
    pub timed_instruction: Option<Vec<TimedWord>>,
}

/// One VLN-CE episode as the file has it (habitat frame).
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct VlnEpisode {
    pub episode_id: Id,
    #[serde(default)]
    pub trajectory_id: Option<Id>,
    pub scene_id: String,
    pub start_position: [f64; 3],
    pub start_rotation: [f64; 4],
    #[serde(default)]
    pub info: Option<VlnInfo>,
    pub goals: Vec<VlnGoal>,
    pub instruction: VlnInstruction,
    #[serde(default)]
    pub reference_path: Option<Vec<[f64; 3]>>,
}

/// One entry of `{split}_gt.json.gz`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct GtEntry {
    pub locations: Vec<[f64; 3]>,
    #[serde(default)]
    pub actions: Vec<i64>,
    #[serde(default)]
    pub forward_steps: Option<u64>,
}

/// A parsed VLN-CE file: its format, vocabulary size and episodes in file order.
#[derive(Debug, Clone, PartialEq)]
pub struct VlnFile {
    pub format: VlnFormat,
    pub vocab_words: Option<usize>,
    pub episodes: Vec<VlnEpisode>,
}

pub fn read_vln(path: &Path) -> Result<VlnFile> {
    let doc = read::read_json(path)?;
    let raw = read::episodes(path, &doc)?;
    let vocab_words = match doc.get("instruction_vocab") {
        None => None,
        Some(v) => Some(
            v.get("word_list")
                .and_then(Value::as_array)
                .map(Vec::len)
                .ok_or_else(|| ImportError::File {
                    path: path.to_path_buf(),
                    field: "instruction_vocab.word_list".into(),
                    message: "expected a list of words".into(),
                })?,
        ),
    };
    let mut episodes = Vec::with_capacity(raw.len());
    for (i, value) in raw.iter().enumerate() {
        episodes.push(read::episode::<VlnEpisode>(path, i, value)?);
    }
    let is_rxr = episodes.iter().any(|e| e.instruction.language.is_some());
    let format = match (vocab_words.is_some(), is_rxr) {
        (true, true) => {
            return Err(ImportError::File {
                path: path.to_path_buf(),
                field: "instruction_vocab".into(),
                message: "an R2R vocabulary next to RxR instructions (with `language`): which format is this?".into(),
            });
        }
        (_, true) => VlnFormat::Rxr,
        _ => VlnFormat::R2r,
    };
    Ok(VlnFile {
        format,
        vocab_words,
        episodes,
    })
}

pub fn read_gt(path: &Path) -> Result<BTreeMap<String, GtEntry>> {
    let doc = read::read_json(path)?;
    let map = doc.as_object().ok_or_else(|| ImportError::File {
        path: path.to_path_buf(),
        field: String::new(),
        message: "expected an object {\"<episode_id>\": {locations, actions, forward_steps}}"
            .into(),
    })?;
    let mut out = BTreeMap::new();
    for (id, value) in map {
        let entry: GtEntry = read::field(path, &format!("{id:?}"), value)?;
        out.insert(id.clone(), entry);
    }
    Ok(out)
}

/// What `import vlnce` was asked for.
#[derive(Debug, Clone)]
pub struct VlnRequest<'a> {
    pub episodes: &'a Path,
    pub gt: Option<&'a Path>,
    pub languages: &'a [String],
    pub scenes: &'a Path,
    pub up: Option<MeshUp>,
}

/// Counts the import report prints.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct VlnCounts {
    pub in_file: usize,
    pub other_language: usize,
}

pub fn import_vln(req: &VlnRequest<'_>) -> Result<(VlnFormat, Vec<ImportedEpisode>, VlnCounts)> {
    let file = read_vln(req.episodes)?;
    if !req.languages.is_empty() && file.format == VlnFormat::R2r {
        return Err(ImportError::Invalid(format!(
            "--language applies to RxR files; {} is R2R (it has no instruction languages)",
            req.episodes.display()
        )));
    }
    let gt = req.gt.map(read_gt).transpose()?;
    let mut scenes = SceneResolver::new(req.scenes)?;
    let path = req.episodes;
    let mut counts = VlnCounts {
        in_file: file.episodes.len(),
        ..Default::default()
    };
    let mut out = Vec::new();
    for (i, e) in file.episodes.iter().enumerate() {
        let id = e.episode_id.to_string();
        let err = |field: &str, message: String| read::episode_error(path, i, &id, field, message);
        if !req.languages.is_empty() {
            let lang = e.instruction.language.as_deref().ok_or_else(|| {
                err(
                    "instruction.language",
                    "missing, and --language filters on it".into(),
                )
            })?;
            if !req.languages.iter().any(|l| l == lang) {
                counts.other_language += 1;
                continue;
            }
        }
        if e.instruction.instruction_text.trim().is_empty() {
            return Err(err("instruction.instruction_text", "is empty".into()));
        }
        let start = pose_from_habitat(e.start_position, e.start_rotation).ok_or_else(|| {
            err(
                "start_rotation",
                format!(
                    "{:?} is not a rotation quaternion [x, y, z, w]",
                    e.start_rotation
                ),
            )
        })?;
        let goal = e
            .goals
            .first()
            .ok_or_else(|| err("goals", "needs at least one goal {position, radius}".into()))?;
        if let Some(r) = goal.radius
            && !(r.is_finite() && r >= 0.0)
        {
            return Err(err(
                "goals[0].radius",
                format!("a length, must not be negative, got {r}"),
            ));
        }
        if let Some(d) = e.info.as_ref().and_then(|i| i.geodesic_distance)
            && !(d.is_finite() && d >= 0.0)
        {
            return Err(err(
                "info.geodesic_distance",
                format!("a length, must not be negative, got {d}"),
            ));
        }
        let goal3 = point_from_habitat(goal.position);
        let scene_file = scenes
            .resolve(&e.scene_id)
            .map_err(|m| err("scene_id", m.to_string()))?;
        let locations = match &gt {
            Some(gt) => Some(
                &gt.get(&id)
                    .ok_or_else(|| {
                        err(
                            "episode_id",
                            format!(
                                "no entry in the ground truth {}",
                                req.gt.map(|p| p.display().to_string()).unwrap_or_default()
                            ),
                        )
                    })?
                    .locations,
            ),
            None => e.reference_path.as_ref(),
        };
        let mut route: Vec<[f64; 3]> = locations
            .map(|l| l.iter().map(|p| point_from_habitat(*p)).collect())
            .unwrap_or_default();
        if route.len() < 2 {
            // A route needs two points; the straight start-goal line is the least assumption.
            route = vec![[start.xy[0], start.xy[1], start.z], goal3];
        }
        let off_floor = |p: &[f64; 3]| (p[2] - start.z).abs() > FLOOR_TOLERANCE_M;
        let cross_floor = off_floor(&goal3) || route.iter().any(off_floor);
        // A goal on another floor: the height of its floor above the start's (habitat's
        // positions are on the navmesh, so the goal's own height is that floor's).
        let goal_z = off_floor(&goal3).then(|| mm(goal3[2] - start.z));
        let family = file.format.family();
        let mut meta = BTreeMap::new();
        if let Some(t) = &e.trajectory_id {
            meta.insert("trajectory_id".into(), json!(t.to_string()));
        }
        if let Some(d) = e.info.as_ref().and_then(|i| i.geodesic_distance) {
            meta.insert("geodesic_m".into(), json!(mm(d)));
        }
        if let Some(r) = goal.radius {
            meta.insert("goal_radius_m".into(), json!(r));
        }
        let ins = &e.instruction;
        if let Some(l) = &ins.language {
            meta.insert("language".into(), json!(l));
        }
        if let Some(v) = &ins.instruction_id {
            meta.insert("instruction_id".into(), json!(v.to_string()));
        }
        if let Some(v) = &ins.annotator_id {
            meta.insert("annotator_id".into(), json!(v.to_string()));
        }
        if let Some(v) = ins.edit_distance {
            meta.insert("edit_distance".into(), json!(v));
        }
        if let Some(words) = &ins.timed_instruction {
            meta.insert("timed_words".into(), json!(words.len()));
        }
        if let Some(steps) = gt
            .as_ref()
            .and_then(|g| g.get(&id))
            .and_then(|g| g.forward_steps)
        {
            meta.insert("gt_forward_steps".into(), json!(steps));
        }
        let description = match file.format {
            VlnFormat::R2r => format!(
                "R2R-CE episode {id}{} in {}",
                e.trajectory_id
                    .as_ref()
                    .map(|t| format!(" (trajectory {t})"))
                    .unwrap_or_default(),
                e.scene_id
            ),
            VlnFormat::Rxr => format!(
                "RxR-CE episode {id} in {}: {} instruction{}",
                e.scene_id,
                ins.language.as_deref().unwrap_or("unknown-language"),
                ins.instruction_id
                    .as_ref()
                    .map(|v| format!(" {v}"))
                    .unwrap_or_default()
            ),
        };
        out.push(ImportedEpisode {
            id: format!("{family}-{}", safe_id(&id)),
            source_id: id.clone(),
            family,
            scene_id: e.scene_id.clone(),
            scene_file,
            up: req.up.unwrap_or_else(|| default_up(&e.scene_id)),
            start,
            description,
            task: ImportedTask::Instruction {
                text: ins.instruction_text.trim().to_string(),
                goal: mm2([goal3[0], goal3[1]]),
                goal_z,
                reference_path: route.iter().map(|p| mm2([p[0], p[1]])).collect(),
                reference_path_z: cross_floor
                    .then(|| route.iter().map(|p| mm(p[2] - start.z)).collect()),
            },
            labels: Vec::new(),
            protocols: vec![ProtocolName::Vlnce, ProtocolName::VlnceNostop],
            meta,
            cross_floor,
        });
    }
    Ok((file.format, out, counts))
}
