//! Turning a model's reply text into the role's JSON object. Models wrap JSON in
//! ```json fences, put prose before it and remarks after it; we take the first balanced
//! object that parses, then check it against the role's schema.

use super::roles::Role;
use super::schema::{self, SchemaError};
use serde_json::Value;

/// Candidate `{` positions tried before giving up; bounds the work on adversarial text.
const MAX_CANDIDATES: usize = 64;

/// Why a reply was not accepted. The text is sent back to the model in the re-ask.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReplyError {
    #[error("the reply is empty; answer with one JSON object")]
    Empty,
    #[error("the reply contains no JSON object; answer with one JSON object")]
    NoJsonObject,
    #[error(
        "the reply's JSON object is never closed (truncated?); answer with one complete JSON object"
    )]
    Unclosed,
    #[error("the reply's JSON is invalid: {0}")]
    InvalidJson(String),
    #[error("the reply must be a JSON object, found {0}")]
    NotObject(&'static str),
    #[error("the reply does not match the {role} schema: {source}")]
    Schema {
        role: Role,
        #[source]
        source: SchemaError,
    },
}

/// Parses `text` as `role`'s reply: extraction tolerant of fences and prose, then a
/// strict schema check.
pub fn parse_reply(text: &str, role: Role) -> Result<Value, ReplyError> {
    parse_reply_in(text, role, None)
}

/// As `parse_reply`, for a model that answers boxes in pixels of an image of
/// `pixels = [width, height]`: `bbox_2d` is scaled to 0..1000 before the check (so a box
/// outside the image is still refused).
pub fn parse_reply_in(
    text: &str,
    role: Role,
    pixels: Option<[u32; 2]>,
) -> Result<Value, ReplyError> {
    let mut value = extract_json(text)?;
    if let Some(size) = pixels {
        scale_bbox_to_1000(&mut value, size);
    }
    schema::check(role, &value).map_err(|source| ReplyError::Schema { role, source })?;
    Ok(value)
}

/// `bbox_2d: [x1, y1, x2, y2]` in pixels of a `[w, h]` image to 0..1000, to 0.1. Anything
/// else (no box, wrong length, not numbers) is left for the schema check to name.
pub fn scale_bbox_to_1000(reply: &mut Value, [w, h]: [u32; 2]) {
    let Some(items) = reply.get_mut("bbox_2d").and_then(Value::as_array_mut) else {
        return;
    };
    if items.len() != 4 || w == 0 || h == 0 || !items.iter().all(Value::is_number) {
        return;
    }
    for (i, item) in items.iter_mut().enumerate() {
        let side = if i % 2 == 0 { w } else { h };
        let v = item.as_f64().unwrap_or(0.0) * 1000.0 / f64::from(side);
        *item = serde_json::json!((v * 10.0).round() / 10.0);
    }
}

/// The JSON value in `text`: the whole text if it is JSON, else the first fenced block's
/// first object, else the first balanced object anywhere.
pub fn extract_json(text: &str) -> Result<Value, ReplyError> {
    let trimmed = text.trim();
    if trimmed.is_empty() {
        return Err(ReplyError::Empty);
    }
    if let Ok(v) = serde_json::from_str::<Value>(trimmed) {
        return match v {
            Value::Object(_) => Ok(v),
            // A bare string may itself hold the object (some servers double-encode).
            Value::String(inner) if inner.trim_start().starts_with('{') => extract_json(&inner),
            other => Err(ReplyError::NotObject(kind(&other))),
        };
    }
    if let Some(fenced) = fenced_block(trimmed)
        && let Ok(v) = first_object(fenced)
    {
        return Ok(v);
    }
    first_object(trimmed)
}

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// Content of the first ``` fence (language tag skipped); an unterminated fence runs to the end.
fn fenced_block(text: &str) -> Option<&str> {
    let start = text.find("```")?;
    let after = &text[start + 3..];
    let body_start = after.find('\n').map(|i| i + 1).unwrap_or(after.len());
    let body = &after[body_start..];
    Some(match body.find("```") {
        Some(end) => &body[..end],
        None => body,
    })
}

/// The first `{...}` span, balanced outside string literals, that parses as JSON.
fn first_object(text: &str) -> Result<Value, ReplyError> {
    let mut last_error: Option<ReplyError> = None;
    let starts = text.match_indices('{').map(|(i, _)| i).take(MAX_CANDIDATES);
    for start in starts {
        match balanced_end(&text[start..]) {
            Some(len) => match serde_json::from_str::<Value>(&text[start..start + len]) {
                Ok(v) => return Ok(v),
                Err(e) => {
                    if last_error.is_none() {
                        last_error = Some(ReplyError::InvalidJson(e.to_string()));
                    }
                }
            },
            None => {
                if last_error.is_none() {
                    last_error = Some(ReplyError::Unclosed);
                }
            }
        }
    }
    Err(last_error.unwrap_or(ReplyError::NoJsonObject))
}

/// Byte length of the balanced object starting at `s[0] == '{'`, or None if it never closes.
fn balanced_end(s: &str) -> Option<usize> {
    let mut depth = 0usize;
    let mut in_string = false;
    let mut escaped = false;
    for (i, c) in s.char_indices() {
        if in_string {
            match c {
                _ if escaped => escaped = false,
                '\\' => escaped = true,
                '"' => in_string = false,
                _ => {}
            }
            continue;
        }
        match c {
            '"' => in_string = true,
            '{' | '[' => depth += 1,
            '}' | ']' => {
                depth = depth.checked_sub(1)?;
                if depth == 0 {
                    return Some(i + c.len_utf8());
                }
            }
            _ => {}
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn pixel_boxes_are_scaled_to_1000_before_the_check() {
        let text = r#"{"target_view": "forward", "bbox_2d": [64, 48, 320, 240]}"#;
        let v = parse_reply_in(text, Role::Ground, Some([640, 480])).expect("in the image");
        assert_eq!(v["bbox_2d"], json!([100.0, 100.0, 500.0, 500.0]));
        // Read as 0..1000 the same box is simply taken as given.
        let v = parse_reply(text, Role::Ground).expect("valid either way");
        assert_eq!(v["bbox_2d"], json!([64, 48, 320, 240]));
        // Outside the image: refused after scaling, naming the coordinate.
        let out = r#"{"target_view": "forward", "bbox_2d": [0, 0, 700, 10]}"#;
        let e = parse_reply_in(out, Role::Ground, Some([640, 480])).expect_err("x2 > width");
        assert!(e.to_string().contains("bbox_2d[2]"), "{e}");
        let empty = r#"{"target_view": null, "bbox_2d": []}"#;
        parse_reply_in(empty, Role::Ground, Some([640, 480])).expect("no box");
    }

    const PLAN: &str = r#"{"todo_updates": [], "action": "observe", "stop": false}"#;

    #[test]
    fn plain_fenced_prose_and_trailing_text() {
        let want = json!({"todo_updates": [], "action": "observe", "stop": false});
        for text in [
            PLAN.to_string(),
            format!("```json\n{PLAN}\n```"),
            format!("Sure! Here is my plan:\n```\n{PLAN}\n```\nLet me know."),
            format!("I will look around first. {PLAN} That is all."),
            format!("Thinking {{not json}} then {PLAN}"),
            format!("```json\n{PLAN}"),
        ] {
            assert_eq!(
                parse_reply(&text, Role::Plan),
                Ok(want.clone()),
                "text: {text}"
            );
        }
    }

    #[test]
    fn braces_inside_strings_do_not_break_extraction() {
        let text = r#"ok {"todo_updates": [], "action": "say }{ hi", "stop": true} end"#;
        let v = parse_reply(text, Role::Plan).expect("parse");
        assert_eq!(v["action"], "say }{ hi");
    }

    #[test]
    fn clear_errors() {
        assert_eq!(parse_reply("  ", Role::Plan), Err(ReplyError::Empty));
        assert_eq!(
            parse_reply("I cannot help", Role::Plan),
            Err(ReplyError::NoJsonObject)
        );
        assert_eq!(
            parse_reply(r#"{"todo_updates": [], "action""#, Role::Plan),
            Err(ReplyError::Unclosed)
        );
        assert_eq!(
            parse_reply("[1, 2]", Role::Plan),
            Err(ReplyError::NotObject("an array"))
        );
        assert!(matches!(
            parse_reply("{'a': 1}", Role::Plan),
            Err(ReplyError::InvalidJson(_))
        ));
        let e =
            parse_reply(r#"{"todo_updates": [], "stop": false}"#, Role::Plan).expect_err("schema");
        assert_eq!(
            e.to_string(),
            "the reply does not match the plan schema: field `action`: is required but missing"
        );
    }

    #[test]
    fn double_encoded_string_is_unwrapped() {
        let text = serde_json::to_string(PLAN).expect("encode");
        assert!(parse_reply(&text, Role::Plan).is_ok());
    }
}
