//! Helpers shared by the integration test binaries (each binary is one area of
//! `tests/<area>/main.rs`): running the real binary on scenarios, a loopback OpenAI-compatible
//! server, small worlds.
#![allow(dead_code)]

pub mod episode;
pub mod fake_openai;
pub mod scenario_run;
pub mod worlds;
