//! Reading a provider's refusal: which 4xx bodies (and completions) say something the
//! client can repair or must take as final. Providers word these differently (OpenAI,
//! Azure, vLLM, DashScope); each check looks for the words they share, in lower case.

use serde_json::Value;

use super::options::OPTIONAL_PARAMS;

/// What a refused request asks of the client.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ProviderIssue {
    /// Too many images in one request; `limit` when the message names it.
    ImageLimit { limit: Option<usize> },
    /// A body field the provider does not know or support for this model.
    UnknownParameter { param: String },
    /// The provider's content-safety system refused the request or the reply.
    ContentPolicy { reason: String },
}

/// The message of an error body: `error.message`, `message`, `detail`, or the text itself.
fn message_of(body: &str) -> (String, Option<Value>) {
    let v: Option<Value> = serde_json::from_str(body).ok();
    let msg = v
        .as_ref()
        .and_then(|v| {
            let e = v.get("error").unwrap_or(v);
            e.get("message")
                .or_else(|| e.get("detail"))
                .and_then(Value::as_str)
                .map(str::to_string)
                .or_else(|| e.as_str().map(str::to_string))
        })
        .unwrap_or_else(|| body.to_string());
    (msg, v)
}

fn code_of(v: Option<&Value>) -> String {
    v.and_then(|v| v.get("error"))
        .and_then(|e| e.get("code").or_else(|| e.get("type")))
        .and_then(Value::as_str)
        .unwrap_or("")
        .to_ascii_lowercase()
}

/// Classifies a 4xx answer with body `body`; None when it is none of the known issues.
/// `sent_images` is how many images the refused request carried (a number in the message
/// below it is taken as the limit).
pub fn classify(status: u16, body: &str, sent_images: usize) -> Option<ProviderIssue> {
    if !matches!(status, 400 | 413 | 422) {
        return None;
    }
    let (message, json) = message_of(body);
    let lower = message.to_ascii_lowercase();
    let code = code_of(json.as_ref());
    if is_content_policy(&lower, &code) {
        return Some(ProviderIssue::ContentPolicy {
            reason: message.trim().to_string(),
        });
    }
    if is_image_limit(&lower) {
        return Some(ProviderIssue::ImageLimit {
            limit: limit_in(&lower, sent_images),
        });
    }
    unknown_parameter(&lower, json.as_ref(), &code)
        .map(|param| ProviderIssue::UnknownParameter { param })
}

fn is_content_policy(lower: &str, code: &str) -> bool {
    matches!(
        code,
        "content_filter" | "content_policy_violation" | "data_inspection_failed"
    ) || [
        "content policy",
        "content management policy",
        "content_filter",
        "safety system",
        "inappropriate content",
    ]
    .iter()
    .any(|w| lower.contains(w))
}

fn is_image_limit(lower: &str) -> bool {
    if !lower.contains("image") {
        return false;
    }
    // An image too big is not one too many.
    if [
        "size",
        "resolution",
        "dimension",
        "pixel",
        "bytes",
        "too large",
    ]
    .iter()
    .any(|w| lower.contains(w))
    {
        return false;
    }
    [
        "too many image",
        "image limit",
        "images limit",
        "at most",
        "maximum number",
        "max number",
        "exceed",
        "up to",
    ]
    .iter()
    .any(|w| lower.contains(w))
}

/// The largest number in the message below the images sent: "at most 8 image(s)",
/// "Too many images: 12 > 10".
fn limit_in(lower: &str, sent_images: usize) -> Option<usize> {
    lower
        .split(|c: char| !c.is_ascii_digit())
        .filter_map(|t| t.parse::<usize>().ok())
        .filter(|n| *n < sent_images)
        .max()
}

/// The refused parameter: `error.param` when the provider names it, else the first of ours
/// the message names, provided the message says it is unknown or unsupported.
fn unknown_parameter(lower: &str, json: Option<&Value>, code: &str) -> Option<String> {
    let says_unknown = matches!(
        code,
        "unsupported_parameter" | "unknown_parameter" | "unsupported_value"
    ) || [
        "unsupported",
        "not supported",
        "does not support",
        "unknown",
        "unrecognized",
        "unrecognised",
        "extra inputs are not permitted",
        "extra_forbidden",
        "unexpected keyword",
        "not allowed",
        "invalid parameter",
    ]
    .iter()
    .any(|w| lower.contains(w));
    if !says_unknown {
        return None;
    }
    let named = json
        .and_then(|v| v.get("error"))
        .and_then(|e| e.get("param"))
        .and_then(Value::as_str)
        .filter(|p| OPTIONAL_PARAMS.contains(p));
    if let Some(p) = named {
        return Some(p.to_string());
    }
    // The earliest mention wins; `max_completion_tokens` is not read as `max_tokens`
    // (a message may suggest the other name: "use 'max_completion_tokens' instead").
    OPTIONAL_PARAMS
        .iter()
        .filter_map(|p| first_word_at(lower, p).map(|i| (i, *p)))
        .min()
        .map(|(_, p)| p.to_string())
}

/// Where `word` first occurs as a whole identifier (not inside a longer one).
fn first_word_at(text: &str, word: &str) -> Option<usize> {
    let is_ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
    let mut from = 0;
    while let Some(i) = text[from..].find(word) {
        let at = from + i;
        let before = text[..at].chars().next_back();
        let after = text[at + word.len()..].chars().next();
        if !before.is_some_and(is_ident) && !after.is_some_and(is_ident) {
            return Some(at);
        }
        from = at + word.len();
    }
    None
}

/// A completion the provider's filter stopped (`finish_reason: content_filter`).
pub fn is_filtered_finish(finish_reason: Option<&str>) -> bool {
    finish_reason.is_some_and(|f| f.eq_ignore_ascii_case("content_filter"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn image_limits_as_providers_word_them() {
        let vllm = r#"{"object":"error","message":"At most 8 image(s) may be provided in one request.","type":"BadRequestError","code":400}"#;
        assert_eq!(
            classify(400, vllm, 20),
            Some(ProviderIssue::ImageLimit { limit: Some(8) })
        );
        let other = r#"{"error":{"message":"Too many images: 12 > 10"}}"#;
        assert_eq!(
            classify(400, other, 12),
            Some(ProviderIssue::ImageLimit { limit: Some(10) })
        );
        let vague = r#"{"error":{"message":"request exceeds the image limit"}}"#;
        assert_eq!(
            classify(400, vague, 5),
            Some(ProviderIssue::ImageLimit { limit: None })
        );
        let size = r#"{"error":{"message":"image size exceeds the limit of 20 MB"}}"#;
        assert_eq!(classify(400, size, 5), None, "too big is not too many");
        assert_eq!(classify(500, vllm, 20), None);
    }

    #[test]
    fn unknown_parameters_by_param_field_or_message() {
        let openai = r#"{"error":{"message":"Unsupported parameter: 'max_tokens' is not supported with this model. Use 'max_completion_tokens' instead.","type":"invalid_request_error","param":"max_tokens","code":"unsupported_parameter"}}"#;
        assert_eq!(
            classify(400, openai, 0),
            Some(ProviderIssue::UnknownParameter {
                param: "max_tokens".into()
            })
        );
        let azure =
            r#"{"error":{"message":"Unrecognized request argument supplied: reasoning_effort"}}"#;
        assert_eq!(
            classify(400, azure, 0),
            Some(ProviderIssue::UnknownParameter {
                param: "reasoning_effort".into()
            })
        );
        let pydantic =
            r#"{"detail":[{"type":"extra_forbidden","loc":["body","enable_thinking"]}]}"#;
        assert_eq!(
            classify(422, pydantic, 0),
            Some(ProviderIssue::UnknownParameter {
                param: "enable_thinking".into()
            })
        );
        let ours_not_named = r#"{"error":{"message":"Unknown parameter: 'logit_bias'"}}"#;
        assert_eq!(classify(400, ours_not_named, 0), None);
        let plain = r#"{"error":{"message":"messages must not be empty"}}"#;
        assert_eq!(classify(400, plain, 0), None);
    }

    #[test]
    fn content_policy_refusals() {
        let azure = r#"{"error":{"code":"content_filter","message":"The response was filtered due to the prompt triggering Azure OpenAI's content management policy."}}"#;
        assert!(matches!(
            classify(400, azure, 3),
            Some(ProviderIssue::ContentPolicy { reason }) if reason.contains("content management policy")
        ));
        assert!(is_filtered_finish(Some("content_filter")));
        assert!(!is_filtered_finish(Some("stop")));
    }
}
