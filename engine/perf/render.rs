//! `harnessvln bench render`: frames per second of each renderer for each frame kind, side by
//! side in one process, on one scenario's world and the same views. The two worlds (forced
//! `tiny`, forced `egl`) take the same actions and are rendered in turn at every view, so load
//! from other processes falls on both alike. The first frame of each kind is a warm-up (EGL
//! compiles its shaders on it) and is not counted.

use std::fmt;
use std::path::Path;
use std::time::Instant;

use serde::Serialize;
use serde_json::Value;

use crate::python::PyWorld;
use crate::scenario::ScenarioError;
use crate::state::SensorError;
use crate::state::{Action, Renderer};

#[derive(Debug, thiserror::Error)]
pub enum RenderBenchError {
    #[error("{0}")]
    Scenario(#[from] ScenarioError),
    #[error("scenario world: {0}")]
    World(#[from] serde_json::Error),
    #[error("simulator settings: {0}")]
    Sim(serde_json::Error),
    #[error("the world failed: {}", .0.traceback)]
    Python(#[from] SensorError),
    #[error("views must be at least 2 (one is a warm-up), got {0}")]
    TooFewViews(usize),
}

/// One renderer drawing one frame kind.
#[derive(Debug, Clone, Serialize)]
pub struct RenderBenchRow {
    pub renderer: &'static str,
    pub kind: &'static str,
    pub width: u32,
    pub height: u32,
    pub ms_median: f64,
    pub fps: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct RenderBenchReport {
    pub scenario: String,
    /// Views timed per row (after the warm-up).
    pub views: usize,
    /// Seconds to open each world (EGL: plugin load, second scene, self-check).
    pub open_s: Vec<(&'static str, f64)>,
    pub egl: String,
    pub rows: Vec<RenderBenchRow>,
}

/// A generated val house (rooms, doors, furniture), relative to the project root.
pub const DEFAULT_SCENARIO: &str = "scenarios/suites/val/gen-s0-h003-objnav-sofa.yaml";

/// Map depth frames are the map's pixel stride (every 4th pixel in u and v).
pub const MAP_DEPTH_SCALE: u32 = crate::geometry::DEFAULT_PIXEL_STRIDE;

impl RenderBenchReport {
    fn ms(&self, renderer: &str, kind: &str) -> Option<f64> {
        self.rows
            .iter()
            .find(|r| r.renderer == renderer && r.kind == kind)
            .map(|r| r.ms_median)
    }

    /// Named ratios of median frame times (how many times faster the second is).
    pub fn ratios(&self) -> Vec<(String, f64)> {
        let mut out = Vec::new();
        let mut ratio = |label: &str, slow: Option<f64>, fast: Option<f64>| {
            if let (Some(s), Some(f)) = (slow, fast)
                && f > 0.0
            {
                out.push((label.to_string(), s / f));
            }
        };
        ratio(
            "observation frame, EGL vs TinyRenderer",
            self.ms("tiny", "observation"),
            self.ms("egl", "observation"),
        );
        ratio(
            "navigation step, map depth vs the full frame it replaced (TinyRenderer)",
            self.ms("tiny", "observation"),
            self.ms("tiny", "map depth"),
        );
        ratio(
            "map depth frame, TinyRenderer vs EGL",
            self.ms("egl", "map depth"),
            self.ms("tiny", "map depth"),
        );
        out
    }
}

impl fmt::Display for RenderBenchReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "scenario: {}; {} views per row",
            self.scenario, self.views
        )?;
        writeln!(f, "egl: {}", self.egl)?;
        for (renderer, s) in &self.open_s {
            writeln!(f, "open world ({renderer}): {s:.2} s")?;
        }
        writeln!(
            f,
            "{:<6} {:<12} {:>9} {:>10} {:>8}",
            "render", "frame kind", "size", "ms/frame", "fps"
        )?;
        for r in &self.rows {
            writeln!(
                f,
                "{:<6} {:<12} {:>9} {:>10.1} {:>8.1}",
                r.renderer,
                r.kind,
                format!("{}x{}", r.width, r.height),
                r.ms_median,
                r.fps
            )?;
        }
        for (label, x) in self.ratios() {
            writeln!(f, "{label}: {x:.2}x")?;
        }
        Ok(())
    }
}

fn median_ms(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    let n = xs.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        xs[n / 2]
    } else {
        (xs[n / 2 - 1] + xs[n / 2]) / 2.0
    }
}

/// Time both renderers on `views` views of the scenario's world (turning in place, a step
/// forward every fourth view when it is free).
pub fn run_render_bench(
    scenario_path: &Path,
    views: usize,
) -> Result<RenderBenchReport, RenderBenchError> {
    if views < 2 {
        return Err(RenderBenchError::TooFewViews(views));
    }
    let scenario = crate::scenario::load(scenario_path)?;
    // Start the interpreter first, so opening the first world times only the world.
    crate::python::ensure_initialized()?;
    let world_json = scenario.world_json()?;
    let start = scenario.start_json();
    // The world takes the simulator settings as JSON, one per renderer.
    let sim_json = |renderer: Renderer| {
        let mut sim = scenario.config.sim.clone();
        sim.renderer = renderer;
        serde_json::to_value(&sim).map_err(RenderBenchError::Sim)
    };
    let (tiny_sim, egl_sim) = (sim_json(Renderer::Tiny)?, sim_json(Renderer::Egl)?);
    let open = |sim: &Value| -> Result<(PyWorld, f64), SensorError> {
        let started = Instant::now();
        let (world, _truth) = PyWorld::open(&world_json, &start, sim)?;
        Ok((world, started.elapsed().as_secs_f64()))
    };
    let (mut tiny, tiny_open_s) = open(&tiny_sim)?;
    let mut open_s = vec![("tiny", tiny_open_s)];
    let (mut egl, egl_note) = match open(&egl_sim) {
        Ok((w, s)) => {
            open_s.push(("egl", s));
            let note = w.renderer_status().reason.clone();
            (Some(w), note)
        }
        Err(e) => (None, format!("unavailable: {}", e.message)),
    };
    let cfg = &scenario.config.sim;
    let (full_w, full_h) = (cfg.image_width, cfg.image_height);
    let mut times: [Vec<f64>; 4] = Default::default();
    let mut sizes = [(full_w, full_h); 4];
    let time = |f: &mut dyn FnMut() -> Result<(u32, u32), SensorError>| {
        let started = Instant::now();
        f().map(|size| (size, started.elapsed().as_secs_f64() * 1e3))
    };
    for view in 0..=views {
        let mut runs: Vec<(usize, (u32, u32), f64)> = Vec::new();
        let (size, ms) = time(&mut || tiny.render().map(|f| (f.width, f.height)))?;
        runs.push((0, size, ms));
        let (size, ms) = time(&mut || {
            tiny.render_depth(MAP_DEPTH_SCALE)
                .map(|f| (f.width, f.height))
        })?;
        runs.push((1, size, ms));
        if let Some(w) = egl.as_mut() {
            let (size, ms) = time(&mut || w.render().map(|f| (f.width, f.height)))?;
            runs.push((2, size, ms));
            let (size, ms) = time(&mut || {
                w.render_depth_egl(MAP_DEPTH_SCALE)
                    .map(|f| (f.width, f.height))
            })?;
            runs.push((3, size, ms));
        }
        if view > 0 {
            for (i, size, ms) in runs {
                sizes[i] = size;
                times[i].push(ms);
            }
        }
        let action = if view % 4 == 3 {
            Action::MoveForward
        } else {
            Action::TurnLeft
        };
        tiny.step(action)?;
        if let Some(w) = egl.as_mut() {
            w.step(action)?;
        }
    }
    let labels = [
        ("tiny", "observation"),
        ("tiny", "map depth"),
        ("egl", "observation"),
        ("egl", "map depth"),
    ];
    let rows = labels
        .iter()
        .zip(times)
        .zip(sizes)
        .filter(|((_, t), _)| !t.is_empty())
        .map(|(((renderer, kind), t), (width, height))| {
            let ms = median_ms(t);
            RenderBenchRow {
                renderer,
                kind,
                width,
                height,
                ms_median: ms,
                fps: 1e3 / ms,
            }
        })
        .collect();
    Ok(RenderBenchReport {
        scenario: scenario_path.display().to_string(),
        views,
        open_s,
        egl: egl_note,
        rows,
    })
}
