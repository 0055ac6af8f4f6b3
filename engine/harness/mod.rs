//! The Agent Harness of one episode: state S_t, the decision API scripts call and the tools'
//! executors.

mod catalog;
mod core;
mod decision;
mod faults;
mod ground;
mod history;
mod navigate;
mod observe;
mod stop_tool;
mod task;
mod user_tools;

pub use catalog::{builtin_registry, builtin_tools};
pub use core::{
    Grounding, Harness, HarnessError, HarnessInit, ObservationMeta, Switches, Terminal, same_pose,
};
pub use decision::{Checked, OfferedAction};
pub use faults::{FaultPlan, FaultRule};
pub use ground::{anchor, to_normalized, to_pixels};
pub use history::{HistoryImage, HistoryStore};
pub use observe::ViewSet;
pub use task::TaskView;
pub use user_tools::{ToolLoadError, load_user_tools, resolve_tool_path};
