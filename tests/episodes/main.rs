//! Episodes in the real pybullet world: every scenario file with its expectations, validation, observation cost, the perception bridge, the ground-truth wall, user tools, script safety, hot reload, `harnessvln prompt`, run supervision, run folders and output bounds, frames per consumer and the two renderers.

#[path = "../common/mod.rs"]
mod common;

mod hostile;
mod hot_reload;
mod no_ground_truth;
mod observation_cost;
mod output_bounds;
mod perception_bridge;
mod prompt_cmd;
mod renderers;
mod run_folders;
mod scenarios;
mod script_safety;
mod storeys_geodesic;
mod supervision;
mod tokens;
mod user_tools;
mod validation;
