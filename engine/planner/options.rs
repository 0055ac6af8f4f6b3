//! Per-model request options: what a provider needs beyond the chat-completions basics
//! (structured output, reasoning control, the name of the token cap) and how its boxes are
//! scaled. `apply` writes them into a wire body, leaving out what the provider refused
//! earlier in the run (`Refused`).

use std::collections::BTreeSet;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

use super::request::ChatRequest;

/// `response_format` of a request.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ResponseFormat {
    /// Not sent; the prompt asks for JSON and the reply parser finds it.
    #[default]
    None,
    /// `{"type": "json_object"}`: any JSON object.
    JsonObject,
    /// `{"type": "json_schema", "strict": true}` with the role's reply schema.
    JsonSchema,
}

/// `reasoning_effort` of reasoning models.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ReasoningEffort {
    None,
    Minimal,
    Low,
    Medium,
    High,
}

impl ReasoningEffort {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Minimal => "minimal",
            Self::Low => "low",
            Self::Medium => "medium",
            Self::High => "high",
        }
    }
}

/// Which body field carries the reply token cap: `max_tokens` (most servers) or
/// `max_completion_tokens` (OpenAI's reasoning models refuse `max_tokens`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum MaxTokensField {
    #[default]
    MaxTokens,
    MaxCompletionTokens,
}

impl MaxTokensField {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::MaxTokens => "max_tokens",
            Self::MaxCompletionTokens => "max_completion_tokens",
        }
    }

    pub fn other(self) -> Self {
        match self {
            Self::MaxTokens => Self::MaxCompletionTokens,
            Self::MaxCompletionTokens => Self::MaxTokens,
        }
    }
}

/// The coordinates of `bbox_2d` in a model's replies.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum BboxScale {
    /// 0..1000 of the image's width and height (what the harness uses).
    #[default]
    #[serde(rename = "normalized_1000")]
    Normalized1000,
    /// Pixels of the image as sent; scaled to 0..1000 before the reply is checked.
    Pixels,
}

/// A role's request options, one struct wherever they are set: a scenario's or a
/// `--planner-config` file's `planner:` block and each of its `roles:` (flattened into both,
/// same keys), and the client's per-role table. Each unset one is the level above's, then
/// the default (`resolved`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct RequestOptions {
    /// llm: `none` | `json_object` | `json_schema` (strict, from the role's reply schema).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub response_format: Option<ResponseFormat>,
    /// llm: `reasoning_effort` sent to reasoning models (none | minimal | low | medium | high).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reasoning_effort: Option<ReasoningEffort>,
    /// llm: thinking on or off for Qwen-style servers (`enable_thinking`).
    // Sent as `enable_thinking` and `chat_template_kwargs.enable_thinking` (DashScope, vLLM,
    // SGLang).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub enable_thinking: Option<bool>,
    /// llm: the body field of the reply token cap: `max_tokens` | `max_completion_tokens`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_tokens_field: Option<MaxTokensField>,
    /// llm: how the model writes `bbox_2d`: `normalized_1000` (0..1000) | `pixels` (of the
    /// image sent; scaled to 0..1000 before the reply is checked).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bbox_scale: Option<BboxScale>,
}

impl RequestOptions {
    /// The keys, as a planner block spells them.
    pub const FIELDS: [&'static str; 5] = [
        "response_format",
        "reasoning_effort",
        "enable_thinking",
        "max_tokens_field",
        "bbox_scale",
    ];

    /// `self` with `below`'s values where `self` has none.
    pub fn or(self, below: RequestOptions) -> RequestOptions {
        RequestOptions {
            response_format: self.response_format.or(below.response_format),
            reasoning_effort: self.reasoning_effort.or(below.reasoning_effort),
            enable_thinking: self.enable_thinking.or(below.enable_thinking),
            max_tokens_field: self.max_tokens_field.or(below.max_tokens_field),
            bbox_scale: self.bbox_scale.or(below.bbox_scale),
        }
    }

    /// Every option that has a default set to it (what is sent, as run.json records it);
    /// `reasoning_effort` and `enable_thinking` stay unset unless given (then not sent).
    pub fn resolved(self) -> RequestOptions {
        RequestOptions {
            response_format: Some(self.response_format()),
            max_tokens_field: Some(self.max_tokens_field()),
            bbox_scale: Some(self.bbox_scale()),
            ..self
        }
    }

    pub fn response_format(&self) -> ResponseFormat {
        self.response_format.unwrap_or_default()
    }

    pub fn max_tokens_field(&self) -> MaxTokensField {
        self.max_tokens_field.unwrap_or_default()
    }

    pub fn bbox_scale(&self) -> BboxScale {
        self.bbox_scale.unwrap_or_default()
    }

    /// Reads the value of option `field` off `map` (a planner block being deserialized key
    /// by key); false when `field` is not an option.
    pub fn read_field<'de, A: serde::de::MapAccess<'de>>(
        &mut self,
        field: &str,
        map: &mut A,
    ) -> Result<bool, A::Error> {
        match field {
            "response_format" => self.response_format = map.next_value()?,
            "reasoning_effort" => self.reasoning_effort = map.next_value()?,
            "enable_thinking" => self.enable_thinking = map.next_value()?,
            "max_tokens_field" => self.max_tokens_field = map.next_value()?,
            "bbox_scale" => self.bbox_scale = map.next_value()?,
            _ => return Ok(false),
        }
        Ok(true)
    }
}

/// The body fields a provider may refuse as unknown or unsupported; each can be left out
/// (or, for the token cap, renamed) and the request sent again.
pub const OPTIONAL_PARAMS: [&str; 7] = [
    "response_format",
    "reasoning_effort",
    "enable_thinking",
    "chat_template_kwargs",
    "temperature",
    "max_tokens",
    "max_completion_tokens",
];

/// Parameters a provider refused during this run, per model: they are no longer sent.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Refused {
    params: BTreeSet<(String, String)>,
}

impl Refused {
    pub fn insert(&mut self, model: &str, param: &str) -> bool {
        self.params.insert((model.to_string(), param.to_string()))
    }

    pub fn contains(&self, model: &str, param: &str) -> bool {
        self.params
            .contains(&(model.to_string(), param.to_string()))
    }
}

/// The token cap field to use for `model`: the configured one unless the provider refused
/// it and not the other.
pub fn token_field(
    options: &RequestOptions,
    model: &str,
    refused: &Refused,
) -> Option<&'static str> {
    let want = options.max_tokens_field();
    for f in [want, want.other()] {
        if !refused.contains(model, f.as_str()) {
            return Some(f.as_str());
        }
    }
    None
}

/// Writes `options` into `body` (from `req.to_wire`) for `req` to `model`, leaving out the
/// parameters in `refused`. A strict schema's `action` is one of `req.action_ids`.
pub fn apply(
    body: &mut Value,
    req: &ChatRequest,
    model: &str,
    options: &RequestOptions,
    refused: &Refused,
) {
    let Some(obj) = body.as_object_mut() else {
        return;
    };
    let cap = obj.remove("max_tokens");
    if let (Some(cap), Some(field)) = (cap, token_field(options, model, refused)) {
        obj.insert(field.to_string(), cap);
    }
    let sendable = |p: &str| !refused.contains(model, p);
    if !sendable("temperature") {
        obj.remove("temperature");
    }
    if sendable("response_format") {
        match options.response_format() {
            ResponseFormat::None => {}
            ResponseFormat::JsonObject => {
                obj.insert("response_format".into(), json!({"type": "json_object"}));
            }
            ResponseFormat::JsonSchema => {
                let schema = json!({
                    "name": format!("{}_reply", req.role),
                    "strict": true,
                    "schema": super::schema::strict_json_schema(req.role, req.action_ids.as_deref()),
                });
                obj.insert(
                    "response_format".into(),
                    json!({"type": "json_schema", "json_schema": schema}),
                );
            }
        }
    }
    if let Some(effort) = options.reasoning_effort
        && sendable("reasoning_effort")
    {
        obj.insert("reasoning_effort".into(), json!(effort.as_str()));
    }
    if let Some(on) = options.enable_thinking {
        if sendable("enable_thinking") {
            obj.insert("enable_thinking".into(), json!(on));
        }
        if sendable("chat_template_kwargs") {
            obj.insert(
                "chat_template_kwargs".into(),
                json!({"enable_thinking": on}),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::roles::{Role, RoleTable};

    fn req(role: Role) -> ChatRequest {
        ChatRequest::new(role, RoleTable::default().get(role), "sys", vec![])
    }

    fn body() -> Value {
        json!({"model": "m", "messages": [], "temperature": 0.7, "max_tokens": 100, "stream": false})
    }

    #[test]
    fn defaults_leave_the_body_as_it_was() {
        let mut b = body();
        apply(
            &mut b,
            &req(Role::Plan),
            "m",
            &RequestOptions::default(),
            &Refused::default(),
        );
        assert_eq!(b, body());
    }

    #[test]
    fn options_reach_the_body_and_refused_ones_do_not() {
        let opts = RequestOptions {
            response_format: Some(ResponseFormat::JsonSchema),
            reasoning_effort: Some(ReasoningEffort::Low),
            enable_thinking: Some(false),
            max_tokens_field: Some(MaxTokensField::MaxCompletionTokens),
            bbox_scale: Some(BboxScale::Pixels),
        };
        let mut b = body();
        apply(&mut b, &req(Role::Ground), "m", &opts, &Refused::default());
        assert_eq!(b["max_completion_tokens"], 100);
        assert!(b.get("max_tokens").is_none());
        assert_eq!(b["response_format"]["type"], "json_schema");
        assert_eq!(b["response_format"]["json_schema"]["name"], "ground_reply");
        assert_eq!(b["response_format"]["json_schema"]["strict"], true);
        assert_eq!(b["reasoning_effort"], "low");
        assert_eq!(b["enable_thinking"], false);
        assert_eq!(b["chat_template_kwargs"]["enable_thinking"], false);

        let mut refused = Refused::default();
        refused.insert("m", "reasoning_effort");
        refused.insert("m", "max_completion_tokens");
        refused.insert("m", "temperature");
        let mut b = body();
        apply(&mut b, &req(Role::Ground), "m", &opts, &refused);
        assert!(b.get("reasoning_effort").is_none() && b.get("temperature").is_none());
        assert_eq!(b["max_tokens"], 100, "falls back to the other field name");
        // Refusals are per model.
        let mut b = body();
        apply(&mut b, &req(Role::Ground), "other", &opts, &refused);
        assert_eq!(b["reasoning_effort"], "low");
    }
}
