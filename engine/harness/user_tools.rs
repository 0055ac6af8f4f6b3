//! User tools next to the built-ins: loading the files a scenario lists into the registry,
//! and running one with a read-only context. Only the harness sends actions to the world;
//! a user tool gets a copy of agent-visible state and returns measurements.

use std::path::{Path, PathBuf};
use std::rc::Rc;

use serde_json::{Value, json};

use super::core::Harness;
use crate::memory::FailureKind;
use crate::python::load_python_tool;
use crate::script::{ScriptLimits, load_rhai_tool, new_tool_engine};
use crate::tools::{
    Feedback, ToolContext, ToolExecutor, ToolOrigin, ToolRegistry, ToolSpec, feedback_from_output,
};

/// A user tool file that could not be loaded; the message names the file.
#[derive(Debug, Clone, thiserror::Error)]
#[error("user tool {path}: {message}")]
pub struct ToolLoadError {
    pub path: String,
    pub message: String,
}

/// Resolve a scenario's `tools:` entry: absolute, or relative to the scenario file.
pub fn resolve_tool_path(scenario_path: &Path, entry: &str) -> PathBuf {
    let p = PathBuf::from(entry);
    if p.is_absolute() {
        p
    } else {
        scenario_path.parent().unwrap_or(Path::new(".")).join(p)
    }
}

/// Load each file (kind by extension: `.py` Python, `.rhai` Rhai) and register it. The
/// first bad file stops the episode before it starts.
pub fn load_user_tools(
    registry: &mut ToolRegistry,
    paths: &[PathBuf],
    limits: &ScriptLimits,
) -> Result<(), ToolLoadError> {
    let mut rhai_engine = None;
    for path in paths {
        let display = path.display().to_string();
        let fail = |message: String| ToolLoadError {
            path: display.clone(),
            message,
        };
        if !path.is_file() {
            return Err(fail("no such file".into()));
        }
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        let (spec, origin, executor): (ToolSpec, ToolOrigin, Rc<dyn ToolExecutor>) = match ext {
            "py" => {
                let (spec, tool) = load_python_tool(path).map_err(fail)?;
                (spec, ToolOrigin::Python, Rc::new(tool))
            }
            "rhai" => {
                let engine = rhai_engine
                    .get_or_insert_with(|| Rc::new(new_tool_engine(limits)))
                    .clone();
                let (spec, tool) = load_rhai_tool(engine, path, &display).map_err(fail)?;
                (spec, ToolOrigin::Rhai, Rc::new(tool))
            }
            _ => {
                return Err(fail(
                    "unknown tool kind: the file must end in .py (Python) or .rhai (Rhai)".into(),
                ));
            }
        };
        registry
            .register(spec, origin, Some(executor))
            .map_err(fail)?;
    }
    Ok(())
}

impl Harness {
    /// The read-only view a user tool receives (scalars; the frame only if asked for).
    fn tool_context(&self, executor: &dyn ToolExecutor) -> ToolContext {
        let latest = self.latest_views.first();
        let meta = latest.and_then(|id| self.observations.get(id));
        let info = json!({
            "pose": {"x": self.pose.x_m, "y": self.pose.y_m, "yaw_deg": self.pose.yaw_rad.to_degrees()},
            "step": self.steps,
            "max_steps": self.max_steps,
            "budget_left": self.budget_left(),
            "task": {
                "kind": self.task.kind,
                "text": self.task.summary(),
                "target": self.task.target,
                "instruction": self.task.instruction,
            },
            "observation_id": latest,
            "observation_view": meta.map(|m| m.view.clone()),
            "observation_step": meta.map(|m| m.step),
            "observation_fresh": latest.is_some_and(|id| self.is_fresh(id)),
        });
        let frame = if executor.needs().any() {
            latest.and_then(|id| self.frame(id))
        } else {
            None
        };
        ToolContext { info, frame }
    }

    /// Run a Python or Rhai tool. Whatever it does wrong becomes `failed` feedback, never an
    /// error of the episode.
    pub(crate) fn run_user_tool(&mut self, tool: &str, args: &Value) -> Feedback {
        let Some(executor) = self.registry.get(tool).and_then(|t| t.executor()) else {
            return Feedback::failed(
                tool,
                "no_executor",
                format!("tool `{tool}` has no executor"),
            );
        };
        let ctx = self.tool_context(executor.as_ref());
        match executor.run(args, &ctx) {
            Ok(body) => feedback_from_output(tool, &body, |id| self.evidence.contains(id))
                .unwrap_or_else(|e| Feedback::failed(tool, "bad_tool_output", e)),
            Err(e) => {
                let mut fb = Feedback::failed(tool, e.kind, e.message.clone());
                if let Some(tb) = &e.traceback {
                    fb = fb.with("traceback", tb.clone());
                }
                // `update` skips python_exception (built-ins record it where raised), so the
                // reflection record is made here.
                if e.kind == "python_exception" {
                    self.record_failure(
                        FailureKind::ToolFailed,
                        fb.to_json(),
                        None,
                        &format!("{tool}: {}", e.message),
                    );
                }
                fb
            }
        }
    }
}
