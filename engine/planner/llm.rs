//! The MLLM client: OpenAI-compatible chat completions over reqwest, on one tokio runtime
//! owned by the client. `complete` blocks; callers must not hold the Python GIL while
//! calling it (the host runs it outside `Python::attach`), or every Python tool stalls
//! for the length of the network call.
//!
//! The API key is read from the environment variable *named* in the config at request
//! time; it is never stored in a struct, logged, or written into a record. As a second
//! line of defence any echo of it in server text is redacted.

use super::cache::request_hash;
use super::call::{Attempt, CallOutcome, CallRecord, ChatBackend, LlmError, LlmFailure};
use super::request::ChatRequest;
use super::roles::RoleTable;
use super::wire::{self, Completion};
use serde::{Deserialize, Serialize};
use std::time::{Duration, Instant};

/// Characters of an error body kept in records.
const ERROR_BODY_CHARS: usize = 300;

/// A chat completion is text; anything this large is not one.
const MAX_RESPONSE_BYTES: usize = 32 * 1024 * 1024;

/// One day; a longer per-attempt timeout is a configuration mistake.
const MAX_TIMEOUT_S: f64 = 86_400.0;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LlmConfig {
    /// With or without the trailing `/v1`.
    pub base_url: String,
    pub model: String,
    /// NAME of the environment variable holding the key; None for servers without auth
    /// (local vLLM, Ollama, llama.cpp).
    pub api_key_env: Option<String>,
    /// Per attempt, connect to last body byte.
    pub timeout_s: f64,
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
}

impl Default for LlmConfig {
    fn default() -> Self {
        Self {
            base_url: "http://127.0.0.1:8000/v1".into(),
            model: "gpt-4o-mini".into(),
            api_key_env: Some("OPENAI_API_KEY".into()),
            timeout_s: 60.0,
            max_retries: 3,
            backoff_base_ms: 500,
            backoff_max_ms: 30_000,
            reask_limit: 2,
            native_tools: false,
            roles: RoleTable::default(),
        }
    }
}

/// Owns one tokio runtime and one connection pool for the whole run.
pub struct LlmClient {
    config: LlmConfig,
    endpoint: String,
    http: reqwest::Client,
    runtime: tokio::runtime::Runtime,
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
    Fatal(LlmError),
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
        let t = config.timeout_s;
        if !(t.is_finite() && t > 0.0 && t <= MAX_TIMEOUT_S) {
            return Err(LlmError::Client(format!(
                "timeout_s must be in (0, {MAX_TIMEOUT_S}], got {t}"
            )));
        }
        let timeout = Duration::from_secs_f64(config.timeout_s);
        let mut builder = reqwest::Client::builder()
            .timeout(timeout)
            .connect_timeout(timeout);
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
            http,
            runtime,
        })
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

    /// Sends `req`, retrying per the config; blocks the calling thread (see module doc).
    pub fn complete(&self, req: &ChatRequest) -> Result<CallRecord, LlmFailure> {
        let req = self.effective_request(req);
        let body = serde_json::to_vec(&req.to_wire(&self.config.model)).unwrap_or_default();
        let mut record = CallRecord::start(
            request_hash(&self.config.model, &req),
            &req,
            &self.config.model,
            body.len(),
        );
        if tokio::runtime::Handle::try_current().is_ok() {
            return Err(fail(record, LlmError::InsideAsyncRuntime, None));
        }
        let key = match self.read_key() {
            Ok(k) => k,
            Err(e) => return Err(fail(record, e, None)),
        };
        let started = Instant::now();
        let result =
            self.runtime
                .block_on(self.send_with_retries(&body, key.as_deref(), &mut record));
        record.latency_ms = elapsed_ms(started);
        match result {
            Ok((c, response_bytes)) => {
                record.outcome = CallOutcome::Ok;
                record.response_bytes = response_bytes;
                record.reply_text = Some(redact(c.text, key.as_deref()));
                record.tool_name = c.tool_name;
                record.finish_reason = c.finish_reason;
                record.prompt_tokens = c.prompt_tokens;
                record.completion_tokens = c.completion_tokens;
                Ok(record)
            }
            Err(e) => Err(fail(record, e, key.as_deref())),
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

    async fn send_with_retries(
        &self,
        body: &[u8],
        key: Option<&str>,
        record: &mut CallRecord,
    ) -> Result<(Completion, usize), LlmError> {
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
            let t0 = Instant::now();
            let end = self
                .attempt_once(body, auth.as_ref(), attempt as usize + 1)
                .await;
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
                AttemptEnd::Fatal(e) => {
                    record.attempts.push(attempt_of(&e, latency_ms, None, key));
                    return Err(e);
                }
                AttemptEnd::Retry {
                    error,
                    retry_after_ms,
                } => {
                    if attempt >= self.config.max_retries {
                        record
                            .attempts
                            .push(attempt_of(&error, latency_ms, None, key));
                        return Err(error);
                    }
                    let wait = self.wait_ms(attempt, retry_after_ms);
                    record
                        .attempts
                        .push(attempt_of(&error, latency_ms, Some(wait), key));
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

    async fn attempt_once(
        &self,
        body: &[u8],
        auth: Option<&reqwest::header::HeaderValue>,
        attempts: usize,
    ) -> AttemptEnd {
        let endpoint = wire::display_endpoint(&self.endpoint);
        let mut rb = self
            .http
            .post(&self.endpoint)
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
                    timeout_s: self.config.timeout_s,
                }
            } else if e.is_connect() {
                LlmError::Connect {
                    endpoint: endpoint.clone(),
                    attempts,
                    message: error_chain(&e),
                }
            } else {
                LlmError::Body {
                    endpoint: endpoint.clone(),
                    attempts,
                    message: error_chain(&e),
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
                        return AttemptEnd::Fatal(LlmError::BadResponse { endpoint, message });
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
            let text = wire::truncate(&String::from_utf8_lossy(&bytes), ERROR_BODY_CHARS);
            let error = LlmError::Http {
                endpoint,
                status,
                attempts,
                body: text,
            };
            return if status == 429 || status >= 500 {
                AttemptEnd::Retry {
                    error,
                    retry_after_ms,
                }
            } else {
                AttemptEnd::Fatal(error)
            };
        }
        match wire::parse_completion(&bytes, self.config.native_tools) {
            Ok(c) => AttemptEnd::Done(c, bytes.len()),
            Err(message) => AttemptEnd::Fatal(LlmError::BadResponse { endpoint, message }),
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

fn attempt_of(
    e: &LlmError,
    latency_ms: u64,
    retry_wait_ms: Option<u64>,
    key: Option<&str>,
) -> Attempt {
    let status = match e {
        LlmError::Http { status, .. } => Some(*status),
        LlmError::BadResponse { .. } => Some(200),
        _ => None,
    };
    Attempt {
        status,
        error: Some(redact(e.to_string(), key)),
        latency_ms,
        retry_wait_ms,
    }
}

fn fail(mut record: CallRecord, error: LlmError, key: Option<&str>) -> LlmFailure {
    let error = redact_error(error, key);
    record.outcome = error.outcome();
    record.error = Some(error.to_string());
    LlmFailure {
        error,
        record: Box::new(record),
    }
}

/// Replaces any occurrence of the key (a server may echo headers back) in recorded text.
pub(crate) fn redact(text: String, key: Option<&str>) -> String {
    match key {
        Some(k) if k.len() >= 4 && text.contains(k) => text.replace(k, "[redacted]"),
        _ => text,
    }
}

fn redact_error(e: LlmError, key: Option<&str>) -> LlmError {
    match e {
        LlmError::Http {
            endpoint,
            status,
            attempts,
            body,
        } => LlmError::Http {
            endpoint,
            status,
            attempts,
            body: redact(body, key),
        },
        LlmError::Connect {
            endpoint,
            attempts,
            message,
        } => LlmError::Connect {
            endpoint,
            attempts,
            message: redact(message, key),
        },
        LlmError::Body {
            endpoint,
            attempts,
            message,
        } => LlmError::Body {
            endpoint,
            attempts,
            message: redact(message, key),
        },
        LlmError::BadResponse { endpoint, message } => LlmError::BadResponse {
            endpoint,
            message: redact(message, key),
        },
        other => other,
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
    fn redaction() {
        assert_eq!(
            redact("a sk-123456 b".into(), Some("sk-123456")),
            "a [redacted] b"
        );
        assert_eq!(redact("abc".into(), None), "abc");
    }
}
