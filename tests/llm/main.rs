//! The MLLM client and episodes over loopback HTTP: wire protocol, context, record/replay, reply parsing, sessions, hostile endpoints (key echo, 401, silence).

#[path = "../common/mod.rs"]
mod common;

mod client;
mod context;
mod episode;
mod eval_llm;
mod guard;
mod map_recall;
mod no_ground_truth;
mod one_copy;
mod openai_types;
mod ordered_json;
mod pixel_target;
mod plan_request_picture;
mod planner_config;
mod protocol;
mod provider_options;
mod record_replay;
mod reply_props;
mod reuse;
mod schema_order;
mod session;
mod usage_repair;
