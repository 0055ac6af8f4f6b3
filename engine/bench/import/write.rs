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
    cross_floor: bool,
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
            goal_z,
            reference_path,
            reference_path_z,
        } => TaskSpec {
            kind: TaskKind::Instruction,
            target: None,
            instruction: Some(text.clone()),
            goal: Some(*goal),
            goal_z: *goal_z,
            reference_path: Some(reference_path.clone()),
            reference_path_z: reference_path_z.clone(),
            aliases: Vec::new(),
        },
        ImportedTask::Objectnav { target, aliases } => TaskSpec {
            kind: TaskKind::Objectnav,
            target: Some(target.clone()),
            instruction: None,
            goal: None,
            goal_z: None,
            reference_path: None,
            reference_path_z: None,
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
                z: 0.0,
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

/// An output folder may be new, empty, or an earlier import (which is replaced once the new
/// import has fully succeeded); anything else is refused rather than mixed into.
fn check_out(out: &Path) -> Result<()> {
    if !out.exists() {
        return Ok(());
    }
    if !out.is_dir() {
        return Err(ImportError::Invalid(format!(
            "--out {}: not a folder; choose a new or empty folder",
            out.display()
        )));
    }
    let empty = std::fs::read_dir(out)
        .map_err(io("list", out))?
        .next()
        .is_none();
    if empty || is_imported_suite(out) {
        return Ok(());
    }
    Err(ImportError::Invalid(format!(
        "--out {}: the folder holds files that are not an imported suite; choose a new or empty folder",
        out.display()
    )))
}

fn is_imported_suite(dir: &Path) -> bool {
    std::fs::read_to_string(dir.join(SUITE_FILE))
        .ok()
        .and_then(|t| serde_yaml::from_str::<serde_yaml::Value>(&t).ok())
        .is_some_and(|d| d.get("generator").and_then(|g| g.as_str()) == Some(GENERATOR))
}

/// Files of an earlier import the new one replaces (everything else in the folder is kept).
fn replaced_by_import(path: &Path) -> bool {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
    path.is_file() && (name.ends_with(".yaml") || name == "sample.json")
}

/// A sibling folder the suite is built in; removed unless [`Staging::swap_into`] moved it to
/// the output, so a failed import leaves the earlier one as it was.
struct Staging {
    dir: PathBuf,
    done: bool,
}

impl Staging {
    fn new(out: &Path) -> Result<Self> {
        let (parent, name) = sibling_parts(out)?;
        std::fs::create_dir_all(&parent).map_err(io("create directory", &parent))?;
        let dir = parent.join(format!(".{name}.import-{}", std::process::id()));
        if dir.exists() {
            std::fs::remove_dir_all(&dir).map_err(io("remove", &dir))?;
        }
        std::fs::create_dir(&dir).map_err(io("create directory", &dir))?;
        Ok(Self { dir, done: false })
    }

    /// Replaces `out` with the staged folder: the earlier import's other files are carried
    /// over, then the earlier folder is renamed aside, the new one renamed in, and the old
    /// one removed. A failing step puts back what it moved.
    fn swap_into(mut self, out: &Path) -> Result<()> {
        if !out.exists() {
            std::fs::rename(&self.dir, out).map_err(io("rename", out))?;
            self.done = true;
            return Ok(());
        }
        let (parent, name) = sibling_parts(out)?;
        let mut carried: Vec<(PathBuf, PathBuf)> = Vec::new();
        let entries: Vec<PathBuf> = std::fs::read_dir(out)
            .map_err(io("list", out))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .collect();
        let put_back = |carried: &[(PathBuf, PathBuf)]| {
            for (from, to) in carried {
                let _ = std::fs::rename(to, from);
            }
        };
        for from in entries {
            if replaced_by_import(&from) {
                continue;
            }
            let Some(file) = from.file_name() else {
                continue;
            };
            let to = self.dir.join(file);
            if let Err(e) = std::fs::rename(&from, &to) {
                put_back(&carried);
                return Err(io("move", &from)(e));
            }
            carried.push((from, to));
        }
        let old = parent.join(format!(".{name}.replaced-{}", std::process::id()));
        if old.exists() {
            let _ = std::fs::remove_dir_all(&old);
        }
        if let Err(e) = std::fs::rename(out, &old) {
            put_back(&carried);
            return Err(io("rename", out)(e));
        }
        if let Err(e) = std::fs::rename(&self.dir, out) {
            let _ = std::fs::rename(&old, out);
            put_back(&carried);
            return Err(io("rename", &self.dir)(e));
        }
        self.done = true;
        std::fs::remove_dir_all(&old).map_err(io("remove", &old))
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.done {
            let _ = std::fs::remove_dir_all(&self.dir);
        }
    }
}

/// The output's parent folder and its own name (so the staging folder is on the same file
/// system and a rename swaps it in).
fn sibling_parts(out: &Path) -> Result<(PathBuf, String)> {
    let abs = std::path::absolute(out).map_err(io("resolve", out))?;
    match (abs.parent(), abs.file_name()) {
        (Some(parent), Some(name)) => Ok((parent.to_path_buf(), name.to_string_lossy().into())),
        _ => Err(ImportError::Invalid(format!(
            "--out {}: name a folder (not `/` or `..`)",
            out.display()
        ))),
    }
}

/// Write the suite, and `extra` files (name, text) beside it; returns the path of
/// `suite.yaml`. Everything is written and checked in a sibling folder first: an earlier
/// import in `out` is replaced only once the new one has fully succeeded.
pub fn write_suite(
    out: &Path,
    episodes: &[ImportedEpisode],
    source: &SourceInfo,
    selection: &SelectionInfo,
    extra: &[(&str, String)],
) -> Result<PathBuf> {
    check_out(out)?;
    let mut sorted: Vec<&ImportedEpisode> = episodes.iter().collect();
    sorted.sort_by(|a, b| a.id.cmp(&b.id));
    if let Some(w) = sorted.windows(2).find(|w| w[0].id == w[1].id) {
        return Err(ImportError::Invalid(format!(
            "two episodes become suite id `{}` (episode_id `{}` twice in the file?)",
            w[0].id, w[0].source_id
        )));
    }
    // Checked before anything is written; the error names the episode file and the
    // episode, not a scenario file that would never exist.
    let mut texts = Vec::with_capacity(sorted.len());
    for e in &sorted {
        let file = format!("{}.yaml", e.id);
        let text = scenario_yaml(e)?;
        crate::scenario::from_str(&text, &file).map_err(|err| {
            let problems: Vec<String> = err
                .diagnostics()
                .iter()
                .map(|d| format!("{}: {}", d.field, d.message))
                .collect();
            let problems = if problems.is_empty() {
                err.to_string()
            } else {
                problems.join("; ")
            };
            ImportError::Invalid(format!(
                "{}: episode_id {} (suite id {}): does not make a valid scenario: {problems}",
                source.episodes, e.source_id, e.id
            ))
        })?;
        texts.push((file, text));
    }
    let staging = Staging::new(out)?;
    let mut entries = Vec::with_capacity(sorted.len());
    for (e, (file, text)) in sorted.iter().zip(texts) {
        write_atomic(&staging.dir.join(&file), &text)?;
        entries.push(OutEntry {
            id: &e.id,
            file,
            family: e.family,
            task_kind: task_kind(e).as_str(),
            scene: &e.scene_id,
            source_episode_id: &e.source_id,
            cross_floor: e.cross_floor,
            meta: &e.meta,
        });
    }
    let suite = OutSuite {
        name: sibling_parts(out)?.1,
        generator: GENERATOR,
        source,
        selection,
        episodes: entries,
    };
    let staged = staging.dir.join(SUITE_FILE);
    let text = serde_yaml::to_string(&suite).map_err(|err| {
        ImportError::Invalid(format!("{}: {err}", out.join(SUITE_FILE).display()))
    })?;
    write_atomic(&staged, &text)?;
    for (name, text) in extra {
        write_atomic(&staging.dir.join(name), text)?;
    }
    staging.swap_into(out)?;
    Ok(out.join(SUITE_FILE))
}
