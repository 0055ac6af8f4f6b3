use std::rc::Rc;

use serde_json::{Value, json};

use super::tool::Tool;
use crate::tool_api::{ToolOrigin, ToolSpec};
use crate::validate::{RejectReason, Rejection};

/// Why a tool was not registered.
#[derive(Debug, Clone, thiserror::Error)]
pub enum RegisterError {
    #[error("tool name `{name}` clashes with {} of that name", .existing.describe())]
    NameClash { name: String, existing: ToolOrigin },
    /// `detail` is the schema compiler's reason.
    #[error("tool `{name}` has an invalid argument schema: {detail}")]
    BadSchema { name: String, detail: String },
}

/// One registered tool: spec, origin, a compiled argument schema and the tool itself.
pub struct RegisteredTool {
    pub spec: ToolSpec,
    pub origin: ToolOrigin,
    validator: jsonschema::Validator,
    tool: Rc<dyn Tool>,
}

impl RegisteredTool {
    pub fn tool(&self) -> Rc<dyn Tool> {
        self.tool.clone()
    }
}

/// The registry: the single list of what a planner may call.
#[derive(Default)]
pub struct ToolRegistry {
    tools: Vec<RegisteredTool>,
}

impl ToolRegistry {
    /// Register a tool under its spec's name; names are unique across origins.
    pub fn register(
        &mut self,
        origin: ToolOrigin,
        tool: Rc<dyn Tool>,
    ) -> Result<(), RegisterError> {
        let spec = tool.spec();
        if let Some(existing) = self.get(&spec.name) {
            return Err(RegisterError::NameClash {
                name: spec.name,
                existing: existing.origin,
            });
        }
        let validator =
            jsonschema::validator_for(&spec.parameters).map_err(|e| RegisterError::BadSchema {
                name: spec.name.clone(),
                detail: e.to_string(),
            })?;
        self.tools.push(RegisteredTool {
            spec,
            origin,
            validator,
            tool,
        });
        Ok(())
    }

    pub fn get(&self, name: &str) -> Option<&RegisteredTool> {
        self.tools.iter().find(|t| t.spec.name == name)
    }

    /// The Python and Rhai tools, in registration order.
    pub fn user_tools(&self) -> impl Iterator<Item = &RegisteredTool> {
        self.tools.iter().filter(|t| t.origin != ToolOrigin::Rust)
    }

    pub fn names(&self) -> Vec<String> {
        self.tools.iter().map(|t| t.spec.name.clone()).collect()
    }

    /// Rule 1 of validation: the arguments match the tool's schema.
    pub fn check_args(&self, name: &str, args: &Value) -> Result<(), Rejection> {
        let tool = self.get(name).ok_or_else(|| {
            Rejection::new(
                RejectReason::UnknownTool,
                format!("no tool named `{name}`; known: {}", self.names().join(", ")),
            )
        })?;
        let errors: Vec<String> = tool
            .validator
            .iter_errors(args)
            .map(|e| format!("{} at `{}`", e, e.instance_path))
            .collect();
        if errors.is_empty() {
            Ok(())
        } else {
            Err(Rejection::new(
                RejectReason::InvalidArguments,
                errors.join("; "),
            ))
        }
    }

    /// The whole registry as OpenAI function-calling tool definitions.
    pub fn openai_tools(&self) -> Value {
        Value::Array(
            self.tools
                .iter()
                .map(|t| {
                    json!({
                        "type": "function",
                        "function": {
                            "name": t.spec.name,
                            "description": t.spec.description,
                            "parameters": t.spec.parameters,
                        }
                    })
                })
                .collect(),
        )
    }
}
