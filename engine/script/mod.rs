//! The Rhai host: one engine factory with explicit limits, script sets with hot reload,
//! and errors that carry `file:line:col`.

mod convert;
mod engine;
mod error;
mod scripts;
mod user_tool;

pub use convert::{from_dyn, script_err, to_dyn};
pub use engine::{ScriptLimits, new_engine, outside_script};
pub use error::{ScriptError, describe_eval_error};
pub use scripts::{ScriptSet, ScriptSource};
pub use user_tool::{
    RhaiLoadError, RhaiUserTool, TOOL_VIEW_FUNCTIONS, ToolView, load_rhai_tool, new_tool_engine,
};
