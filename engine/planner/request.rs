//! A chat request as the prompt flows build it, independent of any server: role,
//! messages with text and image parts, sampling settings, optional function tools.
//! `to_wire` renders the OpenAI-compatible JSON body.

use super::roles::{Role, RoleSettings};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MessageRole {
    System,
    User,
    Assistant,
}

/// Where an image sits in the context; the budget drops history, oldest first, and never
/// current observations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind", content = "step")]
pub enum ImageSlot {
    /// A current directional view (never trimmed).
    Current,
    /// Forward-view history taken at this environment step.
    History(u32),
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ContentPart {
    Text {
        text: String,
    },
    /// `data_url` is `data:image/jpeg;base64,...`; `caption` is sent as a text part just
    /// before the image so that dropping the image also drops its label.
    Image {
        data_url: String,
        caption: Option<String>,
        slot: ImageSlot,
    },
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ChatMessage {
    pub role: MessageRole,
    pub content: Vec<ContentPart>,
}

impl ChatMessage {
    pub fn text(role: MessageRole, text: impl Into<String>) -> Self {
        Self {
            role,
            content: vec![ContentPart::Text { text: text.into() }],
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ChatRequest {
    pub role: Role,
    pub messages: Vec<ChatMessage>,
    pub temperature: f64,
    pub max_tokens: u32,
    /// OpenAI function-calling tool definitions (`{"type":"function","function":{...}}`),
    /// supplied by the caller from the tool registry's schemas.
    pub tools: Option<Vec<Value>>,
    /// The action ids the prompt offers (its `actions`): a strict reply schema makes
    /// `action` one of them. Already in the prompt text, so not part of the request hash.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub action_ids: Option<Vec<String>>,
}

impl ChatRequest {
    /// A request with a system prompt and one user message, using `settings` for sampling.
    pub fn new(
        role: Role,
        settings: RoleSettings,
        system: impl Into<String>,
        user: Vec<ContentPart>,
    ) -> Self {
        Self {
            role,
            messages: vec![
                ChatMessage::text(MessageRole::System, system),
                ChatMessage {
                    role: MessageRole::User,
                    content: user,
                },
            ],
            temperature: settings.temperature,
            max_tokens: settings.max_tokens,
            tools: None,
            action_ids: None,
        }
    }

    /// Sends each picture once: an image whose data URL equals an earlier one's is removed
    /// and its label appended to the earlier one's (`History step 19 [ob-000015] = Current
    /// FORWARD view [ob-000017]`), so the one copy names every id it stands for. The copy
    /// kept is current if any of them was (the budget never trims it) and otherwise the
    /// history of the newest step. Returns how many copies were removed.
    pub fn send_each_image_once(&mut self) -> usize {
        let mut first: std::collections::HashMap<String, (usize, usize)> = Default::default();
        let mut repeats: Vec<((usize, usize), (usize, usize))> = Vec::new();
        for (mi, m) in self.messages.iter().enumerate() {
            for (pi, p) in m.content.iter().enumerate() {
                if let ContentPart::Image { data_url, .. } = p {
                    match first.get(data_url) {
                        Some(&at) => repeats.push((at, (mi, pi))),
                        None => {
                            first.insert(data_url.clone(), (mi, pi));
                        }
                    }
                }
            }
        }
        for &((km, kp), (rm, rp)) in &repeats {
            let ContentPart::Image {
                caption: rc,
                slot: rs,
                ..
            } = self.messages[rm].content[rp].clone()
            else {
                continue;
            };
            if let ContentPart::Image { caption, slot, .. } = &mut self.messages[km].content[kp] {
                *caption = match (caption.take(), rc) {
                    (Some(a), Some(b)) => Some(format!("{a} = {b}")),
                    (a, b) => a.or(b),
                };
                *slot = match (*slot, rs) {
                    (ImageSlot::History(a), ImageSlot::History(b)) => ImageSlot::History(a.max(b)),
                    _ => ImageSlot::Current,
                };
            }
        }
        // Back to front, so the positions still to remove stay valid.
        for &(_, (rm, rp)) in repeats.iter().rev() {
            self.messages[rm].content.remove(rp);
        }
        repeats.len()
    }

    pub fn image_count(&self) -> usize {
        self.images().count()
    }

    pub fn images(&self) -> impl Iterator<Item = (&str, ImageSlot)> {
        self.messages
            .iter()
            .flat_map(|m| m.content.iter())
            .filter_map(|p| match p {
                ContentPart::Image { data_url, slot, .. } => Some((data_url.as_str(), *slot)),
                ContentPart::Text { .. } => None,
            })
    }

    /// All text the model will read (captions included), in order.
    pub fn text_parts(&self) -> Vec<&str> {
        let mut out = Vec::new();
        for part in self.messages.iter().flat_map(|m| m.content.iter()) {
            match part {
                ContentPart::Text { text } => out.push(text.as_str()),
                ContentPart::Image {
                    caption: Some(c), ..
                } => out.push(c.as_str()),
                ContentPart::Image { caption: None, .. } => {}
            }
        }
        out
    }

    /// The `/chat/completions` body. System and assistant messages are plain strings
    /// (some servers reject content arrays there); user messages are content-part arrays.
    pub fn to_wire(&self, model: &str) -> Value {
        let messages: Vec<Value> = self.messages.iter().map(wire_message).collect();
        let mut body = json!({
            "model": model,
            "messages": messages,
            "temperature": self.temperature,
            "max_tokens": self.max_tokens,
            "stream": false,
        });
        if let Some(tools) = &self.tools
            && !tools.is_empty()
        {
            body["tools"] = Value::Array(tools.clone());
        }
        body
    }
}

fn wire_message(m: &ChatMessage) -> Value {
    let role = match m.role {
        MessageRole::System => "system",
        MessageRole::User => "user",
        MessageRole::Assistant => "assistant",
    };
    if m.role != MessageRole::User {
        let text: Vec<&str> = m
            .content
            .iter()
            .filter_map(|p| match p {
                ContentPart::Text { text } => Some(text.as_str()),
                ContentPart::Image { caption, .. } => caption.as_deref(),
            })
            .collect();
        return json!({"role": role, "content": text.join("\n")});
    }
    let mut parts = Vec::new();
    for p in &m.content {
        match p {
            ContentPart::Text { text } => parts.push(json!({"type": "text", "text": text})),
            ContentPart::Image {
                data_url, caption, ..
            } => {
                if let Some(c) = caption {
                    parts.push(json!({"type": "text", "text": c}));
                }
                parts.push(json!({"type": "image_url", "image_url": {"url": data_url}}));
            }
        }
    }
    json!({"role": role, "content": parts})
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::roles::RoleTable;

    #[test]
    fn wire_format_has_openai_shape() {
        let req = ChatRequest::new(
            Role::Plan,
            RoleTable::default().plan,
            "you are a navigator",
            vec![
                ContentPart::Text {
                    text: "instruction".into(),
                },
                ContentPart::Image {
                    data_url: "data:image/jpeg;base64,AAAA".into(),
                    caption: Some("[forward]".into()),
                    slot: ImageSlot::Current,
                },
            ],
        );
        let w = req.to_wire("m");
        assert_eq!(w["model"], "m");
        assert_eq!(w["max_tokens"], 8192);
        assert_eq!(w["messages"][0]["content"], "you are a navigator");
        let parts = w["messages"][1]["content"].as_array().expect("parts");
        assert_eq!(parts.len(), 3);
        assert_eq!(parts[1]["text"], "[forward]");
        assert_eq!(parts[2]["image_url"]["url"], "data:image/jpeg;base64,AAAA");
        assert!(w.get("tools").is_none());
        assert_eq!(req.image_count(), 1);
        assert_eq!(
            req.text_parts(),
            vec!["you are a navigator", "instruction", "[forward]"]
        );
    }

    fn image(url: &str, caption: &str, slot: ImageSlot) -> ContentPart {
        ContentPart::Image {
            data_url: format!("data:image/jpeg;base64,{url}"),
            caption: Some(caption.into()),
            slot,
        }
    }

    #[test]
    fn a_repeated_picture_is_sent_once_with_every_label() {
        let mut req = ChatRequest::new(
            Role::Plan,
            RoleTable::default().plan,
            "sys",
            vec![
                image(
                    "AAAA",
                    "History step 17 [ob-000014]",
                    ImageSlot::History(17),
                ),
                image(
                    "BBBB",
                    "History step 19 [ob-000015]",
                    ImageSlot::History(19),
                ),
                image(
                    "CCCC",
                    "History step 21 [ob-000016]",
                    ImageSlot::History(21),
                ),
                image(
                    "CCCC",
                    "History step 23 [ob-000018]",
                    ImageSlot::History(23),
                ),
                ContentPart::Text {
                    text: "tail".into(),
                },
                image(
                    "BBBB",
                    "Current FORWARD view [ob-000017]",
                    ImageSlot::Current,
                ),
                image("DDDD", "Current LEFT view [ob-000019]", ImageSlot::Current),
            ],
        );
        assert_eq!(req.send_each_image_once(), 2);
        assert_eq!(req.image_count(), 4);
        let slots: Vec<ImageSlot> = req.images().map(|(_, s)| s).collect();
        assert_eq!(
            slots,
            [
                ImageSlot::History(17),
                ImageSlot::Current,
                ImageSlot::History(23),
                ImageSlot::Current
            ]
        );
        assert_eq!(
            req.text_parts()[1..],
            [
                "History step 17 [ob-000014]",
                "History step 19 [ob-000015] = Current FORWARD view [ob-000017]",
                "History step 21 [ob-000016] = History step 23 [ob-000018]",
                "tail",
                "Current LEFT view [ob-000019]"
            ]
        );
        let before = req.clone();
        assert_eq!(req.send_each_image_once(), 0, "nothing left to merge");
        assert_eq!(req, before);
    }
}
