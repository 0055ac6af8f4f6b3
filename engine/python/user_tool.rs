//! A user tool written in Python: one file with `SPEC = {...}` and `def run(args, context)`.
//! The module is imported from its path (not from sys.path), so two tools in different
//! folders may share a file name. Each call runs under the SPEC's time limit
//! (python_tools/tool_watchdog.py) and its result is size-checked before it is converted.

use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};
use serde_json::Value;

use super::{ensure_initialized, py_error};
use crate::state::SensorError;
use crate::tool_api::{
    FrameNeeds, ToolContext, ToolExecutor, ToolRunError, ToolSpec, UserSpecError,
    check_result_size, parse_user_spec, timeout_error,
};

/// Why a Python tool file did not load; the caller names the file.
#[derive(Debug, thiserror::Error)]
pub enum PyLoadError {
    #[error("embedded Python failed to start: {0}")]
    Start(SensorError),
    /// The import's traceback, without importlib's own frames.
    #[error("cannot import: {0}")]
    Import(String),
    #[error("no `SPEC` dict (name, description, parameters)")]
    NoSpec,
    /// What `json.dumps(SPEC)` raised.
    #[error("SPEC is not JSON-like: {0}")]
    SpecNotJsonLike(PyErr),
    #[error("SPEC is not JSON: {0}")]
    SpecNotJson(serde_json::Error),
    #[error("SPEC: {0}")]
    Spec(UserSpecError),
    #[error("no `run(args, context)` function")]
    NoRun,
    #[error("`run` is not a function")]
    RunNotCallable,
    /// What binding two arguments to `run`'s signature raised.
    #[error("`run` must take (args, context): {0}")]
    RunSignature(PyErr),
}

/// A loaded Python tool: its module's `run`, the frame arrays its spec asked for and the
/// time one call may take.
pub struct PyUserTool {
    run: Py<PyAny>,
    needs: FrameNeeds,
    timeout: Duration,
}

/// The helper module that enforces `timeout_s` (on sys.path from python_tools/).
const WATCHDOG_MODULE: &str = "tool_watchdog";

/// Where a watched call failed: in the tool's own code, or turning its result into JSON.
enum CallError {
    Run(PyErr),
    Serialize(PyErr),
}

impl CallError {
    fn err(&self) -> &PyErr {
        match self {
            CallError::Run(e) | CallError::Serialize(e) => e,
        }
    }
}

static MODULE_SEQ: AtomicUsize = AtomicUsize::new(0);

fn json_loads<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (v.to_string(),))
}

/// Import `path`, read its SPEC and check `run`. Errors say what is wrong; the caller adds
/// the file name.
pub fn load_python_tool(path: &Path) -> Result<(ToolSpec, PyUserTool), PyLoadError> {
    ensure_initialized().map_err(PyLoadError::Start)?;
    let path_str = path.to_string_lossy().to_string();
    let seq = MODULE_SEQ.fetch_add(1, Ordering::Relaxed);
    let module_name = format!("harnessvln_user_tool_{seq}");
    Python::attach(|py| {
        let import = || -> PyResult<Bound<'_, PyModule>> {
            let util = py.import("importlib.util")?;
            let spec = util.call_method1("spec_from_file_location", (&module_name, &path_str))?;
            if spec.is_none() {
                return Err(pyo3::exceptions::PyImportError::new_err(
                    "not importable as a Python module (does it end in .py?)",
                ));
            }
            let module = util
                .call_method1("module_from_spec", (&spec,))?
                .cast_into::<PyModule>()?;
            py.import("sys")?
                .getattr("modules")?
                .set_item(&module_name, &module)?;
            spec.getattr("loader")?
                .call_method1("exec_module", (&module,))?;
            Ok(module)
        };
        let module = import().map_err(|e| {
            let err = py_error(py, e);
            PyLoadError::Import(without_import_machinery(&err.traceback))
        })?;
        let spec_obj = module.getattr("SPEC").map_err(|_| PyLoadError::NoSpec)?;
        let spec_text: String = py
            .import("json")
            .and_then(|j| j.call_method1("dumps", (&spec_obj,)))
            .and_then(|t| t.extract())
            .map_err(PyLoadError::SpecNotJsonLike)?;
        let spec_value: Value =
            serde_json::from_str(&spec_text).map_err(PyLoadError::SpecNotJson)?;
        let parsed = parse_user_spec(&spec_value).map_err(PyLoadError::Spec)?;
        let run = module.getattr("run").map_err(|_| PyLoadError::NoRun)?;
        if !run.is_callable() {
            return Err(PyLoadError::RunNotCallable);
        }
        // Binding two placeholders proves the signature takes (args, context).
        let binds = py
            .import("inspect")
            .and_then(|i| i.call_method1("signature", (&run,)))
            .and_then(|s| s.call_method1("bind", (py.None(), py.None())));
        if let Err(e) = binds {
            return Err(PyLoadError::RunSignature(e));
        }
        Ok((
            parsed.spec,
            PyUserTool {
                run: run.unbind(),
                needs: parsed.needs,
                timeout: parsed.timeout,
            },
        ))
    })
}

/// importlib's own frames (`<frozen importlib...>`) say nothing about the user's file; a
/// traceback left with no frames is reduced to its error line.
fn without_import_machinery(traceback: &str) -> String {
    let mut kept = Vec::new();
    let mut skipping = false;
    for line in traceback.trim_end().lines() {
        if line.starts_with("  File ") {
            skipping = line.starts_with("  File \"<frozen");
        } else if !line.starts_with(' ') {
            skipping = false;
        }
        if !skipping {
            kept.push(line);
        }
    }
    if kept.len() == 2 && kept[0].starts_with("Traceback") {
        kept.remove(0);
    }
    kept.join("\n")
}

impl ToolExecutor for PyUserTool {
    fn needs(&self) -> FrameNeeds {
        self.needs
    }

    fn run(&self, args: &Value, ctx: &ToolContext) -> Result<Value, ToolRunError> {
        Python::attach(|py| {
            let internal = |e: PyErr| {
                let err = py_error(py, e);
                ToolRunError {
                    kind: "python_exception",
                    message: format!("{WATCHDOG_MODULE}: {}", err.message),
                    traceback: Some(err.traceback),
                }
            };
            let watchdog = py.import(WATCHDOG_MODULE).map_err(internal)?;
            let timeout_class = watchdog.getattr("ToolTimeout").map_err(internal)?;
            // The processes running before the call; any the call starts (a fork) are
            // killed after it (tool_watchdog.end_children).
            let before = watchdog.call_method0("children").map_err(internal)?;
            let call = watchdog
                .call_method1("arm", (self.timeout.as_secs_f64(),))
                .map_err(internal)?;
            let text = self.watched_call(py, args, ctx);
            // Cleared by attribute before any more Python code runs, so a signal arriving
            // late finds no current call and cannot raise (see tool_watchdog.disarm).
            let _ = watchdog.setattr("_current", py.None());
            let _ = watchdog.call_method1("disarm", (call,));
            let _ = watchdog.call_method1("end_children", (before,));
            let text = text.map_err(|e| {
                if e.err().is_instance(py, &timeout_class) {
                    return timeout_error(self.timeout);
                }
                match e {
                    CallError::Run(e) => {
                        let err = py_error(py, e);
                        ToolRunError {
                            kind: "python_exception",
                            message: err.message,
                            traceback: Some(err.traceback),
                        }
                    }
                    CallError::Serialize(e) => ToolRunError {
                        kind: "bad_tool_output",
                        message: format!(
                            "the returned value is not JSON-serialisable ({e}); convert numpy values with float()/int()/bool()"
                        ),
                        traceback: None,
                    },
                }
            })?;
            // json.dumps writes ASCII, so its length in characters is its size in bytes:
            // an oversized result is refused before it is copied out of Python.
            check_result_size(text.len().unwrap_or(usize::MAX))?;
            let text: String = text.extract().map_err(|e| ToolRunError {
                kind: "bad_tool_output",
                message: format!("the returned JSON is not a string: {e}"),
                traceback: None,
            })?;
            serde_json::from_str(&text).map_err(|e| ToolRunError {
                kind: "bad_tool_output",
                message: format!("the returned value is not valid JSON (NaN or infinity?): {e}"),
                traceback: None,
            })
        })
    }
}

impl PyUserTool {
    /// `json.dumps(run(args, context))`: everything the tool's time limit covers.
    fn watched_call<'py>(
        &self,
        py: Python<'py>,
        args: &Value,
        ctx: &ToolContext,
    ) -> Result<Bound<'py, PyAny>, CallError> {
        let call = || -> PyResult<Bound<'py, PyAny>> {
            let py_args = json_loads(py, args)?;
            let py_ctx = json_loads(py, &ctx.info)?.cast_into::<PyDict>()?;
            if let Some(frame) = &ctx.frame {
                let np = py.import("numpy")?;
                let (h, w) = (frame.height as usize, frame.width as usize);
                // frombuffer over immutable bytes gives read-only arrays: the tool sees
                // the frame, it cannot edit the harness's copy.
                if self.needs.depth {
                    let bytes: Vec<u8> =
                        frame.depth_m.iter().flat_map(|v| v.to_le_bytes()).collect();
                    let arr = np
                        .call_method1("frombuffer", (PyBytes::new(py, &bytes), "<f4"))?
                        .call_method1("reshape", ((h, w),))?;
                    py_ctx.set_item("depth", arr)?;
                }
                if self.needs.rgb {
                    let arr = np
                        .call_method1("frombuffer", (PyBytes::new(py, &frame.rgb), "uint8"))?
                        .call_method1("reshape", ((h, w, 3),))?;
                    py_ctx.set_item("rgb", arr)?;
                }
            }
            self.run.bind(py).call1((py_args, py_ctx))
        };
        let out = call().map_err(CallError::Run)?;
        py.import("json")
            .and_then(|j| j.call_method1("dumps", (&out,)))
            .map_err(CallError::Serialize)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn import_frames_are_dropped_and_user_frames_kept() {
        let tb = "Traceback (most recent call last):\n  File \"<frozen importlib._bootstrap_external>\", line 936, in exec_module\n  File \"<frozen importlib._bootstrap>\", line 241, in _call_with_frames_removed\nSyntaxError: '{' was never closed (t.py, line 1)\n";
        assert_eq!(
            without_import_machinery(tb),
            "SyntaxError: '{' was never closed (t.py, line 1)"
        );
        let tb = "Traceback (most recent call last):\n  File \"<frozen importlib._bootstrap>\", line 241, in _call\n  File \"/x/t.py\", line 1, in <module>\n    import missing\nModuleNotFoundError: No module named 'missing'\n";
        assert_eq!(
            without_import_machinery(tb),
            "Traceback (most recent call last):\n  File \"/x/t.py\", line 1, in <module>\n    import missing\nModuleNotFoundError: No module named 'missing'"
        );
    }
}
