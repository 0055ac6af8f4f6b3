//! Frames per consumer and the two renderers, on real frames of a generated val house:
//! map depth frames are every fourth pixel of the full frame and build the same map; EGL
//! observation frames agree with TinyRenderer's (depth within 1 cm on >= 99 % of the pixels
//! with a return, segmentation equal on >= 99 %); the map is the same whichever renderer draws
//! observations (it always integrates TinyRenderer depth), and a map from EGL's own depth
//! would agree within one cell but for at most 0.5 % of the cells (silhouette pixels); a run
//! forced to `tiny` works and records what it rendered.

use harnessvln::geometry::{AgentMap, CellState, DEFAULT_PIXEL_STRIDE};
use harnessvln::python::PyWorld;
use harnessvln::state::{Action, Frame, HarnessConfig, Pose2, Renderer};
use serde_json::Value;

const HOUSE: &str = "scenarios/suites/val/gen-s0-h003-objnav-sofa.yaml";

struct House {
    world: Value,
    start: Value,
    cfg: HarnessConfig,
}

fn house() -> House {
    let path = crate::common::scenario_run::root().join(HOUSE);
    let scenario = harnessvln::scenario::load(&path).unwrap();
    House {
        world: scenario.world_json().unwrap(),
        start: scenario.start_json(),
        cfg: scenario.config.clone(),
    }
}

fn open(h: &House, renderer: Renderer) -> Result<PyWorld, harnessvln::state::SensorError> {
    let mut sim = h.cfg.sim.clone();
    sim.renderer = renderer;
    PyWorld::open(&h.world, &h.start, &serde_json::to_value(&sim).unwrap()).map(|(w, _)| w)
}

/// The views: a full turn in place (30-degree steps), then a few steps forward and a turn.
fn actions() -> Vec<Action> {
    let mut a = vec![Action::TurnLeft; 12];
    a.extend([Action::MoveForward, Action::MoveForward, Action::TurnRight]);
    a
}

fn empty_map(h: &House, at: Pose2) -> AgentMap {
    AgentMap::new(&h.cfg.map, &h.cfg.sim, at.xy()).unwrap()
}

/// Cells where the maps differ, and those whose state is not found within one cell in the
/// other map (both directions).
fn map_difference(a: &AgentMap, b: &AgentMap) -> (usize, usize) {
    assert_eq!(a.spec(), b.spec(), "both maps grew the same way");
    let spec = a.spec();
    let near = |m: &AgentMap, cell: [usize; 2], state: CellState| {
        (-1i64..=1).any(|dy| {
            (-1i64..=1).any(|dx| {
                let (x, y) = (cell[0] as i64 + dx, cell[1] as i64 + dy);
                x >= 0
                    && y >= 0
                    && (x as usize) < spec.width
                    && (y as usize) < spec.height
                    && m.state([x as usize, y as usize]) == state
            })
        })
    };
    let (mut differ, mut far) = (0, 0);
    for i in 0..spec.len() {
        let cell = spec.cell_at(i);
        let (sa, sb) = (a.state(cell), b.state(cell));
        if sa != sb {
            differ += 1;
            if !near(b, cell, sa) || !near(a, cell, sb) {
                far += 1;
            }
        }
    }
    (differ, far)
}

#[test]
fn map_depth_frames_are_every_fourth_pixel_and_build_the_same_map() {
    let h = house();
    let mut world = open(&h, Renderer::Tiny).unwrap();
    let start = world.pose().unwrap();
    let (mut full_map, mut depth_map) = (empty_map(&h, start), empty_map(&h, start));
    let s = DEFAULT_PIXEL_STRIDE as usize;
    let (mut samples, mut close) = (0usize, 0usize);
    for action in actions() {
        let pose = world.pose().unwrap();
        let full = world.render().unwrap();
        let depth = world.render_depth(DEFAULT_PIXEL_STRIDE).unwrap();
        assert_eq!(
            (
                depth.width * DEFAULT_PIXEL_STRIDE,
                depth.height * DEFAULT_PIXEL_STRIDE
            ),
            (full.width, full.height)
        );
        for j in 0..depth.height as usize {
            for i in 0..depth.width as usize {
                let a = full.depth_m[j * s * full.width as usize + i * s];
                let b = depth.depth_m[j * depth.width as usize + i];
                samples += 1;
                close += usize::from((a - b).abs() <= 1e-3);
            }
        }
        full_map.integrate(&full, pose).unwrap();
        depth_map.integrate_depth(&depth, pose).unwrap();
        world.step(action).unwrap();
    }
    let share = close as f64 / samples as f64;
    assert!(share >= 0.999, "only {share:.4} of the samples within 1 mm");
    let (differ, far) = map_difference(&full_map, &depth_map);
    eprintln!(
        "map depth vs full frames: {close} of {samples} samples within 1 mm; {differ} of {} explored cells differ",
        full_map.explored_cells()
    );
    assert!(full_map.explored_cells() > 2000, "the views saw the house");
    assert_eq!(far, 0, "{differ} cells differ, {far} by more than one cell");
    assert!(
        differ * 1000 <= full_map.explored_cells(),
        "{differ} of {} cells differ",
        full_map.explored_cells()
    );
    assert_eq!(world.timers.frames.observation, 15);
    assert_eq!(world.timers.frames.map_depth, 15);
}

fn agreement(tiny: &Frame, egl: &Frame, depth_max_m: f32) -> (f64, f64) {
    let (mut valid, mut depth_ok) = (0usize, 0usize);
    for (a, b) in tiny.depth_m.iter().zip(&egl.depth_m) {
        if *a < depth_max_m - 1e-3 {
            valid += 1;
            depth_ok += usize::from((a - b).abs() <= 0.01);
        }
    }
    let seg_ok = tiny
        .seg
        .iter()
        .zip(&egl.seg)
        .filter(|(a, b)| a == b)
        .count();
    (
        depth_ok as f64 / valid.max(1) as f64,
        seg_ok as f64 / tiny.seg.len() as f64,
    )
}

#[test]
fn egl_observation_frames_agree_with_tinyrenderer() {
    let h = house();
    let mut egl = match open(&h, Renderer::Egl) {
        Ok(w) => w,
        Err(e) => {
            // A machine without libEGL/Mesa: `auto` uses TinyRenderer there (see below).
            eprintln!("skipped: EGL cannot run here: {}", e.message);
            return;
        }
    };
    assert_eq!(egl.renderer_status().active, "egl");
    let mut tiny = open(&h, Renderer::Tiny).unwrap();
    let start = tiny.pose().unwrap();
    let mut maps: [AgentMap; 4] = std::array::from_fn(|_| empty_map(&h, start));
    let depth_max = h.cfg.sim.depth_max_m as f32;
    for action in actions() {
        let pose = tiny.pose().unwrap();
        assert_eq!(pose, egl.pose().unwrap());
        let (a, b) = (tiny.render().unwrap(), egl.render().unwrap());
        let (depth_ok, seg_ok) = agreement(&a, &b, depth_max);
        assert!(
            depth_ok >= 0.99 && seg_ok >= 0.99,
            "at {pose:?}: depth within 1 cm on {depth_ok:.4}, segmentation equal on {seg_ok:.4}"
        );
        assert!(
            b.seg.iter().any(|&id| id >= 0),
            "EGL segmentation is not all background"
        );
        // What the harness integrates under either renderer: TinyRenderer map depth.
        maps[0]
            .integrate_depth(&tiny.render_depth(DEFAULT_PIXEL_STRIDE).unwrap(), pose)
            .unwrap();
        maps[1]
            .integrate_depth(&egl.render_depth(DEFAULT_PIXEL_STRIDE).unwrap(), pose)
            .unwrap();
        // What it would integrate if the map took the observation frames' own depth.
        maps[2].integrate(&a, pose).unwrap();
        maps[3].integrate(&b, pose).unwrap();
        tiny.step(action).unwrap();
        egl.step(action).unwrap();
    }
    assert_eq!(
        maps[0].cells(),
        maps[1].cells(),
        "the renderer that draws observations must not change the map"
    );
    let (differ, far) = map_difference(&maps[2], &maps[3]);
    let explored = maps[2].explored_cells();
    eprintln!(
        "maps from TinyRenderer and EGL full-frame depth: {differ} of {explored} explored cells differ, {far} by more than one cell"
    );
    assert!(
        far * 200 <= explored,
        "{differ} of {explored} cells differ, {far} by more than one cell"
    );
}

#[test]
fn a_run_forced_to_tiny_renders_with_tiny_and_counts_its_frames() {
    let run = crate::common::scenario_run::run_scenario(
        "smoke/objectnav-next-room.yaml",
        &["--renderer", "tiny"],
    );
    let run_json: Value =
        serde_json::from_str(&std::fs::read_to_string(run.dir.join("run.json")).unwrap()).unwrap();
    assert_eq!(run_json["renderer"]["requested"], "tiny", "{run_json}");
    assert_eq!(run_json["renderer"]["active"], "tiny", "{run_json}");
    let timing = &run.metrics["timing"];
    assert_eq!(timing["renderer"], "tiny", "{timing}");
    // Every observation frame is saved to the run folder; map depth frames never are.
    let saved = std::fs::read_dir(run.dir.join("frames")).unwrap().count() as u64;
    assert_eq!(
        timing["frames"]["observation"].as_u64(),
        Some(saved),
        "{timing}"
    );
    assert!(
        timing["frames"]["map_depth"].as_u64().unwrap() > 0,
        "{timing}"
    );
    assert!(!run.stderr.contains("notice"), "{}", run.stderr);
}

#[test]
fn an_unknown_renderer_is_refused_with_the_choices() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_harnessvln"))
        .args([
            "run",
            "scenarios/smoke/objectnav-next-room.yaml",
            "--renderer",
            "gpu",
        ])
        .current_dir(crate::common::scenario_run::root())
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("expected auto, tiny or egl, got `gpu`"),
        "{err}"
    );
}

#[test]
fn bench_render_prints_each_renderer_and_frame_kind_with_ratios_and_the_mesh_table() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_harnessvln"))
        .args(["bench", "render", "--frames", "2", "--triangles", "0"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let row = |renderer: &str, kind: &str, size: &str| {
        text.lines()
            .any(|l| l.starts_with(renderer) && l.contains(kind) && l.contains(size))
    };
    assert!(row("tiny", "observation", "640x480"), "{text}");
    // The scene-mesh table follows, one row per asked size.
    assert!(
        text.lines()
            .any(|l| l.trim_start().starts_with("triangles") && l.contains("ms/frame")),
        "{text}"
    );
    assert!(row("tiny", "map depth", "160x120"), "{text}");
    assert!(
        text.contains("navigation step, map depth vs the full frame it replaced"),
        "{text}"
    );
    if text.contains("egl: unavailable") {
        assert!(!row("egl", "observation", "640x480"), "{text}");
    } else {
        assert!(row("egl", "observation", "640x480"), "{text}");
        assert!(
            text.contains("observation frame, EGL vs TinyRenderer"),
            "{text}"
        );
    }
}
