//! `retrieve_memory`: the retrieval set for a query (the active subgoal by default) — the
//! same retrieval the loop runs before planning.

use serde_json::{Value, json};

use super::tool::{Builtin, spec};
use crate::harness::{Harness, HarnessError};
use crate::tool_api::{Feedback, ToolName, ToolSpec};
use crate::validate::Rejection;

pub struct RetrieveMemory;

impl Builtin for RetrieveMemory {
    type Plan = ();

    fn spec(&self) -> ToolSpec {
        spec(
            ToolName::RetrieveMemory.as_str(),
            "Retrieve task-relevant places, entities and failures from memory and the ST graph.",
            json!({"type": "object", "properties": {"query": {"type": "string", "maxLength": 500}}, "additionalProperties": false}),
        )
    }

    fn check(&self, _h: &Harness, _args: &Value) -> Result<(), Rejection> {
        Ok(())
    }

    fn run(&self, h: &mut Harness, args: &Value, _plan: ()) -> Result<Feedback, HarnessError> {
        let text = args
            .get("query")
            .and_then(Value::as_str)
            .map(str::to_string)
            .unwrap_or_else(|| h.subgoal_text());
        let set = h.retrieve(&text)?;
        Ok(Feedback::ok(ToolName::RetrieveMemory.as_str()).with("retrieval", set))
    }
}
