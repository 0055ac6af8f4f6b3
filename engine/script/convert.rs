//! JSON <-> Rhai values at the script boundary.

use rhai::{Dynamic, EvalAltResult, Position};
use serde_json::Value;

/// A structured script error `#{code, message}`, as the host throws them.
pub fn script_err(code: &str, message: impl Into<String>) -> Box<EvalAltResult> {
    let mut map = rhai::Map::new();
    map.insert("code".into(), code.into());
    map.insert("message".into(), message.into().into());
    Box::new(EvalAltResult::ErrorRuntime(map.into(), Position::NONE))
}

pub fn to_dyn(v: &Value) -> Dynamic {
    rhai::serde::to_dynamic(v).unwrap_or(Dynamic::UNIT)
}

/// Dynamic -> JSON; a value the planner cannot express in JSON is a planner error.
pub fn from_dyn(d: &Dynamic) -> Result<Value, Box<EvalAltResult>> {
    rhai::serde::from_dynamic::<Value>(d)
        .map_err(|e| script_err("bad_value", format!("value is not JSON-like: {e}")))
}
