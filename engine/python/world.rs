use std::time::Instant;

use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};
use serde_json::Value;

use super::{PyGroundTruth, ensure_initialized, py_error};
use crate::state::{
    Action, DepthFrame, Frame, Pose2, Renderer, SensorError, SensorTimers, StepResult,
};

/// Which renderer draws the world's observation frames, and why (`sim.renderer`).
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct RendererStatus {
    pub requested: String,
    pub active: String,
    pub reason: String,
}

/// The agent's sensor handle on `python_tools/world.py:World`: motion, pose, frames and the
/// detector's labels. It has no ground-truth accessor, and neither has the Python object it
/// wraps; ground truth comes out of [`PyWorld::open`] as a separate [`PyGroundTruth`].
pub struct PyWorld {
    world: Py<PyAny>,
    pub timers: SensorTimers,
    renderer: RendererStatus,
    storeys: bool,
}

pub(super) fn json_to_py<'py>(py: Python<'py>, value: &Value) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?
        .call_method1("loads", (value.to_string(),))
}

pub(super) fn py_to_json(py: Python<'_>, obj: &Bound<'_, PyAny>) -> PyResult<Value> {
    let text: String = py
        .import("json")?
        .call_method1("dumps", (obj,))?
        .extract()?;
    serde_json::from_str(&text).map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))
}

impl PyWorld {
    /// Start the interpreter (once per process) and build the scene: the sensor handle for
    /// the agent and the ground truth for the evaluator. The time counts as Python time, not
    /// the harness's.
    pub fn open(
        spec: &Value,
        start: &Value,
        sim: &Value,
    ) -> Result<(Self, PyGroundTruth), SensorError> {
        let started = Instant::now();
        ensure_initialized()?;
        Python::attach(|py| {
            let build = || -> PyResult<(Py<PyAny>, Py<PyAny>, RendererStatus, bool)> {
                let module = py.import("world")?;
                let pair = module.getattr("open_world")?.call1((
                    json_to_py(py, spec)?,
                    json_to_py(py, start)?,
                    json_to_py(py, sim)?,
                ))?;
                let (world, truth): (Bound<'_, PyAny>, Bound<'_, PyAny>) = pair.extract()?;
                let status = py_to_json(py, &world.call_method0("renderer_status")?)?;
                let status = serde_json::from_value(status).map_err(|e| {
                    pyo3::exceptions::PyValueError::new_err(format!("renderer_status: {e}"))
                })?;
                let storeys: bool = world.call_method0("has_storeys")?.extract()?;
                Ok((world.unbind(), truth.unbind(), status, storeys))
            };
            build()
                .map(|(world, truth, renderer, storeys)| {
                    let sensors = Self {
                        world,
                        timers: SensorTimers {
                            other: started.elapsed(),
                            ..SensorTimers::default()
                        },
                        renderer,
                        storeys,
                    };
                    (sensors, PyGroundTruth::from_python(truth))
                })
                .map_err(|e| py_error(py, e))
        })
    }

    pub fn step(&mut self, action: Action) -> Result<StepResult, SensorError> {
        let started = Instant::now();
        let result = Python::attach(|py| {
            let run = || -> PyResult<StepResult> {
                let out = self
                    .world
                    .bind(py)
                    .call_method1("step", (action.as_str(),))?;
                let collided: bool = out.get_item("collided")?.extract()?;
                let pose: [f64; 3] = out.get_item("pose")?.extract()?;
                let contact_xy: Option<[f64; 2]> = match out.get_item("contact") {
                    Ok(c) if !c.is_none() => Some(c.extract()?),
                    _ => None,
                };
                // Worlds that predate storeys report no height: they are all at z = 0.
                let z_m: f64 = match out.get_item("z") {
                    Ok(z) if !z.is_none() => z.extract()?,
                    _ => 0.0,
                };
                let blocked_by: Option<String> = match out.get_item("blocked_by") {
                    Ok(b) if !b.is_none() => Some(b.extract()?),
                    _ => None,
                };
                if !z_m.is_finite() {
                    return Err(pyo3::exceptions::PyValueError::new_err(format!(
                        "world.step returned a height of {z_m}"
                    )));
                }
                Ok(StepResult {
                    collided,
                    pose: Pose2::new(pose[0], pose[1], pose[2]),
                    contact_xy: contact_xy.filter(|c| c.iter().all(|v| v.is_finite())),
                    z_m,
                    blocked_by,
                })
            };
            run().map_err(|e| py_error(py, e))
        });
        self.timers.other += started.elapsed();
        result
    }

    /// The feet height, from `height()` where the world has it (else 0: one storey).
    pub fn height(&mut self) -> Result<f64, SensorError> {
        Python::attach(|py| {
            let world = self.world.bind(py);
            let run = || -> PyResult<f64> {
                if !world.hasattr("height")? {
                    return Ok(0.0);
                }
                let z: f64 = world.call_method0("height")?.extract()?;
                if z.is_finite() {
                    Ok(z)
                } else {
                    Err(pyo3::exceptions::PyValueError::new_err(format!(
                        "world.height returned {z}"
                    )))
                }
            };
            run().map_err(|e| py_error(py, e))
        })
    }

    pub fn pose(&mut self) -> Result<Pose2, SensorError> {
        Python::attach(|py| {
            let p: PyResult<[f64; 3]> = self
                .world
                .bind(py)
                .call_method0("pose")
                .and_then(|p| p.extract());
            p.map(|p| Pose2::new(p[0], p[1], p[2]))
                .map_err(|e| py_error(py, e))
        })
    }

    /// An observation frame: RGB, depth and segmentation at the configured size.
    pub fn render(&mut self) -> Result<Frame, SensorError> {
        let started = Instant::now();
        let result = Python::attach(|py| {
            let run = || -> PyResult<Frame> {
                let out = self.world.bind(py).call_method0("render")?;
                let width: u32 = out.get_item("width")?.extract()?;
                let height: u32 = out.get_item("height")?.extract()?;
                let rgb = out
                    .get_item("rgb")?
                    .cast_into::<PyBytes>()?
                    .as_bytes()
                    .to_vec();
                let depth_bytes = out.get_item("depth")?.cast_into::<PyBytes>()?;
                let seg_bytes = out.get_item("seg")?.cast_into::<PyBytes>()?;
                let n = (width * height) as usize;
                if rgb.len() != n * 3
                    || depth_bytes.as_bytes().len() != n * 4
                    || seg_bytes.as_bytes().len() != n * 4
                {
                    return Err(pyo3::exceptions::PyValueError::new_err(format!(
                        "render returned buffers of the wrong size for {width}x{height}"
                    )));
                }
                let depth_m = depth_bytes
                    .as_bytes()
                    .chunks_exact(4)
                    .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                    .collect();
                let seg = seg_bytes
                    .as_bytes()
                    .chunks_exact(4)
                    .map(|b| i32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                    .collect();
                Ok(Frame {
                    width,
                    height,
                    rgb,
                    depth_m,
                    seg,
                })
            };
            run().map_err(|e| py_error(py, e))
        });
        self.timers.render += started.elapsed();
        if result.is_ok() {
            self.timers.frames.observation += 1;
        }
        result
    }

    /// A map depth frame: TinyRenderer depth only, the image reduced by `scale` (which must
    /// divide it).
    pub fn render_depth(&mut self, scale: u32) -> Result<DepthFrame, SensorError> {
        self.render_depth_with(scale, false)
    }

    /// The same depth frame drawn by the EGL client (for `harnessvln bench render`).
    pub fn render_depth_egl(&mut self, scale: u32) -> Result<DepthFrame, SensorError> {
        self.render_depth_with(scale, true)
    }

    fn render_depth_with(&mut self, scale: u32, egl: bool) -> Result<DepthFrame, SensorError> {
        let started = Instant::now();
        let result = Python::attach(|py| {
            let run = || -> PyResult<DepthFrame> {
                let out = self
                    .world
                    .bind(py)
                    .call_method1("render_depth", (scale, egl))?;
                let width: u32 = out.get_item("width")?.extract()?;
                let height: u32 = out.get_item("height")?.extract()?;
                let scale: u32 = out.get_item("scale")?.extract()?;
                let depth_bytes = out.get_item("depth")?.cast_into::<PyBytes>()?;
                if depth_bytes.as_bytes().len() != (width * height) as usize * 4 {
                    return Err(pyo3::exceptions::PyValueError::new_err(format!(
                        "render_depth returned a buffer of the wrong size for {width}x{height}"
                    )));
                }
                let depth_m = depth_bytes
                    .as_bytes()
                    .chunks_exact(4)
                    .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                    .collect();
                Ok(DepthFrame {
                    width,
                    height,
                    scale,
                    depth_m,
                })
            };
            run().map_err(|e| py_error(py, e))
        });
        self.timers.render += started.elapsed();
        if result.is_ok() {
            self.timers.frames.map_depth += 1;
        }
        result
    }

    /// What draws observation frames and why (`sim.renderer`, the EGL self-check).
    pub fn renderer_status(&self) -> &RendererStatus {
        &self.renderer
    }

    /// The body moves over more than one floor (`World.has_storeys`).
    pub fn has_storeys(&self) -> bool {
        self.storeys
    }

    /// Observation frames come from EGL (so they are not TinyRenderer's, which the map uses).
    pub fn observations_use_egl(&self) -> bool {
        self.renderer.active == "egl"
    }

    /// The detector's sensor model (body id -> category), handed to perception only.
    pub fn labels(&self) -> Result<Value, SensorError> {
        Python::attach(|py| {
            self.world
                .bind(py)
                .call_method0("labels")
                .and_then(|l| py_to_json(py, &l))
                .map_err(|e| py_error(py, e))
        })
    }

    pub(crate) fn labels_object(&self) -> Py<PyAny> {
        Python::attach(|py| {
            self.world
                .bind(py)
                .call_method0("labels")
                .map(|l| l.unbind())
                .unwrap_or_else(|_| PyDict::new(py).into_any().unbind())
        })
    }

    /// The Python world itself, for the sensor models (they read the camera pose of a frame
    /// from it; the script API never sees it).
    pub(crate) fn py_object(&self) -> Py<PyAny> {
        Python::attach(|py| self.world.clone_ref(py))
    }

    pub fn close(&mut self) {
        Python::attach(|py| {
            let _ = self.world.bind(py).call_method0("close");
        });
    }
}

/// Which renderer a world asking for `requested` gets here, and why: opens a one-room world
/// with one box (what `harnessvln doctor` reports).
pub fn probe_renderer(requested: Renderer) -> Result<RendererStatus, SensorError> {
    let world = serde_json::json!({
        "rooms": [{"name": "room", "type": "office", "min": [0, 0], "max": [4, 4]}],
        "objects": [{"category": "chair", "shape": "box", "size": [0.5, 0.5, 0.9], "at": [3.0, 2.0]}],
    });
    let start = serde_json::json!({"at": [1.0, 2.0], "yaw": 0});
    let sim = serde_json::json!({"renderer": requested.as_str()});
    let (world, _truth) = PyWorld::open(&world, &start, &sim)?;
    Ok(world.renderer_status().clone())
}

impl Drop for PyWorld {
    fn drop(&mut self) {
        self.close();
    }
}
