//! The unified tool interface: registry (name, argument schema, validator hooks, executor)
//! and the structured feedback every tool returns.

mod feedback;
mod registry;

pub use feedback::{Failure, Feedback, Status};
pub use registry::{Rejection, RegisteredTool, ToolOrigin, ToolRegistry, ToolSpec, feedback_rejected};
