/// A tool's public face: name, what it does, and its argument JSON Schema.
#[derive(Debug, Clone)]
pub struct ToolSpec {
    pub name: String,
    pub description: String,
    pub parameters: serde_json::Value,
}

/// Where a tool's executor lives. The planner and the loop cannot tell them apart.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ToolOrigin {
    Rust,
    Python,
    Rhai,
}

impl ToolOrigin {
    /// How a clash message names a tool of this origin.
    pub fn describe(self) -> &'static str {
        match self {
            ToolOrigin::Rust => "the built-in tool",
            ToolOrigin::Python => "the Python tool",
            ToolOrigin::Rhai => "the Rhai tool",
        }
    }
}
