//! `harnessvln import vlnce|objectnav`: benchmark episode files into a suite (the library
//! side is `harnessvln::bench::import`).

use std::path::PathBuf;

use anyhow::Result;
use clap::{Args, Subcommand, ValueEnum};

use crate::bench::import::{ImportKind, ImportRequest, import};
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
    if report.multi_floor > 0 {
        println!(
            "warning: {} episode(s) have their goal on another floor than the start (multi_floor: true in suite.yaml); the world is the start's floor, so they cannot succeed",
            report.multi_floor
        );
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
