//! Python exceptions inside a tool: failed feedback with the traceback, recorded in
//! reflection memory — never an error of the episode.

use crate::harness::Harness;
use crate::memory::FailureKind;
use crate::state::SensorError;
use crate::tool_api::Feedback;

/// A Python exception as `failed` feedback with its traceback, recorded in reflection.
pub fn python_failure(h: &mut Harness, tool: &str, e: &SensorError) -> Feedback {
    let fb = Feedback::failed(tool, "python_exception", e.message.clone())
        .with("traceback", e.traceback.clone());
    h.record_failure(
        FailureKind::ToolFailed,
        fb.to_json(),
        None,
        &format!("{tool}: {}", e.message),
    );
    fb
}

/// Injected fault: really raise inside the embedded interpreter, so the traceback is real.
pub fn python_fault(h: &mut Harness, tool: &str) -> Feedback {
    match h.raise_sensor_fault(tool) {
        Err(e) => python_failure(h, tool, &e),
        Ok(()) => Feedback::failed(tool, "python_exception", "fault hook did not raise"),
    }
}
