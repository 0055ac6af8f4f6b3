//! The Agent Harness of one episode: state S_t, the decision API scripts call, the tools'
//! executors, and the episode runner that drives Algorithm 1.

mod catalog;
mod core;
mod dashboard_frame;
mod decision;
mod episode;
mod faults;
mod ground;
mod history;
mod navigate;
mod observe;
mod planner_host;
mod progress;
mod stop_tool;
mod task;
mod user_tools;

pub use catalog::{builtin_registry, builtin_tools};
pub use core::{
    Grounding, Harness, HarnessError, HarnessInit, ObservationMeta, Switches, Terminal, same_pose,
};
pub use decision::{Checked, OfferedAction};
pub use episode::{
    EpisodeOptions, EpisodeOutcome, RunError, apply_overrides, llm_config, run_episode,
    scenario_registry, script_entries,
};
pub use faults::{FaultPlan, FaultRule};
pub use ground::{anchor, to_normalized, to_pixels};
pub use history::{HistoryImage, HistoryStore};
pub use observe::ViewSet;
pub use planner_host::{
    CapturedPrompt, PROMPT_CAPTURED, PlannerBackend, PlannerHost, PromptCapture,
};
pub use task::TaskView;
pub use user_tools::{ToolLoadError, load_user_tools, resolve_tool_path};
