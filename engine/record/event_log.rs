use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use serde::Serialize;
use serde_json::{Value, json};

use crate::limits::EVENT_LINE_BYTES;

/// Append-only JSON Lines writer. Every line is flushed to the OS as it is written so a
/// crash or kill loses at most the line being written. No line is longer than
/// `EVENT_LINE_BYTES` (see `bounded_line`).
pub struct JsonlWriter {
    path: PathBuf,
    out: BufWriter<File>,
}

impl JsonlWriter {
    pub fn open(path: &Path) -> std::io::Result<Self> {
        let file = OpenOptions::new().create(true).append(true).open(path)?;
        Ok(Self {
            path: path.to_path_buf(),
            out: BufWriter::new(file),
        })
    }

    pub fn append<T: Serialize>(&mut self, value: &T) -> std::io::Result<()> {
        let line = serde_json::to_vec(value).map_err(std::io::Error::other)?;
        let line = if line.len() > EVENT_LINE_BYTES {
            let value = serde_json::to_value(value).map_err(std::io::Error::other)?;
            bounded_line(value, line.len(), EVENT_LINE_BYTES)
        } else {
            line
        };
        self.out.write_all(&line)?;
        self.out.write_all(b"\n")?;
        self.out.flush()
    }

    pub fn path(&self) -> &Path {
        &self.path
    }
}

/// An over-long line made to fit `limit`: the largest top-level fields are emptied (an
/// array becomes `[]`, an object `{}`, anything else `null`, so readers keep their types)
/// until it fits, and a `truncated` field names them with the original size. The small
/// fields (decision, step, pose) survive. A value that is not an object is replaced whole.
pub fn bounded_line(value: Value, line_bytes: usize, limit: usize) -> Vec<u8> {
    let marker = |fields: Vec<String>| json!({"line_bytes": line_bytes, "limit_bytes": limit, "emptied_fields": fields});
    let Value::Object(mut obj) = value else {
        return json!({"truncated": marker(Vec::new())})
            .to_string()
            .into_bytes();
    };
    let mut sizes: Vec<(String, usize)> = obj
        .iter()
        .map(|(k, v)| (k.clone(), serde_json::to_vec(v).map_or(0, |b| b.len())))
        .collect();
    sizes.sort_by(|a, b| b.1.cmp(&a.1).then_with(|| a.0.cmp(&b.0)));
    // Room for the `truncated` field itself, which grows with the names it lists.
    let marker_room = |emptied: &[String]| 120 + emptied.iter().map(|k| k.len() + 3).sum::<usize>();
    let mut emptied: Vec<String> = Vec::new();
    let mut total = line_bytes;
    for (key, size) in sizes {
        if total + marker_room(&emptied) <= limit {
            break;
        }
        if let Some(v) = obj.get_mut(&key) {
            // An emptied list stays a list; anything else becomes null, which every
            // optional field of a `DecisionLine` reads as absent.
            let empty = match v {
                Value::Array(_) => json!([]),
                _ => Value::Null,
            };
            total = total - size + empty.to_string().len();
            *v = empty;
        }
        emptied.push(key);
    }
    obj.insert("truncated".into(), marker(emptied));
    let line = Value::Object(obj).to_string().into_bytes();
    if line.len() <= limit {
        line
    } else {
        json!({"truncated": marker(Vec::new())})
            .to_string()
            .into_bytes()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_over_long_line_keeps_its_small_fields_and_says_what_was_emptied() {
        let v = json!({
            "decision": 7, "step": 12, "pose": [1.0, 2.0, 0.5],
            "events": vec![json!({"kind": "script_log", "detail": "x".repeat(1000)}); 50],
            "feedback": {"measurements": {"blob": "y".repeat(20_000)}},
            "tool": "observe",
        });
        let bytes = serde_json::to_vec(&v).unwrap().len();
        let line = bounded_line(v, bytes, 10_000);
        assert!(line.len() <= 10_000, "{} bytes", line.len());
        let back: Value = serde_json::from_slice(&line).unwrap();
        assert_eq!(back["decision"], 7);
        assert_eq!(back["tool"], "observe");
        assert_eq!(back["events"], json!([]));
        // An emptied object is null, so the typed decision line still reads it back.
        assert_eq!(back["feedback"], Value::Null);
        assert_eq!(back["truncated"]["line_bytes"], bytes);
        assert_eq!(back["truncated"]["limit_bytes"], 10_000);
        let emptied = back["truncated"]["emptied_fields"].as_array().unwrap();
        assert_eq!(emptied, &vec![json!("events"), json!("feedback")]);
    }

    #[test]
    fn a_line_that_is_not_an_object_is_replaced_by_the_marker() {
        let v = json!(["z".repeat(500)]);
        let line = bounded_line(v, 504, 100);
        let back: Value = serde_json::from_slice(&line).unwrap();
        assert_eq!(back["truncated"]["line_bytes"], 504);
    }

    #[test]
    fn the_writer_bounds_each_line() {
        let dir = std::env::temp_dir().join(format!("hvln-jsonl-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("events.jsonl");
        let _ = std::fs::remove_file(&path);
        let mut w = JsonlWriter::open(&path).unwrap();
        w.append(&json!({"decision": 1, "events": ["e".repeat(EVENT_LINE_BYTES + 10)]}))
            .unwrap();
        w.append(&json!({"decision": 2})).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let lines: Vec<Value> = text
            .lines()
            .map(|l| {
                assert!(l.len() <= EVENT_LINE_BYTES);
                serde_json::from_str(l).unwrap()
            })
            .collect();
        assert_eq!(lines[0]["decision"], 1);
        assert_eq!(lines[0]["truncated"]["emptied_fields"][0], "events");
        assert_eq!(lines[1], json!({"decision": 2}));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
