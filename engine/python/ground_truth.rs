//! The evaluator's handle on a world's ground truth (`python_tools/world.py:GroundTruth`).
//! Only `PyWorld::open` makes one, next to the agent's sensor handle; the episode runner
//! gives it to the oracle and nothing else.

use pyo3::prelude::*;
use pyo3::types::PyBytes;
use serde_json::Value;

use super::py_error;
use super::walkable::{WalkableBytes, parse_walkable};
use super::world::py_to_json;
use crate::geometry::SpanField;
use crate::state::SensorError;

/// Ground-truth occupancy from the world (evaluation only).
#[derive(Debug, Clone)]
pub struct GtOccupancy {
    pub width: usize,
    pub height: usize,
    pub origin_xy: [f64; 2],
    pub cell_m: f64,
    pub occupied: Vec<bool>,
}

/// Object list and true occupancy of one world. A distinct type from `PyWorld`, so the
/// harness, which holds only a `PyWorld`, cannot ask for ground truth.
pub struct PyGroundTruth {
    truth: Py<PyAny>,
}

impl PyGroundTruth {
    pub(super) fn from_python(truth: Py<PyAny>) -> Self {
        Self { truth }
    }

    /// The object list: id, category, footprint centre and half extents.
    pub fn gt_objects(&self) -> Result<Value, SensorError> {
        Python::attach(|py| {
            self.truth
                .bind(py)
                .call_method0("gt_objects")
                .and_then(|l| py_to_json(py, &l))
                .map_err(|e| py_error(py, e))
        })
    }

    /// Top-down occupancy of everything that blocks the agent.
    pub fn gt_occupancy(&self, cell_m: f64) -> Result<GtOccupancy, SensorError> {
        Python::attach(|py| {
            let run = || -> PyResult<GtOccupancy> {
                let out = self
                    .truth
                    .bind(py)
                    .call_method1("gt_occupancy", (cell_m,))?;
                let width: usize = out.get_item("width")?.extract()?;
                let height: usize = out.get_item("height")?.extract()?;
                let origin: [f64; 2] = out.get_item("origin")?.extract()?;
                let cell: f64 = out.get_item("cell_m")?.extract()?;
                let data = out.get_item("data")?.cast_into::<PyBytes>()?;
                if data.as_bytes().len() != width * height {
                    return Err(pyo3::exceptions::PyValueError::new_err(
                        "gt_occupancy size mismatch",
                    ));
                }
                Ok(GtOccupancy {
                    width,
                    height,
                    origin_xy: origin,
                    cell_m: cell,
                    occupied: data.as_bytes().iter().map(|&b| b != 0).collect(),
                })
            };
            run().map_err(|e| py_error(py, e))
        })
    }

    /// The world has more than one floor (a house with storeys, a scan whose walkable
    /// surfaces show several): the oracle measures over its walkable field.
    pub fn has_storeys(&self) -> Result<bool, SensorError> {
        Python::attach(|py| {
            let run =
                || -> PyResult<bool> { self.truth.bind(py).call_method0("has_storeys")?.extract() };
            run().map_err(|e| py_error(py, e))
        })
    }

    /// The standable surfaces as a layered height field (multi-storey worlds).
    pub fn gt_walkable(&self, cell_m: f64) -> Result<SpanField, SensorError> {
        Python::attach(|py| {
            let run = || -> PyResult<SpanField> {
                let out = self.truth.bind(py).call_method1("gt_walkable", (cell_m,))?;
                let mut layers = Vec::new();
                for layer in out.get_item("layers")?.try_iter()? {
                    let layer = layer?;
                    let height = layer.get_item("height")?.cast_into::<PyBytes>()?;
                    let grade = layer.get_item("grade")?.cast_into::<PyBytes>()?;
                    layers.push((height, grade));
                }
                let raw = WalkableBytes {
                    width: out.get_item("width")?.extract()?,
                    height: out.get_item("height")?.extract()?,
                    origin: out.get_item("origin")?.extract()?,
                    cell_m: out.get_item("cell_m")?.extract()?,
                    layers: layers
                        .iter()
                        .map(|(h, g)| (h.as_bytes(), g.as_bytes()))
                        .collect(),
                };
                parse_walkable(&raw).map_err(pyo3::exceptions::PyValueError::new_err)
            };
            run().map_err(|e| py_error(py, e))
        })
    }
}
