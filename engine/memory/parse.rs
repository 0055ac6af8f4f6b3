//! Turning planner JSON into TODO updates. Planner output is untrusted: every shape
//! problem becomes a `Rejection`, never a panic.

use serde_json::Value;

use super::ops::TodoOp;
use super::progress::{STATUS_SPELLINGS, TodoStatus, TodoUpdate};
use super::rejection::{RejectCode, Rejection};

/// Parses a raw planner reply. Text that is not JSON yields one `malformed_json`
/// rejection; otherwise see [`parse_updates`].
pub fn parse_updates_text(reply: &str) -> Vec<Result<TodoUpdate, Rejection>> {
    match serde_json::from_str::<Value>(reply) {
        Ok(v) => parse_updates(&v),
        Err(e) => vec![Err(Rejection::new(
            RejectCode::MalformedJson,
            format!("planner reply is not JSON: {e}"),
        ))],
    }
}

/// Accepts either the whole reply object (its `todo_updates` field, absent = no
/// updates) or the array itself. Each entry is parsed on its own, so one bad entry
/// does not hide the good ones.
pub fn parse_updates(v: &Value) -> Vec<Result<TodoUpdate, Rejection>> {
    parse_entries(v, parse_one)
}

/// Like [`parse_updates`], with the `op` field read: `update` (the default), `add`,
/// `remove`, `rewrite`; a few synonyms (`insert`, `delete`, `edit`) are accepted.
pub fn parse_ops(v: &Value) -> Vec<Result<TodoOp, Rejection>> {
    parse_entries(v, parse_op)
}

fn parse_entries<T>(
    v: &Value,
    parse: fn(&Value) -> Result<T, Rejection>,
) -> Vec<Result<T, Rejection>> {
    let entries = match v {
        Value::Array(a) => a,
        Value::Object(o) => match o.get("todo_updates") {
            None | Some(Value::Null) => return Vec::new(),
            Some(Value::Array(a)) => a,
            Some(other) => {
                return vec![Err(Rejection::new(
                    RejectCode::MalformedUpdate,
                    format!("todo_updates must be an array, got {}", kind_of(other)),
                ))];
            }
        },
        other => {
            return vec![Err(Rejection::new(
                RejectCode::MalformedUpdate,
                format!(
                    "expected an object with todo_updates or an array, got {}",
                    kind_of(other)
                ),
            ))];
        }
    };
    entries
        .iter()
        .enumerate()
        .map(|(i, e)| parse(e).map_err(|r| r.at_index(i)))
        .collect()
}

fn parse_op(e: &Value) -> Result<TodoOp, Rejection> {
    let malformed = |why: String| Rejection::new(RejectCode::MalformedUpdate, why);
    let Value::Object(o) = e else {
        return Err(malformed(format!(
            "update must be an object, got {}",
            kind_of(e)
        )));
    };
    let op = match o.get("op") {
        None | Some(Value::Null) => "update".to_string(),
        Some(Value::String(s)) => s.trim().to_ascii_lowercase(),
        Some(other) => {
            return Err(malformed(format!(
                "op must be a string, got {}",
                kind_of(other)
            )));
        }
    };
    let todo_id = || match o.get("todo_id") {
        Some(Value::String(s)) if !s.trim().is_empty() => Ok(s.trim().to_string()),
        Some(other) => Err(malformed(format!(
            "todo_id must be a non-empty string, got {}",
            kind_of(other)
        ))),
        None => Err(malformed(format!("a {op} op needs a todo_id"))),
    };
    // The text of a new or rewritten item; `content` is the other common spelling.
    let text = || {
        let v = o.get("text").or_else(|| o.get("content"));
        match opt_string(v, "text")? {
            Some(t) => Ok(t),
            None => Err(Rejection::new(
                RejectCode::EmptyText,
                format!("a {op} op needs a text"),
            )),
        }
    };
    match op.as_str() {
        "update" | "status" => parse_one(e).map(TodoOp::Update),
        "add" | "insert" => {
            let after = match o.get("after") {
                None | Some(Value::Null) => None,
                Some(Value::String(s)) if s.trim().is_empty() => None,
                Some(Value::String(s)) => Some(s.trim().to_string()),
                Some(other) => {
                    return Err(malformed(format!(
                        "after must be a todo_id string, got {}",
                        kind_of(other)
                    )));
                }
            };
            let kind = opt_string(o.get("kind"), "kind")?.unwrap_or_else(|| "route".to_string());
            Ok(TodoOp::Add {
                after,
                text: text()?,
                kind,
            })
        }
        "remove" | "delete" => {
            let todo_id = todo_id()?;
            let reason = opt_string(o.get("reason"), "reason").map_err(|r| r.for_todo(&todo_id))?;
            Ok(TodoOp::Remove { todo_id, reason })
        }
        "rewrite" | "edit" => {
            let todo_id = todo_id()?;
            let text = text().map_err(|r| r.for_todo(&todo_id))?;
            Ok(TodoOp::Rewrite { todo_id, text })
        }
        other => Err(Rejection::new(
            RejectCode::UnknownOp,
            format!("op {other:?} is not one of update, add, remove, rewrite"),
        )),
    }
}

fn parse_one(e: &Value) -> Result<TodoUpdate, Rejection> {
    let malformed = |why: String| Rejection::new(RejectCode::MalformedUpdate, why);
    let Value::Object(o) = e else {
        return Err(malformed(format!(
            "update must be an object, got {}",
            kind_of(e)
        )));
    };
    let todo_id = match o.get("todo_id") {
        Some(Value::String(s)) if !s.trim().is_empty() => s.trim().to_string(),
        Some(other) => {
            return Err(malformed(format!(
                "todo_id must be a non-empty string, got {}",
                kind_of(other)
            )));
        }
        None => return Err(malformed("update has no todo_id".into())),
    };
    let status = match o.get("status") {
        Some(Value::String(s)) => TodoStatus::parse(s).ok_or_else(|| {
            Rejection::new(
                RejectCode::UnknownStatus,
                format!("status {s:?} is not one of {STATUS_SPELLINGS}"),
            )
            .for_todo(&todo_id)
        })?,
        Some(other) => {
            return Err(
                malformed(format!("status must be a string, got {}", kind_of(other)))
                    .for_todo(&todo_id),
            );
        }
        None => return Err(malformed("update has no status".into()).for_todo(&todo_id)),
    };
    let result = opt_string(o.get("result"), "result").map_err(|r| r.for_todo(&todo_id))?;
    let reason = opt_string(o.get("reason"), "reason").map_err(|r| r.for_todo(&todo_id))?;
    let evidence_ids = match o.get("evidence_ids") {
        None | Some(Value::Null) => Vec::new(),
        Some(Value::String(s)) => vec![s.clone()],
        Some(Value::Array(a)) => a
            .iter()
            .map(|x| match x {
                Value::String(s) => Ok(s.clone()),
                other => Err(malformed(format!(
                    "evidence id must be a string, got {}",
                    kind_of(other)
                ))
                .for_todo(&todo_id)),
            })
            .collect::<Result<_, _>>()?,
        Some(other) => {
            return Err(malformed(format!(
                "evidence_ids must be an array of strings, got {}",
                kind_of(other)
            ))
            .for_todo(&todo_id));
        }
    };
    Ok(TodoUpdate {
        todo_id,
        status,
        result,
        evidence_ids,
        reason,
    })
}

/// An optional text field; anything but a string, number or boolean is a
/// `malformed_update` naming the field.
fn opt_string(v: Option<&Value>, field: &str) -> Result<Option<String>, Rejection> {
    match v {
        None | Some(Value::Null) => Ok(None),
        Some(Value::String(s)) => Ok(Some(s.clone())),
        // A planner may report a measurement as the result; keep it as text.
        Some(n @ Value::Number(_)) | Some(n @ Value::Bool(_)) => Ok(Some(n.to_string())),
        Some(other) => Err(Rejection::new(
            RejectCode::MalformedUpdate,
            format!("{field} must be a string, got {}", kind_of(other)),
        )),
    }
}

fn kind_of(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}
