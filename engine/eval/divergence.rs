//! Where an edited prompt flow parted from the old one: the planner calls of two runs of
//! one episode (their transcripts.jsonl) compared in call order by request hash. The first
//! call whose request differs is the first decision the edit changed; it is also where a
//! `--reuse` run stopped reusing and began to pay.

use std::path::Path;

use serde::Serialize;

use crate::planner::TranscriptEntry;
use crate::planner::transcript::{TRANSCRIPT_FILE, parse_transcript};
use crate::record::untrusted::read_record_text_opt;

/// One side's call at the point of divergence.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CallAt {
    pub role: String,
    /// The decision of the call (None in transcripts that do not record it).
    pub decision: Option<u32>,
    pub request_hash: String,
}

/// How the two runs' planner requests compare.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum RequestComparison {
    /// Every request byte-identical, and as many calls.
    Same { calls: usize },
    /// The first call (0-based) whose request differs; a side is None when that run had
    /// made no more calls.
    Parted {
        call: usize,
        a: Option<CallAt>,
        b: Option<CallAt>,
    },
    /// A transcript could not be read (the reason names the file).
    NotCompared { why: String },
}

fn at(e: Option<&TranscriptEntry>) -> Option<CallAt> {
    e.map(|e| CallAt {
        role: e.role.to_string(),
        decision: e.decision,
        request_hash: e.request_hash.clone(),
    })
}

/// The entries of `run/transcripts.jsonl` read as untrusted input; Ok(None) when there is
/// none (a run without an LLM planner).
fn entries(side: &str, run: &Path) -> Result<Option<Vec<TranscriptEntry>>, String> {
    let path = run.join(TRANSCRIPT_FILE);
    let text = read_record_text_opt(&path).map_err(|e| format!("{side}: {e}"))?;
    text.map(|t| parse_transcript(&t, &path).map_err(|e| format!("{side}: {e}")))
        .transpose()
}

/// The requests of runs `a` and `b` compared; None when neither run has a transcript.
pub fn compare_requests(a: &Path, b: &Path) -> Option<RequestComparison> {
    let (ea, eb) = match (entries("A", a), entries("B", b)) {
        (Ok(None), Ok(None)) => return None,
        (Err(why), _) | (_, Err(why)) => return Some(RequestComparison::NotCompared { why }),
        (Ok(ea), Ok(eb)) => (ea.unwrap_or_default(), eb.unwrap_or_default()),
    };
    let n = ea.len().max(eb.len());
    let parted =
        (0..n).find(|&i| ea.get(i).map(|e| &e.request_hash) != eb.get(i).map(|e| &e.request_hash));
    Some(match parted {
        None => RequestComparison::Same { calls: n },
        Some(call) => RequestComparison::Parted {
            call,
            a: at(ea.get(call)),
            b: at(eb.get(call)),
        },
    })
}

impl RequestComparison {
    /// One line for the terminal report.
    pub fn text(&self) -> String {
        let side = |c: &Option<CallAt>| match c {
            None => "(no more calls)".to_string(),
            Some(c) => match c.decision {
                Some(d) => format!("decision {d} ({})", c.role),
                None => format!("({}, decision not recorded)", c.role),
            },
        };
        match self {
            RequestComparison::Same { calls } => {
                format!("planner requests: all {calls} identical")
            }
            RequestComparison::Parted { call, a, b } => {
                // The decision where the edited flow parted: B's, or A's when B made no call.
                let decision = b.as_ref().or(a.as_ref()).and_then(|c| c.decision);
                let head = match decision {
                    Some(d) => format!("first differing request at decision {d}"),
                    None => "first differing request".to_string(),
                };
                format!(
                    "{head} (call {}): A {}, B {}; the {call} calls before it are identical",
                    call + 1,
                    side(a),
                    side(b)
                )
            }
            RequestComparison::NotCompared { why } => {
                format!("planner requests not compared: {why}")
            }
        }
    }
}
