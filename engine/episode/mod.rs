//! Running one episode: start-up (what loads before a run folder is written, the planner,
//! the world and harness), the loop driver of Algorithm 1 above the harness, its tools and
//! the oracle; the script API the loop calls; the planner host (heuristic, LLM, replay); the
//! per-decision dashboard frame and progress line; the metrics of the finished episode.

mod dashboard_frame;
mod error;
mod finish;
mod load;
mod log_budget;
mod map_image;
mod map_record;
mod options;
mod planner_host;
mod planner_setup;
mod planner_state;
mod progress;
mod replay_settings;
mod reuse_source;
mod run;
mod script_api;
mod startup;

pub use error::RunError;
pub use load::{scenario_registry, script_entries};
pub use log_budget::LogBudget;
pub use map_image::{MAP_IMAGE_PX, MapImageView, render_map_image};
pub use options::EpisodeOptions;
pub use planner_host::{CapturedPrompt, PlanError, PlannerBackend, PlannerHost, PromptCapture};
pub use planner_setup::{check_replay_target, llm_config};
pub use planner_state::PlannerState;
pub use reuse_source::{ReuseError, check_reuse_target};
pub use run::{EpisodeOutcome, run_episode};
pub use script_api::{API_FUNCTIONS, HarnessHandle, register_api};
pub use startup::perception_json;
