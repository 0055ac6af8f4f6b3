//! `generate --storeys 2`: one two-storey house and its four episodes (ObjectNav,
//! open-vocabulary ObjectNav, R2R-like, RxR-like) per house index, written as scenario files.
//! Alternate houses swap which families cross floors, so about half of every family does;
//! starts are on either storey (`agent.start.z`), instruction goals carry `task.goal_z`.

use std::path::Path;

use super::episodes::Episode;
use super::error::{BenchError, Result};
use super::gen_spec::{
    GenAgent, GenConfig, GenLimits, GenMapConfig, GenPerception, GenScenario, GenStart, GenTask, r2,
};
use super::generator::{
    GenerateOptions, GeneratedEpisode, MIN_START_GOAL_GEODESIC_M, family_prefix, write_atomic,
};
use super::grid::NavGrid;
use super::rng::SplitMix64;
use super::storey_episodes::FloorsContext;
use super::storey_routes::floor_name;
use super::storeys::{StoreyedHouse, generate_storeyed_house};
use crate::scenario::{DetectorKind, Furniture};
use crate::state::HarnessConfig;

/// Agent radius plus this margin is the clearance of starts and paths (as for one storey).
const CLEARANCE_MARGIN_M: f64 = 0.05;
/// Keeps the two-storey houses' random streams apart from the one-storey houses'.
const STOREYS_STREAM: u64 = 0x2F;

fn episode_id(seed: u64, house: usize, ep: &Episode) -> String {
    let prefix = family_prefix(ep.family);
    if ep.kind == "objectnav" {
        format!("gen-s{seed}-2f-h{house:03}-{prefix}-{}", ep.slug)
    } else {
        format!("gen-s{seed}-2f-h{house:03}-{prefix}")
    }
}

/// The four episodes of house `h`; family `i` crosses floors when `i + h` is even.
pub fn house_episodes(ctx: &FloorsContext, seed: u64, h: usize) -> Vec<Episode> {
    let rng = |salt: u64| SplitMix64::fork(seed ^ salt, h as u64);
    let cross = |i: usize| (i + h).is_multiple_of(2);
    let objectnav = |mut r: SplitMix64, ovon: bool, cross: bool| {
        let mut once = |c: bool| {
            if ovon {
                ctx.objectnav_open_vocabulary(&mut r, c)
            } else {
                ctx.objectnav_v2(&mut r, c)
            }
        };
        once(cross).or_else(|| once(!cross))
    };
    let route = |mut r: SplitMix64, rxr: bool, cross: bool| {
        let first = r.index(2);
        let mut attempt = |a: usize, c: bool| -> Option<Episode> {
            match (c, rxr) {
                (true, false) => ctx.r2r_cross(&mut r, a),
                (true, true) => ctx.rxr_cross(&mut r, a),
                (false, false) => ctx.floors[a].r2r(&mut r),
                (false, true) => ctx.floors[a].rxr(&mut r),
            }
            .map(|mut e| {
                if !c {
                    e.floors = [a, a];
                }
                e
            })
        };
        attempt(first, cross)
            .or_else(|| attempt(1 - first, cross))
            .or_else(|| attempt(first, !cross))
    };
    [
        objectnav(rng(0xA1), false, cross(0)),
        objectnav(rng(0xB2), true, cross(1)),
        route(rng(0xC3), false, cross(2)),
        route(rng(0xD4), true, cross(3)),
    ]
    .into_iter()
    .flatten()
    .collect()
}

fn scenario(
    id: &str,
    house_idx: usize,
    house: &StoreyedHouse,
    ep: &Episode,
    max_steps: u32,
    options: GenerateOptions,
) -> GenScenario {
    let [from, to] = ep.floors;
    let hall = &house.floors[0].rooms[house.stair_rooms[0]].name;
    let floors = if from == to {
        format!("Same floor: {}", floor_name(from))
    } else {
        format!(
            "Crosses floors: from {} to {}",
            floor_name(from),
            floor_name(to)
        )
    };
    GenScenario {
        name: id.to_string(),
        description: format!(
            "Generated two-storey house {house_idx} ({} rooms on floor 0, {} on floor 1; a {} stair of {} steps of {:.3} m in the {hall}). {floors}. {}",
            house.floors[0].rooms.len(),
            house.floors[1].rooms.len(),
            house.stair_words(),
            house.stair.spec.steps,
            house.stair.step_rise_m(),
            ep.description
        ),
        world: house.to_world(options.furniture == Furniture::Library),
        agent: GenAgent {
            start: GenStart {
                at: ep.start.map(r2),
                yaw: ep.start_yaw_deg,
                z: r2(house.z(from)),
            },
        },
        task: GenTask {
            kind: ep.kind.to_string(),
            target: ep.target.clone(),
            aliases: ep.aliases.clone(),
            instruction: ep.instruction.clone(),
            goal: ep.goal,
            goal_z: ep.goal.map(|_| r2(house.z(to))),
            reference_path: ep.reference_path.clone(),
        },
        limits: GenLimits { max_steps },
        perception: (options.detector != DetectorKind::SensorModel).then(|| GenPerception {
            detector: options.detector.as_str(),
        }),
        config: Some(GenConfig {
            map: GenMapConfig { climb_steps: true },
        }),
    }
}

/// House `h` of a two-storey suite: generated, its episodes written into `out`.
pub fn storeyed_episodes(
    seed: u64,
    h: usize,
    out: &Path,
    options: GenerateOptions,
    config: &HarnessConfig,
) -> Result<Vec<GeneratedEpisode>> {
    let clearance = config.sim.agent_radius_m + CLEARANCE_MARGIN_M;
    let cell_m = config.map.cell_m;
    let mut rng = SplitMix64::fork(seed ^ STOREYS_STREAM, h as u64);
    let house = generate_storeyed_house(&mut rng, clearance).ok_or_else(|| {
        BenchError::Generate(format!(
            "seed {seed} house {h}: no connected two-storey layout in 50 tries"
        ))
    })?;
    let grids = [0, 1].map(|k| NavGrid::build(&house.floor_plan(k), clearance, cell_m));
    let ctx = FloorsContext::new(
        &house,
        &grids,
        config.sim.success_distance_objectnav_m,
        MIN_START_GOAL_GEODESIC_M,
        options.furniture == Furniture::Primitives,
    )
    .ok_or_else(|| {
        BenchError::Generate(format!(
            "seed {seed} house {h}: the stair's foot or top is not on free floor"
        ))
    })?;
    let mut made = Vec::new();
    for ep in house_episodes(&ctx, seed, h) {
        let id = episode_id(seed, h, &ep);
        let file = format!("{id}.yaml");
        let doc = scenario(&id, h, &house, &ep, config.sim.max_steps, options);
        let text = serde_yaml::to_string(&doc).map_err(|cause| BenchError::Yaml {
            path: out.join(&file),
            cause,
        })?;
        write_atomic(&out.join(&file), &text)?;
        made.push(GeneratedEpisode {
            id,
            file,
            family: ep.family.to_string(),
            task_kind: ep.kind.to_string(),
            geodesic_m: r2(ep.geodesic_m),
            lookalikes: ep.lookalikes_present.clone(),
            floors: Some(ep.floors),
        });
    }
    Ok(made)
}
