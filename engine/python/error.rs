use pyo3::prelude::*;
use pyo3::types::PyTracebackMethods;

use crate::state::SensorError;

/// Convert a `PyErr` into a `SensorError`, formatting the traceback while we hold the GIL.
pub fn py_error(py: Python<'_>, err: PyErr) -> SensorError {
    let message = err.to_string();
    let traceback = match err.traceback(py) {
        Some(tb) => match tb.format() {
            Ok(text) => format!("{text}{message}"),
            Err(_) => message.clone(),
        },
        None => message.clone(),
    };
    SensorError { message, traceback }
}
