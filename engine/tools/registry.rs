use serde_json::{Value, json};

use super::Feedback;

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
        Self { code: code.to_string(), detail: detail.into() }
    }
}

/// One registered tool: spec, origin, and a compiled argument schema.
pub struct RegisteredTool {
    pub spec: ToolSpec,
    pub origin: ToolOrigin,
    validator: jsonschema::Validator,
}

/// The registry: the single list of what a planner may call.
#[derive(Default)]
pub struct ToolRegistry {
    tools: Vec<RegisteredTool>,
}

impl ToolRegistry {
    pub fn register(&mut self, spec: ToolSpec, origin: ToolOrigin) -> Result<(), String> {
        if self.get(&spec.name).is_some() {
            return Err(format!("tool `{}` is registered twice", spec.name));
        }
        let validator = jsonschema::validator_for(&spec.parameters)
            .map_err(|e| format!("tool `{}` has an invalid argument schema: {e}", spec.name))?;
        self.tools.push(RegisteredTool { spec, origin, validator });
        Ok(())
    }

    pub fn get(&self, name: &str) -> Option<&RegisteredTool> {
        self.tools.iter().find(|t| t.spec.name == name)
    }

    pub fn names(&self) -> Vec<String> {
        self.tools.iter().map(|t| t.spec.name.clone()).collect()
    }

    /// Rule 1 of validation: the arguments match the tool's schema.
    pub fn check_args(&self, name: &str, args: &Value) -> Result<(), Rejection> {
        let tool = self.get(name).ok_or_else(|| {
            Rejection::new("unknown_tool", format!("no tool named `{name}`; known: {}", self.names().join(", ")))
        })?;
        let errors: Vec<String> =
            tool.validator.iter_errors(args).map(|e| format!("{} at `{}`", e, e.instance_path)).collect();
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
