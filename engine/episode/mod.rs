//! Running one episode: the loop driver of Algorithm 1 above the harness, its tools and the
//! oracle; the script API the loop calls; the planner host (heuristic, LLM, replay); the
//! per-decision dashboard frame and progress line.

mod dashboard_frame;
mod log_budget;
mod planner_host;
mod planner_state;
mod progress;
mod run;
mod script_api;

pub use log_budget::LogBudget;
pub use planner_host::{
    CapturedPrompt, PROMPT_CAPTURED, PlannerBackend, PlannerHost, PromptCapture,
};
pub use planner_state::PlannerState;
pub use run::{
    EpisodeOptions, EpisodeOutcome, RunError, apply_overrides, check_replay_target, llm_config,
    perception_json, run_episode, scenario_registry, script_entries,
};
pub use script_api::{API_FUNCTIONS, HarnessHandle, register_api};
