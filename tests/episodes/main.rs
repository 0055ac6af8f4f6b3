//! Episodes in the real pybullet world: every scenario file with its expectations, validation, observation cost, the perception bridge, the ground-truth wall, user tools, script safety, hot reload, `harnessvln prompt`.

#[path = "../common/mod.rs"]
mod common;

mod hot_reload;
mod no_ground_truth;
mod observation_cost;
mod perception_bridge;
mod prompt_cmd;
mod scenarios;
mod script_safety;
mod user_tools;
mod validation;
