//! The unified tool interface: registry (name, argument schema, validator hooks, executor)
//! and the structured feedback every tool returns.

mod feedback;
mod registry;
mod user;

pub use feedback::{Failure, Feedback, Status};
pub use registry::{
    RegisteredTool, Rejection, ToolOrigin, ToolRegistry, ToolSpec, feedback_rejected,
};
pub use user::{
    FrameNeeds, ToolContext, ToolExecutor, ToolRunError, UserToolSpec, check_result_size,
    feedback_from_output, parse_user_spec, timeout_error,
};
