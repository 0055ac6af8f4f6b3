//! `harnessvln generate`: a deterministic benchmark of procedural houses with ObjectNav
//! (HM3D-v2 categories and open-vocabulary names) and instruction (R2R- and RxR-like)
//! episodes, one docs/design.md §9 scenario file each, plus `suite.yaml` listing them.
//! The same seed gives byte-identical files.

use std::path::{Path, PathBuf};

use serde::Serialize;

use super::episodes::{Episode, EpisodeContext};
use super::error::{BenchError, Result, io};
use super::gen_spec::{GenAgent, GenLimits, GenPerception, GenScenario, GenStart, GenTask, r2};
use super::grid::NavGrid;
use super::house::{House, all_rooms_connected, generate_house};
use super::rng::SplitMix64;
use super::storey_generate::storeyed_episodes;
use crate::scenario::{DetectorKind, Furniture};
use crate::state::HarnessConfig;

/// Agent radius plus this margin is the clearance of generated starts and paths, so a start
/// that is free on the 5 cm grid never collides in the simulator.
const CLEARANCE_MARGIN_M: f64 = 0.05;
/// Starts closer than this (geodesic) to the goal are avoided when the house allows.
pub const MIN_START_GOAL_GEODESIC_M: f64 = 4.0;
pub const SUITE_FILE: &str = "suite.yaml";

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct GeneratedEpisode {
    pub id: String,
    pub file: String,
    pub family: String,
    pub task_kind: String,
    pub geodesic_m: f64,
    /// ObjectNav: categories in the house a detector confuses with the target.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub lookalikes: Vec<String>,
    /// Two-storey houses: the storeys of the start and of the goal.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub floors: Option<[usize; 2]>,
}

#[derive(Debug, Clone, Serialize)]
pub struct GenerateReport {
    pub out_dir: PathBuf,
    pub suite_file: PathBuf,
    pub seed: u64,
    pub houses: usize,
    pub episodes: Vec<GeneratedEpisode>,
}

impl GenerateReport {
    pub fn count(&self, kind: &str) -> usize {
        self.episodes.iter().filter(|e| e.task_kind == kind).count()
    }
}

#[derive(Debug, Serialize)]
struct SuiteFileOut<'a> {
    name: String,
    generator: &'static str,
    seed: u64,
    houses: usize,
    #[serde(skip_serializing_if = "Storeys::is_one")]
    storeys: usize,
    episodes: &'a [GeneratedEpisode],
}

pub(super) fn family_prefix(family: &str) -> &str {
    if family == "objectnav" {
        "objnav"
    } else {
        family
    }
}

fn episode_id(seed: u64, house: usize, ep: &Episode) -> String {
    let prefix = family_prefix(ep.family);
    if ep.kind == "objectnav" {
        format!("gen-s{seed}-h{house:03}-{prefix}-{}", ep.slug)
    } else {
        format!("gen-s{seed}-h{house:03}-{prefix}")
    }
}

/// How a generated suite is dressed: the same houses and episodes for every choice, so a
/// furnished suite compares episode for episode with the box suite of the same seed.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct GenerateOptions {
    pub furniture: Furniture,
    pub detector: DetectorKind,
    pub storeys: Storeys,
}

/// How many storeys the generated houses have.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Storeys {
    /// Today's one-storey houses.
    #[default]
    One,
    /// Two storeys joined by a staircase (engine/bench/storeys.rs).
    Two,
}

impl Storeys {
    /// `--storeys N`: 1 or 2.
    pub fn from_count(n: usize) -> Result<Self> {
        match n {
            1 => Ok(Storeys::One),
            2 => Ok(Storeys::Two),
            _ => Err(BenchError::Invalid(format!(
                "generate: --storeys must be 1 or 2, got {n}"
            ))),
        }
    }

    pub fn count(self) -> usize {
        match self {
            Storeys::One => 1,
            Storeys::Two => 2,
        }
    }

    fn is_one(n: &usize) -> bool {
        *n == 1
    }
}

fn scenario(
    id: &str,
    house_idx: usize,
    house: &House,
    ep: &Episode,
    max_steps: u32,
    options: GenerateOptions,
) -> GenScenario {
    let world = house.to_world(options.furniture == Furniture::Library);
    GenScenario {
        name: id.to_string(),
        description: format!(
            "Generated house {house_idx} ({} rooms). {}",
            house.rooms.len(),
            ep.description
        ),
        world,
        agent: GenAgent {
            start: GenStart {
                at: ep.start.map(r2),
                yaw: ep.start_yaw_deg,
                z: 0.0,
            },
        },
        task: GenTask {
            kind: ep.kind.to_string(),
            target: ep.target.clone(),
            aliases: ep.aliases.clone(),
            instruction: ep.instruction.clone(),
            goal: ep.goal,
            goal_z: None,
            reference_path: ep.reference_path.clone(),
        },
        limits: GenLimits { max_steps },
        perception: (options.detector != DetectorKind::SensorModel).then(|| GenPerception {
            detector: options.detector.as_str(),
        }),
        config: None,
    }
}

pub(super) fn write_atomic(path: &Path, text: &str) -> Result<()> {
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, text).map_err(io("write", &tmp))?;
    std::fs::rename(&tmp, path).map_err(io("rename", path))
}

/// Generate `houses` houses with four episodes each (ObjectNav, open-vocabulary ObjectNav,
/// R2R-like, RxR-like) into `out`.
pub fn generate(seed: u64, houses: usize, out: &Path) -> Result<GenerateReport> {
    generate_with(seed, houses, out, GenerateOptions::default())
}

/// [`generate`], dressed as `options` says (furniture library, detector).
pub fn generate_with(
    seed: u64,
    houses: usize,
    out: &Path,
    options: GenerateOptions,
) -> Result<GenerateReport> {
    if houses == 0 {
        return Err(BenchError::Invalid(
            "generate: --houses must be at least 1".into(),
        ));
    }
    let config = HarnessConfig::default();
    let clearance = config.sim.agent_radius_m + CLEARANCE_MARGIN_M;
    let cell_m = config.map.cell_m;
    let max_steps = config.sim.max_steps;
    let objectnav_success_m = config.sim.success_distance_objectnav_m;
    std::fs::create_dir_all(out).map_err(io("create directory", out))?;
    let mut episodes = Vec::new();
    for h in 0..houses {
        if options.storeys == Storeys::Two {
            let made = storeyed_episodes(seed, h, out, options, &config)?;
            episodes.extend(made);
            continue;
        }
        let mut rng = SplitMix64::fork(seed, h as u64);
        let house = generate_house(&mut rng, clearance).ok_or_else(|| {
            BenchError::Generate(format!(
                "seed {seed} house {h}: no connected layout in 50 tries"
            ))
        })?;
        debug_assert!(all_rooms_connected(&house, clearance, cell_m));
        let grid = NavGrid::build(&house.floor_plan(), clearance, cell_m);
        let ctx = EpisodeContext {
            house: &house,
            grid: &grid,
            objectnav_success_m,
            min_geodesic_m: MIN_START_GOAL_GEODESIC_M,
            colour_words: options.furniture == Furniture::Primitives,
        };
        let made = [
            ctx.objectnav_v2(&mut SplitMix64::fork(seed ^ 0xA1, h as u64)),
            ctx.objectnav_open_vocabulary(&mut SplitMix64::fork(seed ^ 0xB2, h as u64)),
            ctx.r2r(&mut SplitMix64::fork(seed ^ 0xC3, h as u64)),
            ctx.rxr(&mut SplitMix64::fork(seed ^ 0xD4, h as u64)),
        ];
        for ep in made.into_iter().flatten() {
            let id = episode_id(seed, h, &ep);
            let file = format!("{id}.yaml");
            let doc = scenario(&id, h, &house, &ep, max_steps, options);
            let text = serde_yaml::to_string(&doc).map_err(|cause| BenchError::Yaml {
                path: out.join(&file),
                cause,
            })?;
            write_atomic(&out.join(&file), &text)?;
            episodes.push(GeneratedEpisode {
                id,
                file,
                family: ep.family.to_string(),
                task_kind: ep.kind.to_string(),
                geodesic_m: r2(ep.geodesic_m),
                lookalikes: ep.lookalikes_present.clone(),
                floors: None,
            });
        }
    }
    let suite_file = out.join(SUITE_FILE);
    let storeys = match options.storeys {
        Storeys::One => "",
        Storeys::Two => "-2f",
    };
    let suite = SuiteFileOut {
        name: match options.furniture {
            Furniture::Primitives => format!("gen-s{seed}{storeys}"),
            Furniture::Library => format!("gen-s{seed}{storeys}-furnished"),
        },
        generator: "harnessvln-generate-1",
        seed,
        houses,
        storeys: options.storeys.count(),
        episodes: &episodes,
    };
    let text = serde_yaml::to_string(&suite).map_err(|cause| BenchError::Yaml {
        path: suite_file.clone(),
        cause,
    })?;
    write_atomic(&suite_file, &text)?;
    Ok(GenerateReport {
        out_dir: out.to_path_buf(),
        suite_file,
        seed,
        houses,
        episodes,
    })
}
