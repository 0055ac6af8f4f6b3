//! `harnessvln bench render --triangles`: what a scene mesh costs the renderer. The four-room house of
//! `python_tools/mesh_fixture.py` is tessellated to each triangle count and loaded as a mesh
//! world through the real world handle; the report gives the one-time conversion, the
//! (cached) load, and milliseconds per RGB-D + segmentation frame against the untessellated
//! house.

use std::path::PathBuf;
use std::time::Instant;

use pyo3::prelude::*;
use serde_json::{Value, json};

use crate::python::{PyWorld, ensure_initialized, py_error};
use crate::state::Action;
use crate::state::SensorError;

#[derive(Debug, thiserror::Error)]
pub enum RenderBenchError {
    #[error("render bench: {0}")]
    Python(#[from] SensorError),
    #[error("render bench: simulator settings: {0}")]
    Sim(#[from] serde_json::Error),
    #[error("render bench: create {path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub struct RenderRow {
    pub triangles: usize,
    /// First load: reading the file, cutting labels, writing bodies, slicing free space.
    pub convert_s: f64,
    /// A later episode on the same scene (the conversion cached).
    pub load_s: f64,
    pub ms_per_frame: f64,
}

/// Write the house with about `triangles` triangles (0: as built) to `path`; returns the
/// count and the scenario labels of its objects.
fn build_scene(path: &std::path::Path, triangles: usize) -> Result<(usize, Value), SensorError> {
    ensure_initialized()?;
    Python::attach(|py| {
        let run = || -> PyResult<(usize, Value)> {
            let fixture = py.import("mesh_fixture")?;
            let count: usize = fixture
                .getattr("build")?
                .call1((path.display().to_string(), triangles))?
                .extract()?;
            let labels = fixture.getattr("scenario_labels")?.call0()?;
            let text: String = py
                .import("json")?
                .call_method1("dumps", (labels,))?
                .extract()?;
            let labels: Value = serde_json::from_str(&text)
                .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
            Ok((count, labels))
        };
        run().map_err(|e| py_error(py, e))
    })
}

/// Point the converted-scene cache at `dir` so the first load really converts.
fn use_cache(dir: &std::path::Path) -> Result<(), SensorError> {
    Python::attach(|py| {
        py.import("os")
            .and_then(|os| os.getattr("environ"))
            .and_then(|env| env.set_item("HARNESSVLN_MESH_CACHE", dir.display().to_string()))
            .map_err(|e| py_error(py, e))
    })
}

fn open(file: &std::path::Path, labels: &Value) -> Result<(PyWorld, f64), RenderBenchError> {
    let started = Instant::now();
    let spec = json!({"rooms": [], "mesh": {"file": file.display().to_string(), "up": "y", "floor": 0.3, "labels": labels}});
    let sim = serde_json::to_value(crate::state::SimConfig::default())?;
    let (world, _truth) = PyWorld::open(&spec, &json!({"at": [3.0, 3.0], "yaw": 0.0}), &sim)?;
    Ok((world, started.elapsed().as_secs_f64()))
}

pub fn run_render_bench(
    sizes: &[usize],
    frames: usize,
) -> Result<Vec<RenderRow>, RenderBenchError> {
    let dir: PathBuf =
        std::env::temp_dir().join(format!("harnessvln-render-bench-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).map_err(|source| RenderBenchError::Io {
        path: dir.clone(),
        source,
    })?;
    ensure_initialized()?;
    use_cache(&dir.join("cache"))?;
    let mut rows = Vec::new();
    for &n in sizes {
        let file = dir.join(format!("house-{n}.glb"));
        let (triangles, labels) = build_scene(&file, n)?;
        let (first, convert_s) = open(&file, &labels)?;
        drop(first);
        let (mut world, load_s) = open(&file, &labels)?;
        // One warm-up frame, then a full turn of views (every heading sees other geometry).
        world.render()?;
        let started = Instant::now();
        for _ in 0..frames.max(1) {
            world.step(Action::TurnLeft)?;
            world.render()?;
        }
        let render_s = started.elapsed().as_secs_f64();
        rows.push(RenderRow {
            triangles,
            convert_s,
            load_s,
            ms_per_frame: 1000.0 * render_s / frames.max(1) as f64,
        });
    }
    let _ = std::fs::remove_dir_all(&dir);
    Ok(rows)
}
