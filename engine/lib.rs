//! HarnessVLN-rs: the Agent Harness engine. Rust owns invariants (memory, graph,
//! validation, execution, stop), Rhai scripts own decisions, Python owns sensors.

pub mod state;
pub mod python;
pub mod scenario;
pub mod eval;
pub mod geometry;
pub mod memory;
pub mod graph;
pub mod tools;
pub mod harness;
pub mod validate;
pub mod executor;
pub mod stop;
pub mod planner;
pub mod script;
pub mod record;
pub mod report;
pub mod cli;
