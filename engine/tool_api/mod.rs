//! The contract between the harness and every tool, built-in or user-written: the spec a
//! tool declares, the structured feedback it returns, and the executor interface and output
//! rules of Python and Rhai tools. Plain data, so the Python and Rhai hosts can implement it
//! without knowing the harness.

mod feedback;
mod name;
mod spec;
mod user;

pub use feedback::{Failure, Feedback, Status};
pub use name::ToolName;
pub use spec::{ToolOrigin, ToolSpec};
pub use user::{
    FrameNeeds, ToolContext, ToolExecutor, ToolOutputError, ToolRunError, UserSpecError,
    UserToolSpec, check_result_size, feedback_from_output, parse_user_spec, timeout_error,
};
