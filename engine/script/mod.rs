//! The Rhai host: one engine factory with explicit limits, script sets with hot reload,
//! and errors that carry `file:line:col`.

mod engine;
mod error;
mod scripts;

pub use engine::{ScriptLimits, new_engine};
pub use error::{ScriptError, describe_eval_error};
pub use scripts::{ScriptSet, ScriptSource};
