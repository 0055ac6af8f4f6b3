//! The Agent Harness of one episode: the state S_t (task, body, observations, targets,
//! event memory, ST graph, agent map, the decision record) and the small operations that
//! keep its invariants — world actions, captures, memory and graph upkeep, the events.jsonl
//! line. What acts on it lives above: the checks in `validate`, the tools in `tools`, the
//! loop in `episode`.

mod body;
mod core;
mod decision_record;
mod faults;
mod floor_ops;
#[cfg(test)]
mod floor_tests;
mod floors;
mod graph_ops;
mod history;
mod line;
mod memory_ops;
mod planner_image_ops;
mod planner_images;
mod sensing;
mod stairs_view;
mod stop_ledger;
mod targets;
mod task;
#[cfg(test)]
pub(crate) mod test_support;
mod views;

pub use body::Body;
pub use core::{FrontierSummary, Harness, HarnessError, HarnessInit, Switches, Terminal, Timing};
pub use decision_record::DecisionRecord;
pub use faults::{FaultPlan, FaultRule, injects, magnitude};
pub use floors::{
    FloorInfo, FloorMove, Floors, ParkedFloor, SAME_FLOOR_M, STAIRS_RISE_M, SWITCH_M, floor_move,
    stairs_direction,
};
pub use history::{HistoryImage, HistoryStore};
pub use planner_images::{MAP_VIEW, PlannerImages, Recalled, RenderedImage};
pub use stop_ledger::{NotTarget, StopCounts, StopLedger};
pub use targets::{Grounding, Targets, Vanished};
pub use task::TaskView;
pub use views::{ObservationMeta, Views, same_pose};
