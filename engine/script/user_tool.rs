//! A user tool written in Rhai: `fn spec()` returns the spec map, `fn run(h, args)` returns
//! the feedback map. It runs on an engine from the same factory and limits as the loop.
//!
//! `h` here is a `ToolView`, not the harness handle: a read-only copy of the agent-visible
//! state (pose, steps, task, latest observation). It has no `invoke`/`dispatch`, so a tool
//! cannot call tools (no re-entry into dispatch, hence no unbounded recursion), move the
//! agent or stop the episode.

use std::cell::Cell;
use std::path::Path;
use std::rc::Rc;
use std::time::{Duration, Instant};

use rhai::{AST, Dynamic, Engine, EvalAltResult, Scope};
use serde_json::Value;

use super::convert::to_dyn;
use super::{ScriptError, ScriptLimits, ScriptSet, describe_eval_error, new_engine};
use crate::tool_api::{
    FrameNeeds, ToolContext, ToolExecutor, ToolRunError, ToolSpec, UserSpecError,
    check_result_size, parse_user_spec, timeout_error,
};

/// Why a Rhai tool file did not load; the caller names the file.
#[derive(Debug, Clone, thiserror::Error)]
pub enum RhaiLoadError {
    /// The file did not read or compile (located in the file). Boxed, like `SpecCall`, to
    /// keep the error small.
    #[error("{0}")]
    Compile(Box<ScriptError>),
    #[error("script did not compile")]
    NoScript,
    #[error("no `fn spec()` returning #{{name, description, parameters}}")]
    NoSpecFn,
    #[error("no `fn run(h, args)`")]
    NoRunFn,
    #[error("spec(): {0}")]
    SpecCall(Box<ScriptError>),
    /// The conversion's reason (a script value holds no thread-safe error).
    #[error("spec() returned a value that is not JSON-like: {0}")]
    SpecNotJsonLike(String),
    #[error("spec(): {0}")]
    Spec(UserSpecError),
    #[error("spec(): `needs` (pixel arrays) is for Python tools only")]
    NeedsPixels,
}

thread_local! {
    /// When the running tool call must stop (SPEC `timeout_s`); None outside a call.
    static DEADLINE: Cell<Option<Instant>> = const { Cell::new(None) };
}

/// How many operations pass between two looks at the clock.
const CLOCK_EVERY_OPS: u64 = 1024;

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
    // The time limit next to the operation limit: a call past its deadline is terminated.
    engine.on_progress(|ops| {
        let late = ops % CLOCK_EVERY_OPS == 0
            && DEADLINE
                .with(Cell::get)
                .is_some_and(|d| Instant::now() >= d);
        late.then_some(Dynamic::UNIT)
    });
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
    timeout: Duration,
}

/// Whether `err` (through the function-call wrappers) is the time limit's termination.
fn is_terminated(err: &EvalAltResult) -> bool {
    match err {
        EvalAltResult::ErrorTerminated(..) => true,
        EvalAltResult::ErrorInFunctionCall(_, _, inner, _)
        | EvalAltResult::ErrorInModule(_, inner, _) => is_terminated(inner),
        _ => false,
    }
}

/// The JSON size of a script value (to a few bytes), counted without converting it: strings are
/// shared in Rhai, so an array of one big string repeated is small in the script and huge
/// as JSON.
fn json_size(v: &Dynamic) -> usize {
    if let Some(s) = v.read_lock::<rhai::ImmutableString>() {
        s.len() + 2
    } else if let Some(a) = v.read_lock::<rhai::Array>() {
        a.iter().map(|item| json_size(item) + 1).sum::<usize>() + 2
    } else if let Some(m) = v.read_lock::<rhai::Map>() {
        m.iter()
            .map(|(k, item)| k.len() + 4 + json_size(item))
            .sum::<usize>()
            + 2
    } else if let Ok(i) = v.as_int() {
        i.to_string().len()
    } else if let Ok(f) = v.as_float() {
        f.to_string().len()
    } else {
        // bool, unit (null) and anything else a map may hold
        5
    }
}

/// Compile `path`, call its `spec()` and check that `run(h, args)` exists. `display` is the
/// name used in messages.
pub fn load_rhai_tool(
    engine: Rc<Engine>,
    path: &Path,
    display: &str,
) -> Result<(ToolSpec, RhaiUserTool), RhaiLoadError> {
    let root = path.parent().unwrap_or(Path::new(""));
    let set = ScriptSet::load(&engine, root, &[("tool", path.to_path_buf())])
        .map_err(|e| RhaiLoadError::Compile(Box::new(e)))?;
    let mut ast = set.ast("tool").cloned().ok_or(RhaiLoadError::NoScript)?;
    ast.set_source(display.to_string());
    let has = |name: &str, params: usize| {
        ast.iter_functions()
            .any(|f| f.name == name && f.params.len() == params)
    };
    if !has("spec", 0) {
        return Err(RhaiLoadError::NoSpecFn);
    }
    if !has("run", 2) {
        return Err(RhaiLoadError::NoRunFn);
    }
    let spec = engine
        .call_fn::<Dynamic>(&mut Scope::new(), &ast, "spec", ())
        .map_err(|e| RhaiLoadError::SpecCall(Box::new(describe_eval_error(display, &e))))?;
    let spec = rhai::serde::from_dynamic::<Value>(&spec)
        .map_err(|e| RhaiLoadError::SpecNotJsonLike(e.to_string()))?;
    let parsed = parse_user_spec(&spec).map_err(RhaiLoadError::Spec)?;
    if parsed.needs.any() {
        return Err(RhaiLoadError::NeedsPixels);
    }
    Ok((
        parsed.spec,
        RhaiUserTool {
            engine,
            ast,
            display: display.to_string(),
            timeout: parsed.timeout,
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
        DEADLINE.with(|d| d.set(Some(Instant::now() + self.timeout)));
        let out = self.engine.call_fn::<Dynamic>(
            &mut Scope::new(),
            &self.ast,
            "run",
            (view, to_dyn(args)),
        );
        DEADLINE.with(|d| d.set(None));
        let out = out.map_err(|e| {
            if is_terminated(&e) {
                return timeout_error(self.timeout);
            }
            ToolRunError {
                kind: "script_error",
                message: describe_eval_error(&self.display, &e).to_string(),
                traceback: None,
            }
        })?;
        check_result_size(json_size(&out))?;
        rhai::serde::from_dynamic::<Value>(&out).map_err(|e| ToolRunError {
            kind: "bad_tool_output",
            message: format!("run returned a value that is not JSON-like: {e}"),
            traceback: None,
        })
    }
}
