use pyo3::prelude::*;
use pyo3::types::PyTracebackMethods;

/// A Python exception carried into Rust with its formatted traceback, so a tool can
/// report `failed` feedback instead of panicking.
#[derive(Debug, Clone, thiserror::Error)]
#[error("python error: {message}")]
pub struct PyToolError {
    pub message: String,
    pub traceback: String,
}

/// Convert a `PyErr` into a `PyToolError`, formatting the traceback while we hold the GIL.
pub fn py_error(py: Python<'_>, err: PyErr) -> PyToolError {
    let message = err.to_string();
    let traceback = match err.traceback(py) {
        Some(tb) => match tb.format() {
            Ok(text) => format!("{text}{message}"),
            Err(_) => message.clone(),
        },
        None => message.clone(),
    };
    PyToolError { message, traceback }
}
