use std::time::Instant;

use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};
use serde_json::Value;

use super::{PyWorld, ensure_initialized, py_error};
use crate::state::{DepthQuery, DepthStats, Detection, Frame, SensorError, SensorTimers, Verdict};

/// Handle on `python_tools/perception.py:Detector` (detector, verifier and depth sensor of
/// one episode).
pub struct PyDetector {
    detector: Py<PyAny>,
}

fn le_bytes<T: Copy, const N: usize>(values: &[T], to: impl Fn(T) -> [u8; N]) -> Vec<u8> {
    values.iter().flat_map(|v| to(*v)).collect()
}

fn to_json(py: Python<'_>, obj: &Bound<'_, PyAny>) -> PyResult<String> {
    py.import("json")?.call_method1("dumps", (obj,))?.extract()
}

fn from_json<T: serde::de::DeserializeOwned>(text: &str) -> PyResult<T> {
    serde_json::from_str(text).map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))
}

impl PyDetector {
    /// `profile` is the `perception:` parameter set (`episode::perception_json`); the sensors
    /// place each frame in the world by the camera pose `world` remembers for it.
    pub fn new(world: &PyWorld, profile: &Value, seed: u64) -> Result<Self, SensorError> {
        ensure_initialized()?;
        let labels = world.labels_object();
        let world_obj = world.py_object();
        Python::attach(|py| {
            let build = || -> PyResult<Py<PyAny>> {
                let module = py.import("perception")?;
                let profile = py
                    .import("json")?
                    .call_method1("loads", (profile.to_string(),))?;
                let kwargs = PyDict::new(py);
                kwargs.set_item("world", world_obj.bind(py))?;
                let detector = module
                    .getattr("Detector")?
                    .call((labels.bind(py), profile, seed), Some(&kwargs))?;
                Ok(detector.unbind())
            };
            build()
                .map(|detector| Self { detector })
                .map_err(|e| py_error(py, e))
        })
    }

    /// The parameters the Python sensors resolved from the profile (to check that both
    /// sides read the same table).
    pub fn params(&self) -> Result<Value, SensorError> {
        Python::attach(|py| {
            let run = || -> PyResult<Value> {
                let params = self.detector.bind(py).getattr("params")?;
                from_json(&to_json(py, &params)?)
            };
            run().map_err(|e| py_error(py, e))
        })
    }

    pub fn detect(
        &self,
        frame: &Frame,
        query: &str,
        inject: Option<&str>,
        timers: &mut SensorTimers,
    ) -> Result<Vec<Detection>, SensorError> {
        let started = Instant::now();
        let result = Python::attach(|py| {
            let run = || -> PyResult<Vec<Detection>> {
                let out = self.detector.bind(py).call_method1(
                    "detect",
                    (
                        PyBytes::new(py, &le_bytes(&frame.seg, i32::to_le_bytes)),
                        PyBytes::new(py, &frame.rgb),
                        PyBytes::new(py, &le_bytes(&frame.depth_m, f32::to_le_bytes)),
                        frame.width,
                        frame.height,
                        query,
                        inject,
                    ),
                )?;
                from_json(&to_json(py, &out)?)
            };
            run().map_err(|e| py_error(py, e))
        });
        timers.other += started.elapsed();
        result
    }

    /// Ask the verifier whether `box_px` (`[x1, y1, x2, y2]` pixels) on `frame` shows `query`.
    pub fn verify(
        &self,
        frame: &Frame,
        box_px: [f64; 4],
        query: &str,
        timers: &mut SensorTimers,
    ) -> Result<Verdict, SensorError> {
        let started = Instant::now();
        let result = Python::attach(|py| {
            let run = || -> PyResult<Verdict> {
                let out = self.detector.bind(py).call_method1(
                    "verify",
                    (
                        PyBytes::new(py, &le_bytes(&frame.seg, i32::to_le_bytes)),
                        PyBytes::new(py, &frame.rgb),
                        PyBytes::new(py, &le_bytes(&frame.depth_m, f32::to_le_bytes)),
                        frame.width,
                        frame.height,
                        box_px.to_vec(),
                        query,
                    ),
                )?;
                from_json(&to_json(py, &out)?)
            };
            run().map_err(|e| py_error(py, e))
        });
        timers.other += started.elapsed();
        result
    }

    /// Median, std and valid count of the depth patch, as the profile's depth sensor reads it.
    pub fn depth_stats(
        &self,
        frame: &Frame,
        q: DepthQuery,
        timers: &mut SensorTimers,
    ) -> Result<DepthStats, SensorError> {
        let DepthQuery {
            pixel: [u, v],
            patch,
            noise_m,
            seed,
        } = q;
        let started = Instant::now();
        let result = Python::attach(|py| {
            let run = || -> PyResult<DepthStats> {
                let out = self.detector.bind(py).call_method1(
                    "depth_stats",
                    (
                        PyBytes::new(py, &le_bytes(&frame.depth_m, f32::to_le_bytes)),
                        frame.width,
                        frame.height,
                        u,
                        v,
                        patch,
                        noise_m,
                        seed,
                    ),
                )?;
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
