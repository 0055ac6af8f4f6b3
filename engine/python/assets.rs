//! What the set-up installed for real pixels (furniture library, detector weights, texture
//! transcoder): `python_tools/assets.py` says, per asset, whether it is ready and how to
//! install it, for `doctor` and the run record.

use pyo3::prelude::*;
use serde::Deserialize;
use serde_json::Value;

use super::error::py_error;
use super::runtime::ensure_initialized;
use crate::state::SensorError;

/// One installed (or missing) asset.
#[derive(Debug, Clone, Deserialize)]
pub struct AssetStatus {
    pub name: String,
    pub ready: bool,
    /// What is there (counts, versions) or what is missing.
    pub detail: String,
    /// The command that installs it when it is missing.
    #[serde(default)]
    pub fix: Option<String>,
}

fn call_json(function: &str, args: (String,)) -> Result<Value, SensorError> {
    ensure_initialized()?;
    Python::attach(|py| {
        let text: String = py
            .import("assets")
            .and_then(|m| m.call_method1(function, args))
            .and_then(|v| v.extract())
            .map_err(|e| py_error(py, e))?;
        serde_json::from_str(&text).map_err(|e| protocol(function, format!("not JSON: {e}")))
    })
}

fn protocol(function: &str, message: String) -> SensorError {
    SensorError {
        message: format!("assets.{function}: {message}"),
        traceback: String::new(),
    }
}

/// Every asset's status.
pub fn asset_status() -> Result<Vec<AssetStatus>, SensorError> {
    let value = call_json("status_json", (String::new(),))?;
    serde_json::from_value(value).map_err(|e| protocol("status_json", e.to_string()))
}

/// Provenance of the detector `kind` (`nanodet`: its package, licences and the weights'
/// sha256) for run.json; `{}` for the sensor model.
pub fn detector_provenance(kind: &str) -> Result<Value, SensorError> {
    call_json("detector_provenance_json", (kind.to_string(),))
}

/// How a scene file will render: `{textured, untextured_reason, textures, basis}` (from its
/// glTF JSON only).
pub fn texture_status(path: &std::path::Path) -> Result<Value, SensorError> {
    call_json("texture_status_json", (path.display().to_string(),))
}

/// Whether imported episodes' starts stand on a walkable floor of their scene
/// (`python_tools/mesh_floors.py` `check_starts_json`: the mesh world's own motion test).
/// `request` is `{scenes: [{file, up, starts: [{id, at, z}]}]}`.
pub fn check_starts(request: &Value) -> Result<Value, SensorError> {
    ensure_initialized()?;
    let function = "check_starts_json";
    Python::attach(|py| {
        let text: String = py
            .import("mesh_floors")
            .and_then(|m| m.call_method1(function, (request.to_string(),)))
            .and_then(|v| v.extract())
            .map_err(|e| py_error(py, e))?;
        serde_json::from_str(&text).map_err(|e| protocol(function, format!("not JSON: {e}")))
    })
}
