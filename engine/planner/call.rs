//! What one planner call leaves behind (the `CallRecord`, serialised into transcripts and
//! events) and how it fails. Nothing here ever holds an API key.

use super::request::ChatRequest;
use super::roles::Role;
use super::secret::Redactor;
use serde::{Deserialize, Serialize};

/// One HTTP attempt inside a call.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Attempt {
    /// HTTP status, if a response head arrived.
    pub status: Option<u16>,
    pub error: Option<String>,
    pub latency_ms: u64,
    /// Wait before the next attempt (backoff or Retry-After), if one followed.
    pub retry_wait_ms: Option<u64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CallOutcome {
    Ok,
    /// A 4xx (not 429) or a status still failing after the last retry.
    HttpError,
    Timeout,
    ConnectError,
    /// The response body was cut short or unreadable.
    BodyError,
    /// A 200 whose JSON has no usable `choices[0].message`.
    BadResponse,
    /// The request never left: missing key, bad URL, over budget, async context.
    NotSent,
    /// The provider's content-safety system refused the request or stopped the reply
    /// (a 400 naming its content policy, or `finish_reason: content_filter`). Final for
    /// the call: asking again would send the same content.
    Refused,
}

/// A change the client made to a request the provider refused, before sending it again.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Repair {
    /// Too many images: the oldest history images were dropped (current views kept).
    /// `learned` when no error was needed: an earlier call of the run found the limit.
    ImageLimit {
        images_before: usize,
        images_after: usize,
        dropped_history_steps: Vec<u32>,
        /// The limit the provider named, or the count that was accepted.
        limit: Option<usize>,
        learned: bool,
    },
    /// A parameter the provider does not support: left out (or the token cap renamed to
    /// `replaced_by`) for the rest of the run.
    UnknownParameter {
        param: String,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        replaced_by: Option<String>,
    },
}

/// Where the reply came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CallSource {
    Network,
    /// Replayed from a transcript entry with the same request hash.
    ReplayHash,
    /// Replayed by call order (nth call of this role) because no hash matched.
    ReplayOrder,
    /// Answered from the recording `--reuse` names: the request was byte-identical to the
    /// recorded call at the same position, and no earlier request of the run differed.
    Reused,
}

/// The recorded call a reused one stands for.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ReusedFrom {
    /// The run folder the recording came from, as given to `--reuse`.
    pub run: String,
    /// The call's index in that run's transcripts.jsonl.
    pub call: u64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CallRecord {
    pub request_hash: String,
    pub role: Role,
    pub model: String,
    pub source: CallSource,
    pub attempts: Vec<Attempt>,
    /// Wall time of the whole call, waits included.
    pub latency_ms: u64,
    pub prompt_tokens: Option<u64>,
    pub completion_tokens: Option<u64>,
    /// Prompt tokens the provider served from its prompt cache
    /// (`usage.prompt_tokens_details.cached_tokens`), when it says.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cached_tokens: Option<u64>,
    pub request_bytes: usize,
    pub response_bytes: usize,
    pub image_count: usize,
    /// Message content, or the function arguments of a native tool call.
    pub reply_text: Option<String>,
    /// Function name when the model answered with a native tool call.
    pub tool_name: Option<String>,
    pub finish_reason: Option<String>,
    pub outcome: CallOutcome,
    pub error: Option<String>,
    /// The failure cannot go away by asking again (401, 403, 404, no key): the planner is
    /// unavailable for the rest of the episode. Absent (false) in older transcripts.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub final_failure: bool,
    /// What the client changed after the provider refused the request (in order).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub repairs: Vec<Repair>,
    /// The model answers boxes in pixels of an image this size `[width, height]`; the
    /// reply's `bbox_2d` is scaled to 0..1000 before it is checked (replay does the same).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bbox_image_px: Option<[u32; 2]>,
    /// With source `reused`: the recorded call whose reply (and usage) this is.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reused_from: Option<ReusedFrom>,
}

impl CallRecord {
    /// A record for a call about to be made; the client fills in the rest.
    pub fn start(
        request_hash: String,
        req: &ChatRequest,
        model: &str,
        request_bytes: usize,
    ) -> Self {
        Self {
            request_hash,
            role: req.role,
            model: model.to_string(),
            source: CallSource::Network,
            attempts: Vec::new(),
            latency_ms: 0,
            prompt_tokens: None,
            completion_tokens: None,
            cached_tokens: None,
            request_bytes,
            response_bytes: 0,
            image_count: req.image_count(),
            reply_text: None,
            tool_name: None,
            finish_reason: None,
            outcome: CallOutcome::NotSent,
            error: None,
            final_failure: false,
            repairs: Vec::new(),
            bbox_image_px: None,
            reused_from: None,
        }
    }

    /// Every free-text field (reply, tool name, errors) through `redactor`.
    pub fn redact(&mut self, redactor: &Redactor) {
        redactor.redact_opt(&mut self.reply_text);
        redactor.redact_opt(&mut self.tool_name);
        redactor.redact_opt(&mut self.finish_reason);
        redactor.redact_opt(&mut self.error);
        for a in &mut self.attempts {
            redactor.redact_opt(&mut a.error);
        }
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LlmError {
    #[error("the API key variable `{var}` is not set or empty in the environment")]
    MissingKey { var: String },
    /// Deliberately does not echo the value: it is often the key itself pasted by mistake.
    #[error(
        "api_key_env must be the NAME of an environment variable (letters, digits, `_`), not the key itself"
    )]
    BadKeyVarName,
    #[error("the API key in `{var}` has characters not allowed in an HTTP header")]
    BadKey { var: String },
    #[error("bad base URL `{url}`: {reason}")]
    BadUrl {
        url: String,
        reason: super::wire::EndpointError,
    },
    #[error("cannot start the HTTP client: {0}")]
    Client(String),
    #[error("complete() was called inside an async runtime; call it from a plain thread")]
    InsideAsyncRuntime,
    #[error("cannot connect to {endpoint} after {attempts} attempts: {message}")]
    Connect {
        endpoint: String,
        attempts: usize,
        message: String,
    },
    #[error("no reply from {endpoint} within {timeout_s} s after {attempts} attempts")]
    Timeout {
        endpoint: String,
        attempts: usize,
        timeout_s: f64,
    },
    #[error("HTTP {status} from {endpoint} after {attempts} attempts: {body}")]
    Http {
        endpoint: String,
        status: u16,
        attempts: usize,
        body: String,
    },
    #[error("response body from {endpoint} unreadable after {attempts} attempts: {message}")]
    Body {
        endpoint: String,
        attempts: usize,
        message: String,
    },
    #[error("response from {endpoint} is not a chat completion: {message}")]
    BadResponse { endpoint: String, message: String },
    #[error("refused by the provider's content policy ({endpoint}): {reason}")]
    Refused { endpoint: String, reason: String },
    #[error("request over budget: {0}")]
    Budget(String),
    #[error("replay: {0}")]
    Replay(String),
}

impl LlmError {
    /// Asking again cannot help: the credentials are refused (401, 403), the endpoint does
    /// not exist (404), or the call cannot be made at all (no key, bad URL).
    pub fn is_final(&self) -> bool {
        match self {
            LlmError::Http { status, .. } => matches!(status, 401 | 403 | 404),
            LlmError::MissingKey { .. }
            | LlmError::BadKeyVarName
            | LlmError::BadKey { .. }
            | LlmError::BadUrl { .. }
            | LlmError::Client(_)
            | LlmError::InsideAsyncRuntime => true,
            _ => false,
        }
    }

    pub fn outcome(&self) -> CallOutcome {
        match self {
            LlmError::Connect { .. } => CallOutcome::ConnectError,
            LlmError::Timeout { .. } => CallOutcome::Timeout,
            LlmError::Http { .. } => CallOutcome::HttpError,
            LlmError::Body { .. } => CallOutcome::BodyError,
            LlmError::BadResponse { .. } => CallOutcome::BadResponse,
            LlmError::Refused { .. } => CallOutcome::Refused,
            _ => CallOutcome::NotSent,
        }
    }
}

/// A failed call: the error plus the record of every attempt (kept for the transcript).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{error}")]
pub struct LlmFailure {
    #[source]
    pub error: LlmError,
    pub record: Box<CallRecord>,
}

/// How replayed calls were matched to recorded ones.
#[derive(Debug, Clone, Default, PartialEq, Eq, serde::Serialize)]
pub struct ReplayReport {
    pub by_hash: usize,
    pub by_order: usize,
    pub missing: usize,
}

/// Anything that answers chat requests: the network client or a replayed transcript.
/// The re-ask loop and the host talk to this, so replay runs through the same path.
pub trait ChatBackend {
    fn model(&self) -> &str;
    fn complete(&mut self, req: &ChatRequest) -> Result<CallRecord, LlmFailure>;
    /// How replayed calls were matched; None for backends that do not replay.
    fn replay_report(&self) -> Option<ReplayReport> {
        None
    }
    /// The recorded run whose calls this backend reuses (`--reuse`), if any.
    fn reuse_source(&self) -> Option<&str> {
        None
    }
    /// Finds this backend's API key in text before it is written anywhere.
    fn redactor(&self) -> Redactor {
        Redactor::none()
    }
    /// How `role`'s replies write `bbox_2d`, so its prompt asks for that scale.
    fn bbox_scale(&self, _role: Role) -> super::options::BboxScale {
        super::options::BboxScale::default()
    }
}
