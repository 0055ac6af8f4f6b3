//! A user tool written in Rhai: `fn spec()` returns the spec map, `fn run(h, args)` returns
//! the feedback map. It runs on an engine from the same factory and limits as the loop.
//!
//! `h` here is a `ToolView`, not the harness handle: a read-only copy of the agent-visible
//! state (pose, steps, task, latest observation). It has no `invoke`/`dispatch`, so a tool
//! cannot call tools (no re-entry into dispatch, hence no unbounded recursion), move the
//! agent or stop the episode.

use std::path::Path;
use std::rc::Rc;

use rhai::{AST, Dynamic, Engine, Scope};
use serde_json::Value;

use super::convert::to_dyn;
use super::{ScriptLimits, ScriptSet, describe_eval_error, new_engine};
use crate::tool_api::{
    FrameNeeds, ToolContext, ToolExecutor, ToolRunError, ToolSpec, parse_user_spec,
};

/// What `h` is inside a Rhai tool.
#[derive(Clone)]
pub struct ToolView {
    info: Rc<Value>,
}

impl ToolView {
    fn field(&self, key: &str) -> Dynamic {
        self.info.get(key).map(to_dyn).unwrap_or(Dynamic::UNIT)
    }
}

/// Functions `h` offers inside a tool (all reads of the context copy).
pub const TOOL_VIEW_FUNCTIONS: &[&str] = &[
    "pose",
    "steps",
    "budget_left",
    "task",
    "observation_id",
    "observation_fresh",
    "context",
];

/// The engine Rhai tools run on: the script factory plus `ToolView`.
pub fn new_tool_engine(limits: &ScriptLimits) -> Engine {
    let mut engine = new_engine(limits);
    engine.register_type_with_name::<ToolView>("ToolView");
    for name in TOOL_VIEW_FUNCTIONS {
        let key = *name;
        if key == "context" {
            engine.register_fn(key, |v: &mut ToolView| to_dyn(&v.info));
        } else {
            engine.register_fn(key, move |v: &mut ToolView| v.field(key));
        }
    }
    engine
}

/// A compiled Rhai tool.
pub struct RhaiUserTool {
    engine: Rc<Engine>,
    ast: AST,
    display: String,
}

/// Compile `path`, call its `spec()` and check that `run(h, args)` exists. `display` is the
/// name used in messages.
pub fn load_rhai_tool(
    engine: Rc<Engine>,
    path: &Path,
    display: &str,
) -> Result<(ToolSpec, RhaiUserTool), String> {
    let root = path.parent().unwrap_or(Path::new(""));
    let set = ScriptSet::load(&engine, root, &[("tool", path.to_path_buf())])
        .map_err(|e| e.to_string())?;
    let mut ast = set.ast("tool").cloned().ok_or("script did not compile")?;
    ast.set_source(display.to_string());
    let has = |name: &str, params: usize| {
        ast.iter_functions()
            .any(|f| f.name == name && f.params.len() == params)
    };
    if !has("spec", 0) {
        return Err("no `fn spec()` returning #{name, description, parameters}".into());
    }
    if !has("run", 2) {
        return Err("no `fn run(h, args)`".into());
    }
    let spec = engine
        .call_fn::<Dynamic>(&mut Scope::new(), &ast, "spec", ())
        .map_err(|e| format!("spec(): {}", describe_eval_error(display, &e)))?;
    let spec = rhai::serde::from_dynamic::<Value>(&spec)
        .map_err(|e| format!("spec() returned a value that is not JSON-like: {e}"))?;
    let (spec, needs) = parse_user_spec(&spec).map_err(|e| format!("spec(): {e}"))?;
    if needs.any() {
        return Err("spec(): `needs` (pixel arrays) is for Python tools only".into());
    }
    Ok((
        spec,
        RhaiUserTool {
            engine,
            ast,
            display: display.to_string(),
        },
    ))
}

impl ToolExecutor for RhaiUserTool {
    fn needs(&self) -> FrameNeeds {
        FrameNeeds::default()
    }

    fn run(&self, args: &Value, ctx: &ToolContext) -> Result<Value, ToolRunError> {
        let view = ToolView {
            info: Rc::new(ctx.info.clone()),
        };
        let out = self
            .engine
            .call_fn::<Dynamic>(&mut Scope::new(), &self.ast, "run", (view, to_dyn(args)))
            .map_err(|e| ToolRunError {
                kind: "script_error",
                message: describe_eval_error(&self.display, &e).to_string(),
                traceback: None,
            })?;
        rhai::serde::from_dynamic::<Value>(&out).map_err(|e| ToolRunError {
            kind: "bad_tool_output",
            message: format!("run returned a value that is not JSON-like: {e}"),
            traceback: None,
        })
    }
}
