//! `harnessvln import`: benchmark episode files researchers already have (VLN-CE R2R and RxR,
//! habitat ObjectNav v1/v2 and HM3D-OVON) into a suite of scene-mesh scenarios that `eval`
//! runs and scores by the benchmarks' own rules (docs/design.md §12).
//!
//! Readers turn each file into [`ImportedEpisode`]s in our frame (the conversion is
//! [`habitat::pose_from_habitat`], nowhere else); [`select`] picks the subset; [`write`]
//! writes the scenario files and `suite.yaml`.

mod episode;
mod error;
pub mod habitat;
mod objectnav;
mod read;
pub mod select;
mod vlnce;
mod write;

use std::path::{Path, PathBuf};

pub use episode::{FLOOR_TOLERANCE_M, ImportedEpisode, ImportedTask};
pub use error::ImportError;
pub use objectnav::{
    AgentState, ObjectGoal, ObjectnavEpisode, ObjectnavFile, ObjectnavInfo, ViewPoint,
    read_objectnav_file, read_split,
};
pub use select::SampleFile;
pub use vlnce::{
    GtEntry, TimedWord, VlnEpisode, VlnFile, VlnFormat, VlnGoal, VlnInfo, VlnInstruction, read_gt,
    read_vln,
};
pub use write::GENERATOR;

use error::{Result, io};
use write::{SelectionInfo, SourceInfo};

use crate::scenario::MeshUp;

/// Which benchmark the file is.
#[derive(Debug, Clone, PartialEq)]
pub enum ImportKind {
    /// R2R-CE or RxR-CE, with an optional ground truth file and language filter.
    Vlnce {
        gt: Option<PathBuf>,
        languages: Vec<String>,
    },
    /// ObjectNav v1/v2 or OVON (their `content/` folder beside the file).
    Objectnav,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ImportRequest {
    pub kind: ImportKind,
    pub episodes: PathBuf,
    pub scenes: PathBuf,
    pub out: PathBuf,
    pub episodes_list: Option<PathBuf>,
    pub sample: Option<usize>,
    pub seed: u64,
    /// The scene files' up axis; `None` = by dataset (MP3D and Gibson z, else y).
    pub up: Option<MeshUp>,
}

#[derive(Debug, Clone)]
pub struct ImportReport {
    pub suite_file: PathBuf,
    /// What the file was: `R2R-CE`, `RxR-CE`, `ObjectNav` or `HM3D-OVON`.
    pub format: String,
    pub in_file: usize,
    pub written: Vec<(String, String)>,
    /// Episodes whose goal, a route point or every view point is on another floor than
    /// their start (they climb or descend).
    pub cross_floor: usize,
    /// The scene files the episodes use, each once, in order.
    pub scene_files: Vec<PathBuf>,
    /// Every written episode's start on its scene, for the walkability check.
    pub starts: Vec<StartOnScene>,
    /// Lines worth telling the user (episodes filtered out, view points dropped).
    pub notes: Vec<String>,
    pub sample: Option<(PathBuf, SampleFile)>,
}

/// Where an imported episode starts: its scene file and the start in our frame (`z` the
/// feet's height in the file, which is also the scenario's `world.mesh.floor`).
#[derive(Debug, Clone, PartialEq)]
pub struct StartOnScene {
    pub id: String,
    pub scene_file: PathBuf,
    pub up: MeshUp,
    pub at: [f64; 2],
    pub z: f64,
}

fn file_sha(path: &Path) -> Result<String> {
    let bytes = std::fs::read(path).map_err(io("read", path))?;
    Ok(crate::record::sha256_hex(&bytes))
}

fn shown(path: &Path) -> String {
    std::path::absolute(path)
        .unwrap_or_else(|_| path.to_path_buf())
        .display()
        .to_string()
}

pub fn import(req: &ImportRequest) -> Result<ImportReport> {
    let mut notes = Vec::new();
    let (format, mut episodes, in_file, source_gt, languages) = match &req.kind {
        ImportKind::Vlnce { gt, languages } => {
            let (format, episodes, counts) = vlnce::import_vln(&vlnce::VlnRequest {
                episodes: &req.episodes,
                gt: gt.as_deref(),
                languages,
                scenes: &req.scenes,
                up: req.up,
            })?;
            if counts.other_language > 0 {
                notes.push(format!(
                    "{} episode(s) left out: instruction language not in --language {}",
                    counts.other_language,
                    languages.join(", ")
                ));
            }
            let name = match format {
                VlnFormat::R2r => "R2R-CE",
                VlnFormat::Rxr => "RxR-CE",
            };
            (
                name.to_string(),
                episodes,
                counts.in_file,
                gt.clone(),
                languages.clone(),
            )
        }
        ImportKind::Objectnav => {
            let (episodes, counts) = objectnav::import_objectnav(&objectnav::ObjectnavRequest {
                episodes: &req.episodes,
                scenes: &req.scenes,
                up: req.up,
            })?;
            if counts.view_points_off_floor > 0 {
                notes.push(format!(
                    "{} view point(s) on another floor than their episode's start, kept with their floor's height (view_points_z)",
                    counts.view_points_off_floor
                ));
            }
            let ovon = episodes.iter().any(|e| e.family == "ovon");
            let name = if ovon { "HM3D-OVON" } else { "ObjectNav" };
            notes.push(format!(
                "read {} file(s) (the split file and content/)",
                counts.files
            ));
            (
                name.to_string(),
                episodes,
                counts.in_files,
                None,
                Vec::new(),
            )
        }
    };
    let mut selection = SelectionInfo::default();
    if let Some(list) = &req.episodes_list {
        let ids = select::read_id_list(list)?;
        episodes = select::by_list(episodes, &ids, list)?;
        selection.episodes_list = Some(shown(list));
    }
    let mut sample = None;
    if let Some(n) = req.sample {
        if n == 0 {
            return Err(ImportError::Invalid("--sample must be at least 1".into()));
        }
        // Never more than the file holds: the draw allocates by the number taken.
        episodes = select::stratified(episodes, n, req.seed);
        let mut ids: Vec<String> = episodes.iter().map(|e| e.id.clone()).collect();
        ids.sort();
        let file = SampleFile {
            source: shown(&req.episodes),
            sample: n,
            seed: req.seed,
            sha256: select::checksum(&ids),
            ids,
        };
        selection.sample = Some(n);
        selection.seed = Some(req.seed);
        selection.ids_sha256 = Some(file.sha256.clone());
        if episodes.len() < n {
            notes.push(format!(
                "--sample {n}: the file has only {} episode(s), all taken",
                episodes.len()
            ));
        }
        sample = Some(file);
    }
    if episodes.is_empty() {
        return Err(ImportError::Invalid(format!(
            "{}: no episode left to import",
            req.episodes.display()
        )));
    }
    let source = SourceInfo {
        format: format.clone(),
        episodes: shown(&req.episodes),
        sha256: file_sha(&req.episodes)?,
        gt: source_gt.as_deref().map(shown),
        gt_sha256: source_gt.as_deref().map(file_sha).transpose()?,
        languages,
        scenes: shown(&req.scenes),
    };
    let mut extra = Vec::new();
    if let Some(file) = &sample {
        let text = serde_json::to_string_pretty(file).map_err(|e| {
            ImportError::Invalid(format!("{}: {e}", req.out.join("sample.json").display()))
        })?;
        extra.push(("sample.json", text + "\n"));
    }
    let suite_file = write::write_suite(&req.out, &episodes, &source, &selection, &extra)?;
    let sample = sample.map(|file| (req.out.join("sample.json"), file));
    let cross_floor = episodes.iter().filter(|e| e.cross_floor).count();
    let mut written: Vec<(String, String)> = episodes
        .iter()
        .map(|e| (e.id.clone(), e.family.to_string()))
        .collect();
    written.sort();
    let scene_files: std::collections::BTreeSet<PathBuf> =
        episodes.iter().map(|e| e.scene_file.clone()).collect();
    Ok(ImportReport {
        suite_file,
        format,
        in_file,
        written,
        cross_floor,
        scene_files: scene_files.into_iter().collect(),
        starts: episodes
            .iter()
            .map(|e| StartOnScene {
                id: e.id.clone(),
                scene_file: e.scene_file.clone(),
                up: e.up,
                at: e.start.xy,
                z: e.start.z,
            })
            .collect(),
        notes,
        sample,
    })
}
