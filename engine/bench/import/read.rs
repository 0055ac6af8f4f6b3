//! Reading habitat's episode files: gzip JSON (plain JSON is accepted too), typed one
//! episode at a time so an error names the episode and the field path inside it.

use std::io::Read;
use std::path::Path;

use serde::Deserialize;
use serde::de::DeserializeOwned;
use serde_json::Value;

use super::error::{ImportError, Result, io};

/// Dataset ids are strings in some files and integers in others.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum Id {
    Text(String),
    Int(i64),
}

impl Default for Id {
    fn default() -> Self {
        Id::Text(String::new())
    }
}

impl std::fmt::Display for Id {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Id::Text(s) => f.write_str(s),
            Id::Int(n) => write!(f, "{n}"),
        }
    }
}

/// The parsed document of a `.json.gz` (or `.json`) file.
pub fn read_json(path: &Path) -> Result<Value> {
    let bytes = std::fs::read(path).map_err(io("read", path))?;
    let text = if bytes.starts_with(&[0x1f, 0x8b]) {
        let mut out = String::new();
        flate2::read::MultiGzDecoder::new(&bytes[..])
            .read_to_string(&mut out)
            .map_err(|e| ImportError::Format {
                path: path.to_path_buf(),
                detail: format!("gzip: {e}"),
            })?;
        out
    } else {
        String::from_utf8(bytes).map_err(|_| ImportError::Format {
            path: path.to_path_buf(),
            detail: "neither gzip nor UTF-8 text".into(),
        })?
    };
    serde_json::from_str(&text).map_err(|e| ImportError::Format {
        path: path.to_path_buf(),
        detail: format!("JSON: {e}"),
    })
}

/// `field.path` in the `a.b[0].c` form; a missing field's name is appended to its parent's path.
fn field_path(prefix: &str, err: &serde_path_to_error::Error<serde_json::Error>) -> String {
    let inner = err.inner().to_string();
    let mut path = err.path().to_string();
    if path == "." {
        path.clear();
    }
    if let Some(name) = inner
        .strip_prefix("missing field `")
        .and_then(|r| r.split('`').next())
    {
        path = if path.is_empty() {
            name.to_string()
        } else {
            format!("{path}.{name}")
        };
    }
    match (prefix.is_empty(), path.is_empty()) {
        (_, true) => prefix.to_string(),
        (true, false) => path,
        (false, false) if path.starts_with('[') => format!("{prefix}{path}"),
        (false, false) => format!("{prefix}.{path}"),
    }
}

/// serde's message without the position it adds for JSON text (we point at fields instead).
fn bare(err: &serde_json::Error) -> String {
    let text = err.to_string();
    match text.rfind(" at line ") {
        Some(cut) if err.line() > 0 => text[..cut].to_string(),
        _ => text,
    }
}

/// One episode as `T`; errors carry the file, the episode index and id, and the field.
pub fn episode<T: DeserializeOwned>(path: &Path, index: usize, value: &Value) -> Result<T> {
    serde_path_to_error::deserialize(value).map_err(|err| ImportError::Episode {
        path: path.to_path_buf(),
        index,
        episode_id: episode_id(value),
        field: field_path("", &err),
        message: bare(err.inner()),
    })
}

/// A value outside the episodes (e.g. `goals_by_category.<key>`) as `T`.
pub fn field<T: DeserializeOwned>(path: &Path, prefix: &str, value: &Value) -> Result<T> {
    serde_path_to_error::deserialize(value).map_err(|err| ImportError::File {
        path: path.to_path_buf(),
        field: field_path(prefix, &err),
        message: bare(err.inner()),
    })
}

/// The episode id as text, for messages, when the episode has a readable one.
pub fn episode_id(value: &Value) -> Option<String> {
    match value.get("episode_id")? {
        Value::String(s) => Some(s.clone()),
        Value::Number(n) => Some(n.to_string()),
        _ => None,
    }
}

/// The document's `episodes` list.
pub fn episodes<'a>(path: &Path, doc: &'a Value) -> Result<&'a [Value]> {
    let bad = |message: &str| ImportError::File {
        path: path.to_path_buf(),
        field: "episodes".into(),
        message: message.into(),
    };
    match doc.get("episodes") {
        Some(Value::Array(list)) => Ok(list),
        Some(_) => Err(bad("expected a list of episodes")),
        None if doc.is_object() => Err(bad("missing: an episode file holds `episodes: [...]`")),
        None => Err(ImportError::File {
            path: path.to_path_buf(),
            field: String::new(),
            message: "expected a JSON object with `episodes`".into(),
        }),
    }
}

/// An episode-level error raised after parsing (a value that parses but makes no sense).
pub fn episode_error(
    path: &Path,
    index: usize,
    id: &str,
    field: &str,
    message: impl Into<String>,
) -> ImportError {
    ImportError::Episode {
        path: path.to_path_buf(),
        index,
        episode_id: Some(id.to_string()),
        field: field.to_string(),
        message: message.into(),
    }
}
