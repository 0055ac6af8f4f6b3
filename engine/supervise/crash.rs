//! The record a worker that died leaves behind: a `metrics.json` of category `error` with
//! how it ended and the last decision its events.jsonl reached, so a crash, a signal or a
//! time limit is a counted, explained failure and not a missing episode.

use std::io::{Read, Seek, SeekFrom};
use std::path::Path;

use serde_json::{Map, Value};

use super::worker::Ending;
use crate::limits::EVENT_LINE_BYTES;

/// The failure category of an episode that did not run to its end (eval's taxonomy
/// `Category::Error`).
const ERROR_CATEGORY: &str = "error";

/// A failed episode of category `error`: no success, no distances, with `error` saying
/// why. Counts (as a failure) in every table.
pub fn error_metrics(episode_id: &str, task_kind: &str, error: &str) -> Value {
    let mut m = Map::new();
    m.insert("episode_id".into(), episode_id.into());
    m.insert("task_kind".into(), task_kind.into());
    m.insert("success".into(), false.into());
    m.insert("oracle_success".into(), false.into());
    m.insert("spl".into(), 0.0.into());
    for key in ["ne", "oracle_ne", "path_length", "ndtw", "sdtw"] {
        m.insert(key.into(), Value::Null);
    }
    m.insert("steps".into(), 0.into());
    m.insert("stopped".into(), false.into());
    m.insert("failure_category".into(), ERROR_CATEGORY.into());
    m.insert("error".into(), error.into());
    Value::Object(m)
}

/// Where the episode had got to: the last complete line of events.jsonl.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LastDecision {
    pub decision: u64,
    pub step: u64,
}

/// The last decision recorded in `events` (None without a complete line). Reads only the
/// file's tail: no line is longer than `EVENT_LINE_BYTES`.
pub fn last_decision(events: &Path) -> Option<LastDecision> {
    let mut file = std::fs::File::open(events).ok()?;
    let len = file.metadata().ok()?.len();
    let tail = (2 * EVENT_LINE_BYTES as u64 + 2).min(len);
    file.seek(SeekFrom::Start(len - tail)).ok()?;
    let mut bytes = Vec::with_capacity(tail as usize);
    file.read_to_end(&mut bytes).ok()?;
    // A line cut by the crash does not parse and is skipped.
    bytes.split(|b| *b == b'\n').rev().find_map(|line| {
        let v: Value = serde_json::from_slice(line).ok()?;
        Some(LastDecision {
            decision: v.get("decision")?.as_u64()?,
            step: v.get("step").and_then(Value::as_u64).unwrap_or(0),
        })
    })
}

/// `error_metrics` of a worker that ended as `ending` in `run_dir`, with `reason` (the
/// ending in words) and `last_decision` / `last_step` (null before the first decision).
pub fn crash_metrics(
    episode_id: &str,
    task_kind: &str,
    ending: &Ending,
    run_dir: &Path,
    error: &str,
) -> Value {
    let mut m = error_metrics(episode_id, task_kind, error);
    let last = last_decision(&run_dir.join("events.jsonl"));
    if let Some(obj) = m.as_object_mut() {
        obj.insert("reason".into(), ending.describe().into());
        obj.insert(
            "last_decision".into(),
            last.map_or(Value::Null, |l| l.decision.into()),
        );
        obj.insert(
            "last_step".into(),
            last.map_or(Value::Null, |l| l.step.into()),
        );
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_last_complete_line_gives_the_decision() {
        let dir = std::env::temp_dir().join(format!("hvln-crash-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let events = dir.join("events.jsonl");
        assert_eq!(last_decision(&events), None, "no file");
        std::fs::write(
            &events,
            "{\"decision\":1,\"step\":4}\n{\"decision\":2,\"step\":8}\n{\"decision\":3,\"st",
        )
        .unwrap();
        assert_eq!(
            last_decision(&events),
            Some(LastDecision {
                decision: 2,
                step: 8
            })
        );
        let m = crash_metrics("ep", "objectnav", &Ending::Signaled(11), &dir, "boom");
        assert_eq!(m["failure_category"], "error");
        assert_eq!(m["reason"], "killed by signal SIGSEGV");
        assert_eq!(m["last_decision"], 2);
        assert_eq!(m["error"], "boom");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
