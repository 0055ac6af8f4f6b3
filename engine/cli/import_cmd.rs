//! `harnessvln import vlnce|objectnav`: benchmark episode files into a suite (the library
//! side is `harnessvln::bench::import`).

use std::collections::BTreeMap;
use std::path::PathBuf;

use anyhow::Result;
use clap::{Args, Subcommand, ValueEnum};
use serde_json::{Value, json};

use crate::bench::import::{ImportKind, ImportRequest, StartOnScene, import};
use crate::scenario::MeshUp;

#[derive(Debug, Subcommand)]
pub enum ImportCommand {
    /// VLN-CE R2R `{split}.json.gz` or RxR-Habitat `{split}_{role}.json.gz` (told apart by
    /// their fields).
    Vlnce(VlnceArgs),
    /// ObjectNav v1/v2 or HM3D-OVON `{split}.json.gz`, with `content/{scene}.json.gz` beside
    /// it.
    Objectnav(ObjectnavArgs),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SceneUp {
    /// MP3D and Gibson scenes z up, everything else y up (habitat's own defaults).
    Auto,
    Y,
    Z,
}

#[derive(Debug, Args)]
pub struct CommonArgs {
    /// The benchmark's episode file.
    #[arg(long)]
    pub episodes: PathBuf,
    /// Folder the episodes' `scene_id`s resolve against (`DIR/<scene_id>`).
    #[arg(long)]
    pub scenes: PathBuf,
    /// Output suite folder (new, empty, or an earlier import to replace).
    #[arg(long)]
    pub out: PathBuf,
    /// Only these episodes: a JSON list of episode ids (or a sample.json written by --sample).
    #[arg(long)]
    pub episodes_list: Option<PathBuf>,
    /// Draw N episodes, scenes in turn (stratified); the ids go to OUT/sample.json with a checksum.
    #[arg(long)]
    pub sample: Option<usize>,
    /// Seed of --sample.
    #[arg(long, default_value_t = 0, requires = "sample")]
    pub seed: u64,
    /// Up axis of the scene files.
    #[arg(long, value_enum, default_value_t = SceneUp::Auto)]
    pub scene_up: SceneUp,
}

#[derive(Debug, Args)]
pub struct VlnceArgs {
    #[command(flatten)]
    pub common: CommonArgs,
    /// `{split}_gt.json.gz`: reference locations nDTW is measured against.
    #[arg(long)]
    pub gt: Option<PathBuf>,
    /// RxR: keep instructions in this language (repeat for several, e.g. en-US en-IN).
    #[arg(long = "language")]
    pub languages: Vec<String>,
}

#[derive(Debug, Args)]
pub struct ObjectnavArgs {
    #[command(flatten)]
    pub common: CommonArgs,
}

fn request(c: &CommonArgs, kind: ImportKind) -> ImportRequest {
    ImportRequest {
        kind,
        episodes: c.episodes.clone(),
        scenes: c.scenes.clone(),
        out: c.out.clone(),
        episodes_list: c.episodes_list.clone(),
        sample: c.sample,
        seed: c.seed,
        up: match c.scene_up {
            SceneUp::Auto => None,
            SceneUp::Y => Some(MeshUp::Y),
            SceneUp::Z => Some(MeshUp::Z),
        },
    }
}

/// A scene that will render without its textures (Basis/KTX2 without a transcoder, no
/// textures at all) is said plainly, once per scene.
fn say_untextured_scenes(scenes: &[PathBuf]) {
    for scene in scenes.iter().filter(|p| p.is_file()) {
        match crate::python::texture_status(scene) {
            Ok(status) if status["textured"] == false => println!(
                "note: {} renders untextured: {}",
                scene.display(),
                status["untextured_reason"]
                    .as_str()
                    .unwrap_or("no reason given")
            ),
            Ok(_) => {}
            Err(e) => println!(
                "note: could not check the textures of {}: {e}",
                scene.display()
            ),
        }
    }
}

/// How many starts are not on a walkable floor of their scene, with the reasons (the mesh
/// world's own motion test); scenes that are absent or unreadable are named as not checked.
fn walkability_lines(starts: &[StartOnScene]) -> Vec<String> {
    let mut scenes: Vec<Value> = Vec::new();
    let mut absent: BTreeMap<String, usize> = BTreeMap::new();
    let mut by_scene: BTreeMap<&PathBuf, Vec<&StartOnScene>> = BTreeMap::new();
    for s in starts {
        by_scene.entry(&s.scene_file).or_default().push(s);
    }
    for (file, list) in &by_scene {
        if !file.is_file() {
            *absent.entry(file.display().to_string()).or_default() += list.len();
            continue;
        }
        let up = if list[0].up == MeshUp::Z { "z" } else { "y" };
        let rows: Vec<Value> = list
            .iter()
            .map(|s| json!({"id": s.id, "at": s.at, "z": s.z}))
            .collect();
        scenes.push(json!({"file": file.display().to_string(), "up": up, "starts": rows}));
    }
    let mut lines: Vec<String> = absent
        .iter()
        .map(|(f, n)| {
            format!("note: walkability was not checked for {n} episode(s): scene {f} is absent")
        })
        .collect();
    if scenes.is_empty() {
        return lines;
    }
    let checked = match crate::python::check_starts(&json!({ "scenes": scenes })) {
        Ok(v) => v,
        Err(e) => {
            lines.push(format!("note: walkability was not checked: {e}"));
            return lines;
        }
    };
    let (mut total, mut off) = (0usize, Vec::new());
    let mut kinds: BTreeMap<String, usize> = BTreeMap::new();
    for scene in checked.as_array().into_iter().flatten() {
        let n = scene["starts"].as_array().map_or(0, Vec::len);
        if scene["checked"] != true {
            let count = by_scene
                .iter()
                .find(|(f, _)| f.display().to_string() == scene["file"].as_str().unwrap_or(""))
                .map_or(0, |(_, l)| l.len());
            lines.push(format!(
                "note: walkability was not checked for {count} episode(s): scene {} could not be read ({})",
                scene["file"].as_str().unwrap_or("?"),
                scene["reason"].as_str().unwrap_or("no reason given")
            ));
            continue;
        }
        total += n;
        for row in scene["starts"].as_array().into_iter().flatten() {
            if row["walkable"] != true {
                *kinds
                    .entry(row["kind"].as_str().unwrap_or("?").to_string())
                    .or_default() += 1;
                off.push(format!(
                    "{}: {}",
                    row["id"].as_str().unwrap_or("?"),
                    row["reason"].as_str().unwrap_or("?")
                ));
            }
        }
    }
    if total > 0 {
        let reasons: Vec<String> = kinds.iter().map(|(k, n)| format!("{n} {k}")).collect();
        lines.push(format!(
            "walkability: {} of {total} checked start(s) not on a walkable floor{}",
            off.len(),
            if reasons.is_empty() {
                String::new()
            } else {
                format!(" ({})", reasons.join("; "))
            }
        ));
        lines.extend(off.iter().take(SHOWN_OFF_STARTS).map(|l| format!("  {l}")));
        if off.len() > SHOWN_OFF_STARTS {
            lines.push(format!("  ... and {} more", off.len() - SHOWN_OFF_STARTS));
        }
    }
    lines
}

/// Refused starts listed one by one, up to this many.
const SHOWN_OFF_STARTS: usize = 10;

pub fn run_import(cmd: &ImportCommand) -> Result<()> {
    let req = match cmd {
        ImportCommand::Vlnce(a) => request(
            &a.common,
            ImportKind::Vlnce {
                gt: a.gt.clone(),
                languages: a.languages.clone(),
            },
        ),
        ImportCommand::Objectnav(a) => request(&a.common, ImportKind::Objectnav),
    };
    let report = import(&req)?;
    println!(
        "{}: {} of {} episode(s) imported -> {}",
        report.format,
        report.written.len(),
        report.in_file,
        report.suite_file.display()
    );
    for note in &report.notes {
        println!("note: {note}");
    }
    if report.cross_floor > 0 {
        println!(
            "note: {} episode(s) cross floors (their goal, a route point or every view point on another floor than the start; cross_floor: true in suite.yaml); the mesh world finds the scan's floors and climbs its stairs",
            report.cross_floor
        );
    }
    for line in walkability_lines(&report.starts) {
        println!("{line}");
    }
    say_untextured_scenes(&report.scene_files);
    if let Some((path, sample)) = &report.sample {
        println!(
            "sample of {} (seed {}): ids sha256 {} -> {}",
            sample.ids.len(),
            sample.seed,
            sample.sha256,
            path.display()
        );
    }
    println!(
        "run it: harnessvln eval {} --out runs/<name>",
        report
            .suite_file
            .parent()
            .map(|p| p.display().to_string())
            .unwrap_or_default()
    );
    Ok(())
}
