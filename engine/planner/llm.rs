//! The MLLM client: OpenAI-compatible chat completions over reqwest, on one tokio runtime
//! owned by the client. `complete` blocks; callers must not hold the Python GIL while
//! calling it (the host runs it outside `Python::attach`), or every Python tool stalls
//! for the length of the network call.
//!
//! The API key is read from the environment variable *named* in the config at request
//! time; it is never stored in a struct, logged, or written into a record. As a second
//! line of defence any echo of it in server text, in any encoding, is redacted
//! (`secret::Redactor`) before it reaches a record.
//!
//! A call is bounded as a whole: `call_timeout_s` covers every attempt and every wait, so
//! a server that accepts connections and never answers costs one budget per call, not
//! attempts x per-attempt timeout. 401, 403 and 404 are not retried.
//!
//! Some refusals are repaired within the call (`provider_error`): too many images (the
//! oldest history images are dropped, current views kept), a parameter the model does not
//! support (sent again without it, and never again in this run); a content-policy refusal
//! ends the call. Each repair is recorded in the call's record.

use super::availability::DEFAULT_MAX_CONSECUTIVE_FAILURES;
use super::cache::request_hash;
use super::call::{Attempt, CallOutcome, CallRecord, ChatBackend, LlmError, LlmFailure, Repair};
use super::gate::RequestGate;
use super::options::{self, BboxScale, Refused, RequestOptions};
use super::provider_error::{self, ProviderIssue};
use super::request::{ChatRequest, ImageSlot};
use super::roles::{Role, RoleTable};
use super::secret::Redactor;
use super::wire::{self, Completion};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Repairs tried within one call before its refusal is taken as final.
const MAX_REPAIRS_PER_CALL: usize = 4;

/// Sent with every request, so a provider's logs can tell this client apart.
pub const USER_AGENT: &str = concat!("harnessvln/", env!("CARGO_PKG_VERSION"));

/// Characters of an error body kept in records.
const ERROR_BODY_CHARS: usize = 300;

/// A chat completion is text; anything this large is not one.
const MAX_RESPONSE_BYTES: usize = 32 * 1024 * 1024;

/// One day; a longer timeout is a configuration mistake.
const MAX_TIMEOUT_S: f64 = 86_400.0;

/// Default bound on one call, retries and waits included (`--llm-timeout`). Three failed
/// calls against a silent server end an episode in about three minutes.
pub const DEFAULT_CALL_TIMEOUT_S: f64 = 60.0;

/// No attempt is given less than this, however the budget divides.
const MIN_ATTEMPT_TIMEOUT_S: f64 = 0.001;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LlmConfig {
    /// With or without the trailing `/v1`.
    pub base_url: String,
    pub model: String,
    /// NAME of the environment variable holding the key; None for servers without auth
    /// (local vLLM, Ollama, llama.cpp).
    pub api_key_env: Option<String>,
    /// Cap on one attempt, connect to last body byte. An attempt gets the smaller of this
    /// and its share of `call_timeout_s` (see `attempt_timeout_s`).
    pub timeout_s: f64,
    /// Bound on one whole call: every attempt and every wait between them.
    pub call_timeout_s: f64,
    /// Retries after the first attempt, on 429, 5xx, connection errors, timeouts and cut bodies.
    pub max_retries: u32,
    /// Backoff before retry k (0-based) is `backoff_base_ms * 2^k`.
    pub backoff_base_ms: u64,
    /// Cap on any single wait, including a server's Retry-After.
    pub backoff_max_ms: u64,
    /// Re-asks after an invalid reply before the fallback is used.
    pub reask_limit: u32,
    /// Send the caller's tool definitions and read `tool_calls` back.
    pub native_tools: bool,
    pub roles: RoleTable,
    /// Failed calls in a row after which the episode ends as `planner_unavailable`.
    pub max_consecutive_failures: u32,
    /// A role's model where it is not `model`.
    pub role_models: BTreeMap<Role, String>,
    /// A role's request options (response format, reasoning, token field, bbox scale);
    /// an unset one, or a role not listed, uses the default.
    pub role_options: BTreeMap<Role, RequestOptions>,
}

impl LlmConfig {
    /// The timeout of one attempt: an equal share of `call_timeout_s` after the planned
    /// backoff waits (which may take at most half of it), capped by `timeout_s`. With the
    /// defaults (60 s, 3 retries, waits of 0.5, 1 and 2 s) each of 4 attempts gets 14.125 s.
    pub fn attempt_timeout_s(&self) -> f64 {
        let budget_ms = self.call_timeout_s * 1000.0;
        let mut waits_ms = 0.0;
        for k in 0..self.max_retries {
            if waits_ms >= budget_ms / 2.0 {
                break;
            }
            let wait = self
                .backoff_base_ms
                .saturating_mul(1u64 << k.min(20))
                .min(self.backoff_max_ms);
            waits_ms += wait as f64;
        }
        let reserve_ms = waits_ms.min(budget_ms / 2.0);
        let attempts = f64::from(self.max_retries) + 1.0;
        let share_s = (budget_ms - reserve_ms) / attempts / 1000.0;
        share_s.min(self.timeout_s).max(MIN_ATTEMPT_TIMEOUT_S)
    }

    /// The model `role`'s requests go to.
    pub fn model_for(&self, role: Role) -> &str {
        self.role_models.get(&role).unwrap_or(&self.model)
    }

    /// `role`'s request options with their defaults (what is sent).
    pub fn options_for(&self, role: Role) -> RequestOptions {
        self.role_options
            .get(&role)
            .copied()
            .unwrap_or_default()
            .resolved()
    }
}

impl Default for LlmConfig {
    fn default() -> Self {
        Self {
            base_url: "http://127.0.0.1:8000/v1".into(),
            model: "gpt-4o-mini".into(),
            api_key_env: Some("OPENAI_API_KEY".into()),
            timeout_s: 60.0,
            call_timeout_s: DEFAULT_CALL_TIMEOUT_S,
            max_retries: 3,
            backoff_base_ms: 500,
            backoff_max_ms: 30_000,
            reask_limit: 2,
            native_tools: false,
            roles: RoleTable::default(),
            max_consecutive_failures: DEFAULT_MAX_CONSECUTIVE_FAILURES,
            role_models: BTreeMap::new(),
            role_options: BTreeMap::new(),
        }
    }
}

/// Owns one tokio runtime and one connection pool for the whole run.
pub struct LlmClient {
    config: LlmConfig,
    endpoint: String,
    attempt_timeout: Duration,
    call_timeout: Duration,
    http: reqwest::Client,
    runtime: tokio::runtime::Runtime,
    /// Limit on requests shared with other processes (`eval --llm-concurrency/--llm-rpm`).
    gate: Option<RequestGate>,
    /// What the provider taught this run: parameters it refused, per model, and the most
    /// images it takes in one request.
    learned: Mutex<Learned>,
}

#[derive(Debug, Default)]
struct Learned {
    refused: Refused,
    image_cap: Option<usize>,
}

/// A failed send, with what the provider's refusal asks for when it is a known one.
struct SendError {
    error: LlmError,
    issue: Option<ProviderIssue>,
}

impl From<LlmError> for SendError {
    fn from(error: LlmError) -> Self {
        Self { error, issue: None }
    }
}

impl std::fmt::Debug for LlmClient {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LlmClient")
            .field("config", &self.config)
            .field("endpoint", &self.endpoint)
            .finish()
    }
}

/// How one attempt ended.
enum AttemptEnd {
    Done(Completion, usize),
    Retry {
        error: LlmError,
        retry_after_ms: Option<u64>,
    },
    Fatal(LlmError, Option<ProviderIssue>),
}

impl LlmClient {
    pub fn new(config: LlmConfig) -> Result<Self, LlmError> {
        if let Some(var) = &config.api_key_env
            && !is_env_var_name(var)
        {
            return Err(LlmError::BadKeyVarName);
        }
        let endpoint =
            wire::chat_endpoint(&config.base_url).map_err(|reason| LlmError::BadUrl {
                url: config.base_url.clone(),
                reason,
            })?;
        // Bounded above too: Duration::from_secs_f64 panics on overflow.
        for (name, t) in [
            ("timeout_s", config.timeout_s),
            ("call_timeout_s (--llm-timeout)", config.call_timeout_s),
        ] {
            if !(t.is_finite() && t > 0.0 && t <= MAX_TIMEOUT_S) {
                return Err(LlmError::Client(format!(
                    "{name} must be in (0, {MAX_TIMEOUT_S}] seconds, got {t}"
                )));
            }
        }
        if config.max_consecutive_failures == 0 {
            return Err(LlmError::Client(
                "max_consecutive_failures (--llm-max-failures) must be at least 1".into(),
            ));
        }
        let attempt_timeout = Duration::from_secs_f64(config.attempt_timeout_s());
        let call_timeout = Duration::from_secs_f64(config.call_timeout_s);
        // The whole-request timeout is set per attempt (it shrinks as the budget is used).
        let mut builder = reqwest::Client::builder()
            .connect_timeout(attempt_timeout)
            .user_agent(USER_AGENT);
        if wire::is_loopback(&endpoint) {
            builder = builder.no_proxy();
        }
        let http = builder
            .build()
            .map_err(|e| LlmError::Client(e.to_string()))?;
        let runtime = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .map_err(|e| LlmError::Client(format!("tokio runtime: {e}")))?;
        Ok(Self {
            config,
            endpoint,
            attempt_timeout,
            call_timeout,
            http,
            runtime,
            gate: None,
            learned: Mutex::new(Learned::default()),
        })
    }

    /// Every attempt first takes its place under `gate` (time spent waiting there is not
    /// charged to the call's timeout: the endpoint is not slow, we are queueing).
    pub fn with_gate(mut self, gate: RequestGate) -> Self {
        self.gate = Some(gate);
        self
    }

    pub fn config(&self) -> &LlmConfig {
        &self.config
    }

    pub fn endpoint(&self) -> &str {
        &self.endpoint
    }

    /// The request as it will be sent: tools dropped unless native tool calling is on,
    /// so that the hash matches what the server saw.
    pub fn effective_request(&self, req: &ChatRequest) -> ChatRequest {
        let mut r = req.clone();
        if !self.config.native_tools {
            r.tools = None;
        }
        r
    }

    /// Sends `req`, retrying per the config within the call budget and repairing what the
    /// provider refuses (see the module doc); blocks the calling thread. The record holds
    /// no trace of the key in any encoding.
    pub fn complete(&self, req: &ChatRequest) -> Result<CallRecord, LlmFailure> {
        let mut req = self.effective_request(req);
        let model = self.config.model_for(req.role).to_string();
        let opts = self.config.options_for(req.role);
        // The hash is of the request as the harness built it, so a replay finds it.
        let mut record = CallRecord::start(request_hash(&model, &req), &req, &model, 0);
        if tokio::runtime::Handle::try_current().is_ok() {
            return Err(fail(
                record,
                LlmError::InsideAsyncRuntime,
                &Redactor::none(),
            ));
        }
        let key = match self.read_key() {
            Ok(k) => k,
            Err(e) => return Err(fail(record, e, &Redactor::none())),
        };
        let redactor = Redactor::for_key(key.as_deref());
        if let Some(cap) = self.learned().image_cap
            && let Some(r) = drop_history_to(&mut req, cap, Some(cap), true)
        {
            record.repairs.push(r);
        }
        let started = Instant::now();
        let mut deadline = started + self.call_timeout;
        let result = loop {
            let body = self.body(&req, &model, &opts);
            record.request_bytes = body.len();
            record.image_count = req.image_count();
            let sent = self.runtime.block_on(self.send_with_retries(
                &body,
                key.as_deref(),
                &redactor,
                &mut deadline,
                &mut record,
                req.image_count(),
            ));
            match sent {
                Ok(done) => break Ok(done),
                Err(SendError {
                    error,
                    issue: Some(issue),
                }) => match self.repair(&mut req, &model, &opts, issue, &error, &mut record) {
                    Ok(()) => continue,
                    Err(e) => break Err(e),
                },
                Err(e) => break Err(e.error),
            }
        };
        record.latency_ms = elapsed_ms(started);
        match result {
            Ok((c, response_bytes)) => {
                record.response_bytes = response_bytes;
                record.tool_name = c.tool_name;
                record.finish_reason = c.finish_reason;
                record.prompt_tokens = c.prompt_tokens;
                record.completion_tokens = c.completion_tokens;
                record.cached_tokens = c.cached_tokens;
                if provider_error::is_filtered_finish(record.finish_reason.as_deref()) {
                    let error = LlmError::Refused {
                        endpoint: wire::display_endpoint(&self.endpoint),
                        reason: "the reply was stopped by the provider's content filter (finish_reason content_filter)".into(),
                    };
                    return Err(fail(record, error, &redactor));
                }
                record.outcome = CallOutcome::Ok;
                record.reply_text = Some(c.text);
                if opts.bbox_scale() == BboxScale::Pixels
                    && matches!(req.role, Role::Ground | Role::Verify)
                {
                    record.bbox_image_px = current_image_size(&req);
                }
                record.redact(&redactor);
                Ok(record)
            }
            Err(e) => Err(fail(record, e, &redactor)),
        }
    }

    fn learned(&self) -> std::sync::MutexGuard<'_, Learned> {
        // A panic elsewhere cannot leave this half-written: take it as it is.
        self.learned
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    /// The wire body of `req` for `model`: the role's options, less what was refused.
    fn body(&self, req: &ChatRequest, model: &str, opts: &RequestOptions) -> Vec<u8> {
        let mut body = req.to_wire(model);
        options::apply(&mut body, req, model, opts, &self.learned().refused);
        wire::body_bytes(&body)
    }

    /// Changes `req` (or what is sent with it) as the provider's refusal asks, recording
    /// the repair; Err when it cannot be repaired (the refusal stands).
    fn repair(
        &self,
        req: &mut ChatRequest,
        model: &str,
        opts: &RequestOptions,
        issue: ProviderIssue,
        error: &LlmError,
        record: &mut CallRecord,
    ) -> Result<(), LlmError> {
        if record.repairs.len() >= MAX_REPAIRS_PER_CALL {
            return Err(error.clone());
        }
        match issue {
            ProviderIssue::ContentPolicy { reason } => Err(LlmError::Refused {
                endpoint: wire::display_endpoint(&self.endpoint),
                reason: wire::truncate(&reason, ERROR_BODY_CHARS),
            }),
            ProviderIssue::ImageLimit { limit } => {
                let before = req.image_count();
                // Without a number, halve the history each time.
                let history = req
                    .images()
                    .filter(|(_, s)| matches!(s, ImageSlot::History(_)))
                    .count();
                let target = limit.unwrap_or(before - history.div_ceil(2));
                let r = drop_history_to(req, target, limit, false).ok_or_else(|| error.clone())?;
                // Later calls of the run start under the limit (or what was last tried).
                self.learned().image_cap = Some(limit.unwrap_or(req.image_count()));
                record.repairs.push(r);
                Ok(())
            }
            ProviderIssue::UnknownParameter { param } => {
                let mut learned = self.learned();
                // Only what the refused request carried can be left out.
                let mut sent = req.to_wire(model);
                options::apply(&mut sent, req, model, opts, &learned.refused);
                if sent.get(&param).is_none() {
                    return Err(error.clone());
                }
                learned.refused.insert(model, &param);
                let replaced_by = if param == "max_tokens" || param == "max_completion_tokens" {
                    options::token_field(opts, model, &learned.refused).map(str::to_string)
                } else {
                    None
                };
                record
                    .repairs
                    .push(Repair::UnknownParameter { param, replaced_by });
                Ok(())
            }
        }
    }

    fn read_key(&self) -> Result<Option<String>, LlmError> {
        let Some(var) = self.config.api_key_env.as_deref().filter(|v| !v.is_empty()) else {
            return Ok(None);
        };
        match std::env::var(var) {
            Ok(k) if !k.trim().is_empty() => Ok(Some(k.trim().to_string())),
            _ => Err(LlmError::MissingKey {
                var: var.to_string(),
            }),
        }
    }

    /// Attempts until one succeeds, a failure is final, the retries are used up, or the
    /// next wait would run past `deadline`. No attempt outlives the deadline.
    async fn send_with_retries(
        &self,
        body: &[u8],
        key: Option<&str>,
        redactor: &Redactor,
        deadline: &mut Instant,
        record: &mut CallRecord,
        images: usize,
    ) -> Result<(Completion, usize), SendError> {
        let auth = match key {
            Some(k) => {
                let mut v = reqwest::header::HeaderValue::from_str(&format!("Bearer {k}"))
                    .map_err(|_| LlmError::BadKey {
                        var: self.config.api_key_env.clone().unwrap_or_default(),
                    })?;
                v.set_sensitive(true);
                Some(v)
            }
            None => None,
        };
        let mut attempt = 0u32;
        loop {
            // Held until this attempt's response is read (or it failed).
            let pass = match &self.gate {
                Some(g) => {
                    let pass = g.acquire().map_err(|e| LlmError::Client(e.to_string()))?;
                    *deadline += pass.waited;
                    Some(pass)
                }
                None => None,
            };
            let t0 = Instant::now();
            let timeout = self
                .attempt_timeout
                .min(deadline.saturating_duration_since(t0))
                .max(Duration::from_secs_f64(MIN_ATTEMPT_TIMEOUT_S));
            let end = self
                .attempt_once(
                    body,
                    auth.as_ref(),
                    attempt as usize + 1,
                    timeout,
                    redactor,
                    images,
                )
                .await;
            // A request waiting out its backoff is not in flight.
            drop(pass);
            let latency_ms = elapsed_ms(t0);
            match end {
                AttemptEnd::Done(c, n) => {
                    record.attempts.push(Attempt {
                        status: Some(200),
                        error: None,
                        latency_ms,
                        retry_wait_ms: None,
                    });
                    return Ok((c, n));
                }
                AttemptEnd::Fatal(error, issue) => {
                    record.attempts.push(attempt_of(&error, latency_ms, None));
                    return Err(SendError { error, issue });
                }
                AttemptEnd::Retry {
                    error,
                    retry_after_ms,
                } => {
                    let wait = self.wait_ms(attempt, retry_after_ms);
                    let left = deadline.saturating_duration_since(Instant::now());
                    if attempt >= self.config.max_retries || Duration::from_millis(wait) >= left {
                        record.attempts.push(attempt_of(&error, latency_ms, None));
                        return Err(error.into());
                    }
                    record
                        .attempts
                        .push(attempt_of(&error, latency_ms, Some(wait)));
                    tokio::time::sleep(Duration::from_millis(wait)).await;
                    attempt += 1;
                }
            }
        }
    }

    fn wait_ms(&self, attempt: u32, retry_after_ms: Option<u64>) -> u64 {
        let backoff = self
            .config
            .backoff_base_ms
            .saturating_mul(1u64 << attempt.min(20));
        retry_after_ms
            .unwrap_or(backoff)
            .min(self.config.backoff_max_ms)
    }

    /// One HTTP request with `timeout` for all of it. Every message it makes from server
    /// text is redacted before it is cut to length, so a cut never leaves part of a key.
    async fn attempt_once(
        &self,
        body: &[u8],
        auth: Option<&reqwest::header::HeaderValue>,
        attempts: usize,
        timeout: Duration,
        redactor: &Redactor,
        images: usize,
    ) -> AttemptEnd {
        let endpoint = wire::display_endpoint(&self.endpoint);
        let mut rb = self
            .http
            .post(&self.endpoint)
            .timeout(timeout)
            .header(reqwest::header::CONTENT_TYPE, "application/json")
            .body(body.to_vec());
        if let Some(a) = auth {
            rb = rb.header(reqwest::header::AUTHORIZATION, a.clone());
        }
        let transport = |e: reqwest::Error| -> LlmError {
            if e.is_timeout() {
                LlmError::Timeout {
                    endpoint: endpoint.clone(),
                    attempts,
                    // The configured share; the last attempt may get a few ms less.
                    timeout_s: (self.attempt_timeout.as_secs_f64() * 1000.0).round() / 1000.0,
                }
            } else if e.is_connect() {
                LlmError::Connect {
                    endpoint: endpoint.clone(),
                    attempts,
                    message: redactor.redact(&error_chain(&e)),
                }
            } else {
                LlmError::Body {
                    endpoint: endpoint.clone(),
                    attempts,
                    message: redactor.redact(&error_chain(&e)),
                }
            }
        };
        let resp = match rb.send().await {
            Ok(r) => r,
            Err(e) => {
                return AttemptEnd::Retry {
                    error: transport(e),
                    retry_after_ms: None,
                };
            }
        };
        let status = resp.status().as_u16();
        let retry_after_ms = resp
            .headers()
            .get(reqwest::header::RETRY_AFTER)
            .and_then(|v| v.to_str().ok())
            .and_then(|s| s.trim().parse::<f64>().ok())
            .filter(|s| s.is_finite() && *s >= 0.0)
            .map(|s| (s * 1000.0) as u64);
        // Read in chunks so a runaway server cannot make us buffer without bound.
        let mut resp = resp;
        let mut bytes: Vec<u8> = Vec::new();
        loop {
            match resp.chunk().await {
                Ok(Some(chunk)) => {
                    if bytes.len() + chunk.len() > MAX_RESPONSE_BYTES {
                        let message = format!("response larger than {MAX_RESPONSE_BYTES} bytes");
                        return AttemptEnd::Fatal(
                            LlmError::BadResponse { endpoint, message },
                            None,
                        );
                    }
                    bytes.extend_from_slice(&chunk);
                }
                Ok(None) => break,
                Err(e) => {
                    return AttemptEnd::Retry {
                        error: transport(e),
                        retry_after_ms: None,
                    };
                }
            }
        }
        if !(200..300).contains(&status) {
            let full = redactor.redact(&String::from_utf8_lossy(&bytes));
            let issue = provider_error::classify(status, &full, images);
            let text = wire::truncate(&full, ERROR_BODY_CHARS);
            let error = LlmError::Http {
                endpoint,
                status,
                attempts,
                body: text,
            };
            // 401/403/404 and other 4xx are final here; `LlmError::is_final` says which
            // of them also end the episode.
            return if status == 429 || status >= 500 {
                AttemptEnd::Retry {
                    error,
                    retry_after_ms,
                }
            } else {
                AttemptEnd::Fatal(error, issue)
            };
        }
        match wire::parse_completion(&bytes, self.config.native_tools) {
            Ok(c) => AttemptEnd::Done(c, bytes.len()),
            Err(message) => AttemptEnd::Fatal(
                LlmError::BadResponse {
                    endpoint,
                    message: wire::truncate(
                        &redactor.redact(&message.to_string()),
                        ERROR_BODY_CHARS,
                    ),
                },
                None,
            ),
        }
    }
}

impl ChatBackend for LlmClient {
    fn model(&self) -> &str {
        &self.config.model
    }

    fn complete(&mut self, req: &ChatRequest) -> Result<CallRecord, LlmFailure> {
        LlmClient::complete(self, req)
    }

    fn redactor(&self) -> Redactor {
        Redactor::from_env(self.config.api_key_env.as_deref())
    }

    fn bbox_scale(&self, role: Role) -> BboxScale {
        self.config.options_for(role).bbox_scale()
    }
}

/// `[A-Za-z_][A-Za-z0-9_]*`: what a shell can export, and never what a key looks like
/// (keys carry `-`), so a key pasted into `--api-key-env` is refused, not echoed.
pub fn is_env_var_name(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn elapsed_ms(t: Instant) -> u64 {
    t.elapsed().as_millis().min(u64::MAX as u128) as u64
}

/// reqwest's top-level message hides the cause ("error sending request"); keep the chain.
fn error_chain(e: &dyn std::error::Error) -> String {
    let mut s = e.to_string();
    let mut cur = e.source();
    while let Some(c) = cur {
        s.push_str(": ");
        s.push_str(&c.to_string());
        cur = c.source();
    }
    s
}

/// Drops the oldest history images of `req` until it holds at most `target` images (or no
/// history is left); None when there was no history to drop.
fn drop_history_to(
    req: &mut ChatRequest,
    target: usize,
    limit: Option<usize>,
    learned: bool,
) -> Option<Repair> {
    let images_before = req.image_count();
    let mut dropped = Vec::new();
    while req.image_count() > target {
        match super::budget::drop_oldest_history(req) {
            Some((step, _)) => dropped.push(step),
            None => break,
        }
    }
    if dropped.is_empty() {
        return None;
    }
    Some(Repair::ImageLimit {
        images_before,
        images_after: req.image_count(),
        dropped_history_steps: dropped,
        limit,
        learned,
    })
}

/// Width and height of the request's first current view, as sent.
fn current_image_size(req: &ChatRequest) -> Option<[u32; 2]> {
    req.images()
        .find(|(_, s)| *s == ImageSlot::Current)
        .and_then(|(url, _)| crate::jpeg::data_url_size(url))
}

/// An attempt's record; its error text was redacted where it was made (`attempt_once`).
fn attempt_of(e: &LlmError, latency_ms: u64, retry_wait_ms: Option<u64>) -> Attempt {
    let status = match e {
        LlmError::Http { status, .. } => Some(*status),
        LlmError::BadResponse { .. } => Some(200),
        _ => None,
    };
    Attempt {
        status,
        error: Some(e.to_string()),
        latency_ms,
        retry_wait_ms,
    }
}

fn fail(mut record: CallRecord, error: LlmError, redactor: &Redactor) -> LlmFailure {
    record.outcome = error.outcome();
    record.final_failure = error.is_final();
    record.error = Some(error.to_string());
    record.redact(redactor);
    LlmFailure {
        error,
        record: Box::new(record),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn backoff_doubles_and_caps_retry_after() {
        let cfg = LlmConfig {
            backoff_base_ms: 100,
            backoff_max_ms: 1000,
            ..LlmConfig::default()
        };
        let c = LlmClient::new(cfg).expect("client");
        assert_eq!(c.wait_ms(0, None), 100);
        assert_eq!(c.wait_ms(2, None), 400);
        assert_eq!(c.wait_ms(10, None), 1000);
        assert_eq!(c.wait_ms(0, Some(300)), 300);
        assert_eq!(c.wait_ms(0, Some(60_000)), 1000);
    }

    #[test]
    fn bad_config_is_an_error() {
        assert!(matches!(
            LlmClient::new(LlmConfig {
                base_url: "nope".into(),
                ..LlmConfig::default()
            }),
            Err(LlmError::BadUrl { .. })
        ));
        for t in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e30] {
            let cfg = LlmConfig {
                timeout_s: t,
                ..LlmConfig::default()
            };
            assert!(LlmClient::new(cfg).is_err(), "{t}");
        }
    }

    #[test]
    fn a_key_pasted_as_the_variable_name_is_refused_without_echo() {
        let cfg = LlmConfig {
            api_key_env: Some("sk-proj-abc123".into()),
            ..LlmConfig::default()
        };
        let err = LlmClient::new(cfg).expect_err("not a name");
        assert_eq!(err, LlmError::BadKeyVarName);
        assert!(!err.to_string().contains("sk-proj"));
        assert!(is_env_var_name("OPENAI_API_KEY") && is_env_var_name("_K1"));
        assert!(!is_env_var_name("") && !is_env_var_name("1A") && !is_env_var_name("A B"));
    }

    #[test]
    fn attempts_share_the_call_budget() {
        let cfg = LlmConfig::default();
        // (60 s - 0.5 - 1 - 2 s of waits) / 4 attempts.
        assert_eq!(cfg.attempt_timeout_s(), 14.125);
        let worst = 4.0 * cfg.attempt_timeout_s() + 3.5;
        assert!(worst <= cfg.call_timeout_s, "{worst}");
        // timeout_s caps the share.
        let capped = LlmConfig {
            timeout_s: 0.2,
            ..LlmConfig::default()
        };
        assert_eq!(capped.attempt_timeout_s(), 0.2);
        // Waits may take at most half of a small budget.
        let small = LlmConfig {
            call_timeout_s: 2.0,
            max_retries: 3,
            ..LlmConfig::default()
        };
        assert_eq!(small.attempt_timeout_s(), 0.25);
        let one = LlmConfig {
            call_timeout_s: 10.0,
            max_retries: 0,
            ..LlmConfig::default()
        };
        assert_eq!(one.attempt_timeout_s(), 10.0);
        let many = LlmConfig {
            max_retries: u32::MAX,
            ..LlmConfig::default()
        };
        assert!(many.attempt_timeout_s() >= MIN_ATTEMPT_TIMEOUT_S);
    }

    #[test]
    fn call_budget_and_failure_count_are_checked() {
        for t in [0.0, -1.0, f64::NAN, 1e30] {
            let cfg = LlmConfig {
                call_timeout_s: t,
                ..LlmConfig::default()
            };
            let err = LlmClient::new(cfg).expect_err("bad budget").to_string();
            assert!(err.contains("--llm-timeout"), "{err}");
        }
        let cfg = LlmConfig {
            max_consecutive_failures: 0,
            ..LlmConfig::default()
        };
        let err = LlmClient::new(cfg).expect_err("0 failures").to_string();
        assert!(err.contains("--llm-max-failures"), "{err}");
    }

    #[test]
    fn final_errors() {
        let http = |status| LlmError::Http {
            endpoint: "e".into(),
            status,
            attempts: 1,
            body: String::new(),
        };
        for s in [401, 403, 404] {
            assert!(http(s).is_final(), "{s}");
        }
        for s in [400, 413, 429, 500, 503] {
            assert!(!http(s).is_final(), "{s}");
        }
        assert!(LlmError::MissingKey { var: "K".into() }.is_final());
        assert!(
            !LlmError::Timeout {
                endpoint: "e".into(),
                attempts: 4,
                timeout_s: 1.0
            }
            .is_final()
        );
    }
}
