use std::time::Instant;

use pyo3::prelude::*;
use pyo3::types::PyBytes;
use serde::{Deserialize, Serialize};
use serde_json::Value;

use super::world::PyTimers;
use super::{PyToolError, PyWorld, ensure_initialized, py_error};
use crate::state::Frame;

/// One detector hit, in pixels.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Detection {
    pub category: String,
    pub score: f64,
    #[serde(rename = "box")]
    pub bbox_px: [f64; 4],
    pub area_px: u64,
    /// A pixel on the object itself (from its mask), where depth is read for projection.
    #[serde(default)]
    pub anchor: Option<[f64; 2]>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DepthStats {
    pub median: f64,
    pub std: f64,
    pub valid: u32,
}

/// Handle on `python_tools/perception.py:Detector`.
pub struct PyDetector {
    detector: Py<PyAny>,
    module: Py<PyModule>,
}

impl PyDetector {
    pub fn new(world: &PyWorld, profile: &Value, seed: u64) -> Result<Self, PyToolError> {
        ensure_initialized()?;
        let labels = world.labels_object();
        Python::attach(|py| {
            let build = || -> PyResult<(Py<PyAny>, Py<PyModule>)> {
                let module = py.import("perception")?;
                let profile = py.import("json")?.call_method1("loads", (profile.to_string(),))?;
                let detector = module.getattr("Detector")?.call1((labels.bind(py), profile, seed))?;
                Ok((detector.unbind(), module.unbind()))
            };
            build().map(|(detector, module)| Self { detector, module }).map_err(|e| py_error(py, e))
        })
    }

    pub fn detect(
        &self,
        frame: &Frame,
        query: &str,
        inject: Option<&str>,
        timers: &mut PyTimers,
    ) -> Result<Vec<Detection>, PyToolError> {
        let started = Instant::now();
        let result = Python::attach(|py| {
            let run = || -> PyResult<Vec<Detection>> {
                let seg: Vec<u8> = frame.seg.iter().flat_map(|v| v.to_le_bytes()).collect();
                let depth: Vec<u8> = frame.depth_m.iter().flat_map(|v| v.to_le_bytes()).collect();
                let out = self.detector.bind(py).call_method1(
                    "detect",
                    (
                        PyBytes::new(py, &seg),
                        PyBytes::new(py, &frame.rgb),
                        PyBytes::new(py, &depth),
                        frame.width,
                        frame.height,
                        query,
                        inject,
                    ),
                )?;
                let text: String = py.import("json")?.call_method1("dumps", (out,))?.extract()?;
                serde_json::from_str(&text).map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))
            };
            run().map_err(|e| py_error(py, e))
        });
        timers.other += started.elapsed();
        result
    }

    pub fn depth_stats(
        &self,
        frame: &Frame,
        u: u32,
        v: u32,
        patch: u32,
        noise_m: f64,
        seed: u64,
        timers: &mut PyTimers,
    ) -> Result<DepthStats, PyToolError> {
        let started = Instant::now();
        let result = Python::attach(|py| {
            let run = || -> PyResult<DepthStats> {
                let depth: Vec<u8> = frame.depth_m.iter().flat_map(|v| v.to_le_bytes()).collect();
                let out = self.module.bind(py).getattr("depth_stats")?.call1((
                    PyBytes::new(py, &depth),
                    frame.width,
                    frame.height,
                    u,
                    v,
                    patch,
                    noise_m,
                    seed,
                ))?;
                Ok(DepthStats {
                    median: out.get_item("median")?.extract()?,
                    std: out.get_item("std")?.extract()?,
                    valid: out.get_item("valid")?.extract()?,
                })
            };
            run().map_err(|e| py_error(py, e))
        });
        timers.other += started.elapsed();
        result
    }
}
