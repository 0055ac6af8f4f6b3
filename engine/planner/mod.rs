//! planner subsystem: the MLLM client (OpenAI-compatible chat completions), reply parsing
//! and per-role schemas, the request budget, request hashing, transcripts and replay.
//!
//! Flow of one decision: the prompt flow builds a `ChatRequest` (images via
//! `jpeg::jpeg_data_url`, history via `budget::select_history`), `budget::enforce`
//! trims it, `reask::plan_with_reask` sends it through a `ChatBackend` (`LlmClient` or
//! `ReplayPlanner`), writing each call to the run's `Transcript`. `PlannerSession`
//! bundles these for the host: `decide(request) -> Decision`.

pub mod availability;
pub mod budget;
pub mod cache;
pub mod call;
pub mod gate;
pub mod lean;
pub mod llm;
pub mod map_mode;
pub mod options;
pub mod provider_error;
pub mod reask;
pub mod replay;
pub mod reply;
pub mod request;
pub mod reuse;
pub mod roles;
pub mod schema;
pub mod secret;
pub mod session;
pub mod transcript;
pub mod usage;
pub mod wire;

pub use availability::{Availability, DEFAULT_MAX_CONSECUTIVE_FAILURES, Unavailable};
pub use budget::{BudgetError, RequestBudget, TrimReport, enforce, select_history};
pub use cache::request_hash;
pub use call::{
    Attempt, CallOutcome, CallRecord, CallSource, ChatBackend, LlmError, LlmFailure, Repair,
    ReplayReport, ReusedFrom,
};
pub use gate::{GateConfig, GateError, RequestGate};
pub use llm::{DEFAULT_CALL_TIMEOUT_S, LlmClient, LlmConfig, USER_AGENT};
pub use map_mode::MapImageMode;
pub use options::{BboxScale, MaxTokensField, ReasoningEffort, RequestOptions, ResponseFormat};
pub use reask::{PlannerOutcome, plan_with_reask};
pub use replay::ReplayPlanner;
pub use reply::{ReplyError, parse_reply, parse_reply_in};
pub use request::{ChatMessage, ChatRequest, ContentPart, ImageSlot, MessageRole};
pub use reuse::{ReusePlanner, ReuseReport};
pub use roles::{Role, RoleSettings, RoleTable, fallback_for};
pub use schema::SchemaError;
pub use secret::Redactor;
pub use session::{Decision, PlannerSession, SessionError};
pub use transcript::{Transcript, TranscriptEntry, TranscriptError};
pub use usage::{Cost, Price, PriceError, PriceTable, Usage, UsageReport};
