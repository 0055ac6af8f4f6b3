//! The MLLM client and episodes over loopback HTTP: wire protocol, context, record/replay, reply parsing, sessions.

#[path = "../common/mod.rs"]
mod common;

mod client;
mod context;
mod episode;
mod record_replay;
mod reply_props;
mod session;
