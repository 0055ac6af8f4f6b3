//! The OpenAI-compatible wire edges: where to POST and how to read a completion.
//! Servers differ (OpenAI, vLLM, Ollama, llama.cpp, DashScope compatible mode), so both
//! are lenient in the ways those servers actually differ.

use serde::ser::{Serialize, SerializeMap, SerializeSeq, Serializer};
use serde_json::{Map, Value};

/// Why a base URL gives no chat endpoint; the caller names the URL.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum EndpointError {
    #[error("empty")]
    Empty,
    /// The URL parser's reason.
    #[error("{0}")]
    Unparsable(String),
    #[error("scheme `{0}` is not http or https")]
    Scheme(String),
    #[error("no host")]
    NoHost,
}

/// Why a response body is not a chat completion; the caller names the endpoint.
#[derive(Debug, thiserror::Error)]
pub enum CompletionError {
    #[error("body is not JSON: {0}")]
    NotJson(serde_json::Error),
    /// Not cut here: the caller redacts the key first, then cuts to length.
    #[error("server reported an error: {0}")]
    Server(Value),
    #[error("no choices[0] in the response")]
    NoChoice,
    #[error("no choices[0].message in the response")]
    NoMessage,
    #[error("tool_calls[0] has no function")]
    NoFunction,
    #[error("choices[0].message has no content")]
    NoContent,
    #[error("choices[0].message.content is {0}, not text")]
    NotText(Value),
}

/// `.../chat/completions` for a base URL given with or without its version segment:
/// `http://h:8000` and `http://h:8000/v1` both give `http://h:8000/v1/chat/completions`;
/// a base ending in another version (`/api/paas/v4`) or in `/chat/completions` is kept.
pub fn chat_endpoint(base_url: &str) -> Result<String, EndpointError> {
    let base = base_url.trim().trim_end_matches('/');
    if base.is_empty() {
        return Err(EndpointError::Empty);
    }
    let url = reqwest::Url::parse(base).map_err(|e| EndpointError::Unparsable(e.to_string()))?;
    if url.scheme() != "http" && url.scheme() != "https" {
        return Err(EndpointError::Scheme(url.scheme().to_string()));
    }
    if url.host_str().is_none() {
        return Err(EndpointError::NoHost);
    }
    if base.ends_with("/chat/completions") {
        return Ok(base.to_string());
    }
    let last = base.rsplit('/').next().unwrap_or("");
    let is_version =
        last.len() > 1 && last.starts_with('v') && last[1..].chars().all(|c| c.is_ascii_digit());
    Ok(if is_version {
        format!("{base}/chat/completions")
    } else {
        format!("{base}/v1/chat/completions")
    })
}

/// The endpoint without query or credentials, for error messages.
pub fn display_endpoint(endpoint: &str) -> String {
    match reqwest::Url::parse(endpoint) {
        Ok(mut u) => {
            u.set_query(None);
            let _ = u.set_username("");
            let _ = u.set_password(None);
            u.to_string()
        }
        Err(_) => "<endpoint>".into(),
    }
}

/// Loopback servers (local vLLM, Ollama, llama.cpp, tests) must not go through a proxy.
pub fn is_loopback(endpoint: &str) -> bool {
    let Ok(url) = reqwest::Url::parse(endpoint) else {
        return false;
    };
    let Some(host) = url.host_str() else {
        return false;
    };
    let host = host.trim_start_matches('[').trim_end_matches(']');
    host.eq_ignore_ascii_case("localhost")
        || host
            .parse::<std::net::IpAddr>()
            .is_ok_and(|ip| ip.is_loopback())
}

/// The bytes of a request body as sent. Structured outputs are generated in the order of
/// the schema's properties, but a `serde_json::Map` iterates in sorted order (the crate is
/// built without `preserve_order`, and the records keep sorted keys). So here, and only
/// here, an object's `properties` go out in the order of its sibling `required` array,
/// which lists the intended order (strict mode requires every property there); the
/// properties it does not list follow in map order. Everything else is as `to_vec` writes it.
pub fn body_bytes(body: &Value) -> Vec<u8> {
    serde_json::to_vec(&InSchemaOrder(body)).unwrap_or_default()
}

struct InSchemaOrder<'a>(&'a Value);

/// `properties` listed by `required` first.
struct Properties<'a> {
    props: &'a Map<String, Value>,
    order: &'a [Value],
}

impl Serialize for InSchemaOrder<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self.0 {
            Value::Object(map) => {
                let order = map.get("required").and_then(Value::as_array);
                let mut out = s.serialize_map(Some(map.len()))?;
                for (k, v) in map {
                    match (k.as_str(), v, order) {
                        ("properties", Value::Object(props), Some(order)) => {
                            out.serialize_entry(k, &Properties { props, order })?
                        }
                        _ => out.serialize_entry(k, &InSchemaOrder(v))?,
                    }
                }
                out.end()
            }
            Value::Array(items) => {
                let mut out = s.serialize_seq(Some(items.len()))?;
                for v in items {
                    out.serialize_element(&InSchemaOrder(v))?;
                }
                out.end()
            }
            scalar => scalar.serialize(s),
        }
    }
}

impl Serialize for Properties<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let listed: Vec<&str> = self
            .order
            .iter()
            .filter_map(Value::as_str)
            .filter(|k| self.props.contains_key(*k))
            .collect();
        let mut out = s.serialize_map(Some(self.props.len()))?;
        for k in &listed {
            if let Some(v) = self.props.get(*k) {
                out.serialize_entry(k, &InSchemaOrder(v))?;
            }
        }
        for (k, v) in self.props {
            if !listed.contains(&k.as_str()) {
                out.serialize_entry(k, &InSchemaOrder(v))?;
            }
        }
        out.end()
    }
}

/// What a completion carried.
#[derive(Debug, Clone, PartialEq)]
pub struct Completion {
    pub text: String,
    pub tool_name: Option<String>,
    pub finish_reason: Option<String>,
    pub prompt_tokens: Option<u64>,
    pub completion_tokens: Option<u64>,
    /// `usage.prompt_tokens_details.cached_tokens`: prompt tokens read from the cache.
    pub cached_tokens: Option<u64>,
}

/// Reads `choices[0].message`: the first tool call's arguments when `native_tools` is on
/// and the model made one, else the content (a string, or an array of text parts).
pub fn parse_completion(body: &[u8], native_tools: bool) -> Result<Completion, CompletionError> {
    let v: Value = serde_json::from_slice(body).map_err(CompletionError::NotJson)?;
    if let Some(err) = v.get("error") {
        return Err(CompletionError::Server(err.clone()));
    }
    let choice = v
        .get("choices")
        .and_then(Value::as_array)
        .and_then(|c| c.first())
        .ok_or(CompletionError::NoChoice)?;
    let message = choice.get("message").ok_or(CompletionError::NoMessage)?;
    let finish_reason = choice
        .get("finish_reason")
        .and_then(Value::as_str)
        .map(str::to_string);
    let usage = v.get("usage");
    let tokens = |k: &str| usage.and_then(|u| u.get(k)).and_then(Value::as_u64);
    let mut out = Completion {
        text: String::new(),
        tool_name: None,
        finish_reason,
        prompt_tokens: tokens("prompt_tokens"),
        completion_tokens: tokens("completion_tokens"),
        cached_tokens: usage
            .and_then(|u| u.pointer("/prompt_tokens_details/cached_tokens"))
            .and_then(Value::as_u64),
    };
    // A filtered reply may carry no content at all; the caller records the refusal.
    if super::provider_error::is_filtered_finish(out.finish_reason.as_deref())
        && message.get("content").is_none_or(Value::is_null)
    {
        return Ok(out);
    }
    if native_tools
        && let Some(call) = message
            .get("tool_calls")
            .and_then(Value::as_array)
            .and_then(|c| c.first())
    {
        let function = call.get("function").ok_or(CompletionError::NoFunction)?;
        out.tool_name = function
            .get("name")
            .and_then(Value::as_str)
            .map(str::to_string);
        out.text = match function.get("arguments") {
            Some(Value::String(s)) => s.clone(),
            // Some servers send the arguments as an object rather than a JSON string.
            Some(other) => other.to_string(),
            None => "{}".to_string(),
        };
        return Ok(out);
    }
    out.text = match message.get("content") {
        Some(Value::String(s)) => s.clone(),
        Some(Value::Array(parts)) => parts
            .iter()
            .filter_map(|p| p.get("text").and_then(Value::as_str))
            .collect::<Vec<_>>()
            .join(""),
        Some(Value::Null) | None => return Err(CompletionError::NoContent),
        Some(other) => return Err(CompletionError::NotText(other.clone())),
    };
    Ok(out)
}

pub fn truncate(s: &str, max_chars: usize) -> String {
    if s.chars().count() <= max_chars {
        return s.to_string();
    }
    let mut t: String = s.chars().take(max_chars).collect();
    t.push_str("...");
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schema_properties_go_out_in_required_order() {
        let body = serde_json::json!({"model": "m", "response_format": {"schema": {
            "type": "object", "required": ["zeta", "alpha", "mid"],
            "properties": {"alpha": {"type": "string"}, "mid": {"type": "object",
                "required": ["b", "a"], "properties": {"a": 1, "b": 2, "c": 3}},
                "zeta": {"type": "boolean"}, "extra": true}}}});
        let text = String::from_utf8(body_bytes(&body)).expect("utf-8");
        let at = |k: &str| text.find(&format!("\"{k}\":")).expect(k);
        assert!(at("zeta") < at("alpha") && at("alpha") < at("mid") && at("mid") < at("extra"));
        assert!(at("b") < at("a") && at("a") < at("c"), "{text}");
        // The same JSON value, byte for byte as long.
        let back: Value = serde_json::from_str(&text).expect("json");
        assert_eq!(back, body);
        assert_eq!(text.len(), body.to_string().len());
    }

    #[test]
    fn endpoints() {
        let want = "http://h:8000/v1/chat/completions";
        assert_eq!(chat_endpoint("http://h:8000").as_deref(), Ok(want));
        assert_eq!(chat_endpoint("http://h:8000/").as_deref(), Ok(want));
        assert_eq!(chat_endpoint("http://h:8000/v1").as_deref(), Ok(want));
        assert_eq!(chat_endpoint("http://h:8000/v1/").as_deref(), Ok(want));
        assert_eq!(chat_endpoint(want).as_deref(), Ok(want));
        assert_eq!(
            chat_endpoint("https://dashscope.aliyuncs.com/compatible-mode/v1").as_deref(),
            Ok("https://dashscope.aliyuncs.com/compatible-mode/v1/chat/completions")
        );
        assert_eq!(
            chat_endpoint("http://localhost:11434").as_deref(),
            Ok("http://localhost:11434/v1/chat/completions")
        );
        assert!(chat_endpoint("").is_err());
        assert!(chat_endpoint("ftp://x").is_err());
        assert!(chat_endpoint("not a url").is_err());
    }

    #[test]
    fn loopback_detection() {
        assert!(is_loopback("http://127.0.0.1:9/v1"));
        assert!(is_loopback("http://localhost/v1"));
        assert!(is_loopback("http://[::1]:80/"));
        assert!(!is_loopback("https://api.openai.com/v1"));
    }

    #[test]
    fn parses_content_usage_and_tool_calls() {
        let body = br#"{"choices":[{"message":{"role":"assistant","content":"hi"},"finish_reason":"stop"}],
                        "usage":{"prompt_tokens":12,"completion_tokens":3}}"#;
        let c = parse_completion(body, false).expect("parse");
        assert_eq!(
            (
                c.text.as_str(),
                c.prompt_tokens,
                c.completion_tokens,
                c.cached_tokens
            ),
            ("hi", Some(12), Some(3), None)
        );
        let cached = br#"{"choices":[{"message":{"content":"hi"}}],
                          "usage":{"prompt_tokens":12,"completion_tokens":3,"prompt_tokens_details":{"cached_tokens":8}}}"#;
        assert_eq!(
            parse_completion(cached, false)
                .expect("parse")
                .cached_tokens,
            Some(8)
        );
        let filtered =
            br#"{"choices":[{"message":{"content":null},"finish_reason":"content_filter"}]}"#;
        let c = parse_completion(filtered, false).expect("a filtered reply is a completion");
        assert_eq!(c.finish_reason.as_deref(), Some("content_filter"));
        let body = br#"{"choices":[{"message":{"content":null,"tool_calls":[{"type":"function",
                        "function":{"name":"observe","arguments":"{\"a\":1}"}}]}}]}"#;
        let c = parse_completion(body, true).expect("parse");
        assert_eq!(
            (c.text.as_str(), c.tool_name.as_deref()),
            (r#"{"a":1}"#, Some("observe"))
        );
        assert!(
            parse_completion(body, false).is_err(),
            "tool calls ignored when native tools are off"
        );
        let parts = br#"{"choices":[{"message":{"content":[{"type":"text","text":"a"},{"type":"text","text":"b"}]}}]}"#;
        assert_eq!(parse_completion(parts, false).expect("parts").text, "ab");
        assert!(parse_completion(b"<html>", false).is_err());
        assert!(parse_completion(br#"{"choices":[]}"#, false).is_err());
        assert!(parse_completion(br#"{"error":{"message":"bad"}}"#, false).is_err());
    }
}
