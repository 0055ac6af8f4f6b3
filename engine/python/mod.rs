//! The pyo3 bridge: one embedded interpreter per process, pinned at build time.

mod assets;
mod error;
mod ground_truth;
mod perception;
mod profiles;
mod runtime;
mod sensors;
mod user_tool;
mod walkable;
mod world;

pub use assets::{AssetStatus, asset_status, check_starts, detector_provenance, texture_status};
pub use error::py_error;
pub use ground_truth::{GtOccupancy, PyGroundTruth};
pub use perception::PyDetector;
pub use profiles::{ProfileError, perception_profile};
pub use runtime::{
    PackageError, PythonInfo, ensure_initialized, interpreter_started, project_root, python_info,
    raise_injected_fault, venv_site_packages,
};
pub use sensors::PySensors;
pub use user_tool::{PyLoadError, PyUserTool, load_python_tool};
pub use world::{PyWorld, RendererStatus, probe_renderer};
