//! HarnessVLN-rs: the Agent Harness engine. Rust owns invariants (memory, graph,
//! validation, execution, stop), Rhai scripts own decisions, Python owns sensors.

pub mod bench;
pub mod cli;
pub mod episode;
pub mod eval;
pub mod executor;
pub mod geometry;
pub mod graph;
pub mod harness;
pub mod jpeg;
pub mod limits;
pub mod memory;
pub mod perf;
pub mod planner;
pub mod python;
pub mod record;
pub mod report;
pub mod scenario;
pub mod score;
pub mod script;
pub mod state;
pub mod stop;
pub mod supervise;
pub mod tool_api;
pub mod tools;
pub mod validate;
