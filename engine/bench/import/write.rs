//! Writing imported episodes as a suite `eval` runs: one scenario file per episode (a
//! `world.mesh` world, the start, the task and the benchmark's scoring protocols) and
//! `suite.yaml` listing them with what the dataset says about each. Every file written is
//! loaded back through the scenario loader, so a suite that imports also runs.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Serialize;
use serde_json::Value;

use super::episode::{ImportedEpisode, ImportedTask, mm};
use super::error::{ImportError, Result, io};
use crate::bench::SUITE_FILE;
use crate::scenario::{AgentSpec, MeshSpec, ProtocolName, StartSpec, TaskKind, TaskSpec};

pub const GENERATOR: &str = "harnessvln-import-1";

#[derive(Serialize)]
struct OutWorld {
    mesh: MeshSpec,
}

#[derive(Serialize)]
struct OutScenario<'a> {
    name: &'a str,
    description: &'a str,
    world: OutWorld,
    agent: AgentSpec,
    task: TaskSpec,
    protocols: &'a [ProtocolName],
}

#[derive(Serialize)]
struct OutEntry<'a> {
    id: &'a str,
    file: String,
    family: &'a str,
    task_kind: &'a str,
    scene: &'a str,
    source_episode_id: &'a str,
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    multi_floor: bool,
    #[serde(flatten)]
    meta: &'a BTreeMap<String, Value>,
}

/// Where the episodes came from, for `suite.yaml`.
#[derive(Debug, Clone, Serialize)]
pub struct SourceInfo {
    pub format: String,
    pub episodes: String,
    pub sha256: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gt: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gt_sha256: Option<String>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub languages: Vec<String>,
    pub scenes: String,
}

/// How the episodes were chosen, for `suite.yaml`.
#[derive(Debug, Clone, Default, Serialize)]
pub struct SelectionInfo {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub episodes_list: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sample: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ids_sha256: Option<String>,
}

#[derive(Serialize)]
struct OutSuite<'a> {
    name: String,
    generator: &'static str,
    source: &'a SourceInfo,
    selection: &'a SelectionInfo,
    episodes: Vec<OutEntry<'a>>,
}

fn task_kind(e: &ImportedEpisode) -> TaskKind {
    match e.task {
        ImportedTask::Instruction { .. } => TaskKind::Instruction,
        ImportedTask::Objectnav { .. } => TaskKind::Objectnav,
    }
}

fn scenario_yaml(e: &ImportedEpisode) -> Result<String> {
    let task = match &e.task {
        ImportedTask::Instruction {
            text,
            goal,
            reference_path,
        } => TaskSpec {
            kind: TaskKind::Instruction,
            target: None,
            instruction: Some(text.clone()),
            goal: Some(*goal),
            reference_path: Some(reference_path.clone()),
            aliases: Vec::new(),
        },
        ImportedTask::Objectnav { target, aliases } => TaskSpec {
            kind: TaskKind::Objectnav,
            target: Some(target.clone()),
            instruction: None,
            goal: None,
            reference_path: None,
            aliases: aliases.clone(),
        },
    };
    let doc = OutScenario {
        name: &e.id,
        description: &e.description,
        world: OutWorld {
            mesh: MeshSpec {
                file: e.scene_file.display().to_string(),
                up: e.up,
                floor: mm(e.start.z),
                labels: e.labels.clone(),
            },
        },
        agent: AgentSpec {
            start: StartSpec {
                at: [mm(e.start.xy[0]), mm(e.start.xy[1])],
                // + 0.0 turns a rounded -0.0 into 0.0.
                yaw: (e.start.yaw_rad.to_degrees() * 1e4).round() / 1e4 + 0.0,
            },
        },
        task,
        protocols: &e.protocols,
    };
    serde_yaml::to_string(&doc).map_err(|err| ImportError::Invalid(format!("{}: {err}", e.id)))
}

fn write_atomic(path: &Path, text: &str) -> Result<()> {
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, text).map_err(io("write", &tmp))?;
    std::fs::rename(&tmp, path).map_err(io("rename", path))
}

/// An output folder may be new, empty, or an earlier import (whose files are replaced);
/// anything else is refused rather than mixed into.
fn prepare(out: &Path) -> Result<()> {
    if !out.exists() {
        return std::fs::create_dir_all(out).map_err(io("create directory", out));
    }
    let entries: Vec<PathBuf> = std::fs::read_dir(out)
        .map_err(io("list", out))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    if entries.is_empty() {
        return Ok(());
    }
    let suite = out.join(SUITE_FILE);
    let ours = std::fs::read_to_string(&suite)
        .ok()
        .and_then(|t| serde_yaml::from_str::<serde_yaml::Value>(&t).ok())
        .is_some_and(|d| d.get("generator").and_then(|g| g.as_str()) == Some(GENERATOR));
    if !ours {
        return Err(ImportError::Invalid(format!(
            "--out {}: the folder holds files that are not an imported suite; choose a new or empty folder",
            out.display()
        )));
    }
    for p in entries {
        let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if p.is_file() && (name.ends_with(".yaml") || name == "sample.json") {
            std::fs::remove_file(&p).map_err(io("remove", &p))?;
        }
    }
    Ok(())
}

/// Write the suite; returns the path of `suite.yaml`.
pub fn write_suite(
    out: &Path,
    episodes: &[ImportedEpisode],
    source: &SourceInfo,
    selection: &SelectionInfo,
) -> Result<PathBuf> {
    prepare(out)?;
    let mut sorted: Vec<&ImportedEpisode> = episodes.iter().collect();
    sorted.sort_by(|a, b| a.id.cmp(&b.id));
    if let Some(w) = sorted.windows(2).find(|w| w[0].id == w[1].id) {
        return Err(ImportError::Invalid(format!(
            "two episodes become suite id `{}` (episode_id `{}` twice in the file?)",
            w[0].id, w[0].source_id
        )));
    }
    let mut entries = Vec::with_capacity(sorted.len());
    for e in &sorted {
        let file = format!("{}.yaml", e.id);
        let path = out.join(&file);
        let text = scenario_yaml(e)?;
        crate::scenario::from_str(&text, &path.display().to_string()).map_err(|err| {
            ImportError::Invalid(format!(
                "episode {} ({}) does not make a valid scenario: {err}",
                e.source_id, e.id
            ))
        })?;
        write_atomic(&path, &text)?;
        entries.push(OutEntry {
            id: &e.id,
            file,
            family: e.family,
            task_kind: task_kind(e).as_str(),
            scene: &e.scene_id,
            source_episode_id: &e.source_id,
            multi_floor: e.multi_floor,
            meta: &e.meta,
        });
    }
    let suite = OutSuite {
        name: out
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "imported".into()),
        generator: GENERATOR,
        source,
        selection,
        episodes: entries,
    };
    let path = out.join(SUITE_FILE);
    let text = serde_yaml::to_string(&suite)
        .map_err(|err| ImportError::Invalid(format!("{}: {err}", path.display())))?;
    write_atomic(&path, &text)?;
    Ok(path)
}
