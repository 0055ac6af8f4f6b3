//! Request identity for record/replay: sha256 over a canonical JSON (sorted keys, no
//! whitespace) of model, role, messages, sampling settings and tools, with each image
//! replaced by the sha256 of its data URL so hashes stay small and images stay comparable.

use super::request::{ChatRequest, ContentPart};
use serde_json::{Value, json};
use sha2::{Digest, Sha256};

pub fn sha256_hex(bytes: &[u8]) -> String {
    let digest = Sha256::digest(bytes);
    let mut s = String::with_capacity(64);
    for b in digest.iter() {
        s.push_str(&format!("{b:02x}"));
    }
    s
}

/// The hash of one image as recorded in transcripts.
pub fn image_hash(data_url: &str) -> String {
    sha256_hex(data_url.as_bytes())
}

/// The value that is hashed; exposed so a mismatch can be diffed.
pub fn canonical_request(model: &str, req: &ChatRequest) -> Value {
    let messages: Vec<Value> = req
        .messages
        .iter()
        .map(|m| {
            let parts: Vec<Value> = m
                .content
                .iter()
                .map(|p| match p {
                    ContentPart::Text { text } => json!({"text": text}),
                    ContentPart::Image { data_url, caption, slot } => {
                        json!({"image_sha256": image_hash(data_url), "caption": caption, "slot": slot})
                    }
                })
                .collect();
            json!({"role": m.role, "content": parts})
        })
        .collect();
    json!({
        "model": model,
        "role": req.role,
        "messages": messages,
        "temperature": req.temperature,
        "max_tokens": req.max_tokens,
        "tools": req.tools,
    })
}

pub fn request_hash(model: &str, req: &ChatRequest) -> String {
    let mut s = String::new();
    write_canonical(&canonical_request(model, req), &mut s);
    sha256_hex(s.as_bytes())
}

/// Key order must not depend on serde_json's map feature flags, so sort explicitly.
fn write_canonical(v: &Value, out: &mut String) {
    match v {
        Value::Object(map) => {
            let mut keys: Vec<&String> = map.keys().collect();
            keys.sort();
            out.push('{');
            for (i, k) in keys.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                out.push_str(&Value::String((*k).clone()).to_string());
                out.push(':');
                if let Some(child) = map.get(*k) {
                    write_canonical(child, out);
                }
            }
            out.push('}');
        }
        Value::Array(items) => {
            out.push('[');
            for (i, item) in items.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                write_canonical(item, out);
            }
            out.push(']');
        }
        scalar => out.push_str(&scalar.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::request::{ChatRequest, ImageSlot};
    use crate::planner::roles::{Role, RoleTable};

    fn req(img: &str) -> ChatRequest {
        ChatRequest::new(
            Role::Plan,
            RoleTable::default().plan,
            "sys",
            vec![ContentPart::Image {
                data_url: img.into(),
                caption: None,
                slot: ImageSlot::Current,
            }],
        )
    }

    #[test]
    fn hash_is_stable_and_sensitive() {
        let a = request_hash("m", &req("data:image/jpeg;base64,AA"));
        assert_eq!(a, request_hash("m", &req("data:image/jpeg;base64,AA")));
        assert_eq!(a.len(), 64);
        assert_ne!(a, request_hash("m2", &req("data:image/jpeg;base64,AA")));
        assert_ne!(a, request_hash("m", &req("data:image/jpeg;base64,AB")));
        let mut r = req("data:image/jpeg;base64,AA");
        r.temperature = 0.0;
        assert_ne!(a, request_hash("m", &r));
    }

    #[test]
    fn canonical_sorts_keys() {
        let mut s = String::new();
        write_canonical(
            &serde_json::json!({"b": 1, "a": [true, null, {"d": "x", "c": 2}]}),
            &mut s,
        );
        assert_eq!(s, r#"{"a":[true,null,{"c":2,"d":"x"}],"b":1}"#);
    }
}
