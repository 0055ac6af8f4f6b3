//! Loading the tool files a scenario lists into the registry, next to the built-ins.

use std::path::{Path, PathBuf};
use std::rc::Rc;

use super::registry::{RegisterError, ToolRegistry};
use super::user_tool::UserTool;
use crate::python::{PyLoadError, load_python_tool};
use crate::script::{RhaiLoadError, ScriptLimits, load_rhai_tool, new_tool_engine};
use crate::tool_api::{ToolExecutor, ToolOrigin, ToolSpec};

/// A user tool file that could not be loaded, named as the scenario lists it.
#[derive(Debug, thiserror::Error)]
#[error("user tool {path}: {problem}")]
pub struct ToolLoadError {
    pub path: String,
    pub problem: ToolLoadProblem,
}

/// What is wrong with a user tool file.
#[derive(Debug, thiserror::Error)]
pub enum ToolLoadProblem {
    #[error("no such file")]
    NoSuchFile,
    #[error("unknown tool kind: the file must end in .py (Python) or .rhai (Rhai)")]
    UnknownKind,
    #[error("{0}")]
    Python(PyLoadError),
    #[error("{0}")]
    Rhai(RhaiLoadError),
    #[error("{0}")]
    Register(RegisterError),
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
        let fail = |problem: ToolLoadProblem| ToolLoadError {
            path: display.clone(),
            problem,
        };
        if !path.is_file() {
            return Err(fail(ToolLoadProblem::NoSuchFile));
        }
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        let (spec, origin, executor): (ToolSpec, ToolOrigin, Rc<dyn ToolExecutor>) = match ext {
            "py" => {
                let (spec, tool) =
                    load_python_tool(path).map_err(|e| fail(ToolLoadProblem::Python(e)))?;
                (spec, ToolOrigin::Python, Rc::new(tool))
            }
            "rhai" => {
                let engine = rhai_engine
                    .get_or_insert_with(|| Rc::new(new_tool_engine(limits)))
                    .clone();
                let (spec, tool) = load_rhai_tool(engine, path, &display)
                    .map_err(|e| fail(ToolLoadProblem::Rhai(e)))?;
                (spec, ToolOrigin::Rhai, Rc::new(tool))
            }
            _ => return Err(fail(ToolLoadProblem::UnknownKind)),
        };
        registry
            .register(origin, Rc::new(UserTool::new(spec, executor)))
            .map_err(|e| fail(ToolLoadProblem::Register(e)))?;
    }
    Ok(())
}
