//! Reading a run folder (ARCH.md "Run folder") for the viewer: the JSONL event log
//! tolerant of a crash mid-write, optional JSON side files, and paths that must stay
//! inside the run folder.

use std::path::{Component, Path, PathBuf};

use serde_json::Value;

use super::ReportError;
use crate::record::untrusted::{read_record_text, read_record_text_opt};

/// The decisions of `events.jsonl`, plus a note for each line that could not be parsed.
/// An unparsable last line is what a crash mid-write leaves behind; it is skipped.
pub fn read_events(path: &Path) -> Result<(Vec<Value>, Vec<String>), ReportError> {
    // Lossy: a crash mid-write can cut a multi-byte character, which must cost only
    // the last line, not the whole log.
    let text = read_record_text(path).map_err(|cause| ReportError::Untrusted {
        what: "event log",
        cause,
    })?;
    let lines: Vec<&str> = text.lines().collect();
    let last_nonempty = lines.iter().rposition(|l| !l.trim().is_empty());
    let mut events = Vec::new();
    let mut notes = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        match serde_json::from_str::<Value>(line) {
            Ok(v @ Value::Object(_)) => events.push(v),
            Ok(_) => notes.push(format!("events.jsonl line {}: not a JSON object; skipped", i + 1)),
            Err(e) if Some(i) == last_nonempty => notes.push(format!(
                "events.jsonl line {}: truncated last line (the run stopped mid-write?): {e}; skipped",
                i + 1
            )),
            Err(e) => notes.push(format!("events.jsonl line {}: invalid JSON: {e}; skipped", i + 1)),
        }
    }
    Ok((events, notes))
}

/// An optional JSON file: `Ok(None)` if absent, an error if present but unreadable.
pub fn read_json_opt(path: &Path, what: &'static str) -> Result<Option<Value>, ReportError> {
    let Some(text) =
        read_record_text_opt(path).map_err(|cause| ReportError::Untrusted { what, cause })?
    else {
        return Ok(None);
    };
    serde_json::from_str(&text)
        .map(Some)
        .map_err(|cause| ReportError::Json {
            what,
            path: path.to_path_buf(),
            cause,
        })
}

/// Resolve a path recorded in the run folder; None for absolute paths or any `..`,
/// so a crafted event log cannot pull files from elsewhere into the page.
pub fn resolve_inside(run_dir: &Path, rel: &str) -> Option<PathBuf> {
    let p = Path::new(rel);
    if rel.is_empty()
        || !p
            .components()
            .all(|c| matches!(c, Component::Normal(_) | Component::CurDir))
    {
        return None;
    }
    Some(run_dir.join(p))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_cut_inside_a_multibyte_character_costs_only_that_line() {
        let dir = std::env::temp_dir().join(format!("harnessvln-utf8-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("events.jsonl");
        let mut bytes = b"{\"decision\": 0, \"planner\": {\"reply\": \"caf\xc3\xa9\"}}\n".to_vec();
        bytes.extend_from_slice(b"{\"decision\": 1, \"planner\": {\"reply\": \"caf\xc3");
        std::fs::write(&path, bytes).unwrap();
        let (events, notes) = read_events(&path).unwrap();
        assert_eq!(events.len(), 1);
        assert_eq!(events[0]["planner"]["reply"], "caf\u{e9}");
        assert_eq!(notes.len(), 1);
        assert!(
            notes[0].contains("line 2") && notes[0].contains("truncated"),
            "{notes:?}"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn paths_outside_the_run_are_refused() {
        let d = Path::new("/runs/r1");
        assert_eq!(
            resolve_inside(d, "frames/ob-000001.jpg"),
            Some(d.join("frames/ob-000001.jpg"))
        );
        assert_eq!(resolve_inside(d, "../secret.jpg"), None);
        assert_eq!(resolve_inside(d, "/etc/passwd"), None);
        assert_eq!(resolve_inside(d, "frames/../../x"), None);
        assert_eq!(resolve_inside(d, ""), None);
    }
}
