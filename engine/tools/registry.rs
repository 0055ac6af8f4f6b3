use std::rc::Rc;

use serde_json::{Value, json};

use super::{Feedback, ToolExecutor};

/// A tool's public face: name, what it does, and its argument JSON Schema.
#[derive(Debug, Clone)]
pub struct ToolSpec {
    pub name: String,
    pub description: String,
    pub parameters: Value,
}

/// Where a tool's executor lives. The planner and the loop cannot tell them apart.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ToolOrigin {
    Rust,
    Python,
    Rhai,
}

/// A reason-coded refusal from a validator hook.
#[derive(Debug, Clone, PartialEq)]
pub struct Rejection {
    pub code: String,
    pub detail: String,
}

impl Rejection {
    pub fn new(code: &str, detail: impl Into<String>) -> Self {
        Self {
            code: code.to_string(),
            detail: detail.into(),
        }
    }
}

/// One registered tool: spec, origin, and a compiled argument schema.
pub struct RegisteredTool {
    pub spec: ToolSpec,
    pub origin: ToolOrigin,
    validator: jsonschema::Validator,
    /// Python and Rhai tools carry their executor; Rust tools are the harness's own methods.
    executor: Option<Rc<dyn ToolExecutor>>,
}

impl RegisteredTool {
    pub fn executor(&self) -> Option<Rc<dyn ToolExecutor>> {
        self.executor.clone()
    }
}

/// The registry: the single list of what a planner may call.
#[derive(Default)]
pub struct ToolRegistry {
    tools: Vec<RegisteredTool>,
}

impl ToolRegistry {
    /// Register a tool. Rust tools pass no executor (dispatch calls the harness method of
    /// the same name); Python and Rhai tools must pass theirs.
    pub fn register(
        &mut self,
        spec: ToolSpec,
        origin: ToolOrigin,
        executor: Option<Rc<dyn ToolExecutor>>,
    ) -> Result<(), String> {
        if let Some(existing) = self.get(&spec.name) {
            let what = match existing.origin {
                ToolOrigin::Rust => "the built-in tool",
                ToolOrigin::Python => "the Python tool",
                ToolOrigin::Rhai => "the Rhai tool",
            };
            return Err(format!(
                "tool name `{}` clashes with {what} of that name",
                spec.name
            ));
        }
        if (origin == ToolOrigin::Rust) != executor.is_none() {
            return Err(format!(
                "tool `{}`: Rust tools have no executor object, Python and Rhai tools need one",
                spec.name
            ));
        }
        let validator = jsonschema::validator_for(&spec.parameters)
            .map_err(|e| format!("tool `{}` has an invalid argument schema: {e}", spec.name))?;
        self.tools.push(RegisteredTool {
            spec,
            origin,
            validator,
            executor,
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
                "unknown_tool",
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
            Err(Rejection::new("invalid_arguments", errors.join("; ")))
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

/// Shorthand used by tool definitions.
pub fn feedback_rejected(tool: &str, r: &Rejection) -> Feedback {
    Feedback::rejected(tool, &r.code, r.detail.clone())
}
