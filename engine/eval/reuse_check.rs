//! `eval --reuse EVAL_DIR`, checked before any episode starts: an LLM planner, a source
//! other than the output, and a recorded episode folder (with its transcripts.jsonl) for
//! every episode to run, matched by episode id.

use super::error::{EvalError, Result};
use super::options::{EvalOptions, episode_dir};
use super::suite::SuiteEntry;
use crate::planner::transcript::TRANSCRIPT_FILE;
use crate::record::untrusted::{is_real_dir, is_real_file};
use crate::scenario::PlannerKind;

pub fn check_reuse(opts: &EvalOptions, entries: &[SuiteEntry]) -> Result<()> {
    let o = &opts.overrides;
    let Some(from) = &o.reuse_from else {
        return Ok(());
    };
    if let Some(kind) = o.planner.filter(|k| *k != PlannerKind::Llm) {
        return Err(EvalError::Invalid(format!(
            "eval: --reuse answers the calls of an LLM planner; --planner is {} (use --planner llm)",
            kind.as_str()
        )));
    }
    if !is_real_dir(from) {
        return Err(EvalError::Invalid(format!(
            "eval: --reuse: the recorded evaluation folder is missing or not a folder ({})",
            from.display()
        )));
    }
    if crate::record::same_folder(from, &opts.out) {
        return Err(EvalError::Invalid(format!(
            "eval: the reused evaluation and --out must be different folders ({})",
            from.display()
        )));
    }
    let missing: Vec<&str> = entries
        .iter()
        .filter(|e| {
            let dir = episode_dir(from, &e.id);
            !(is_real_dir(&dir) && is_real_file(&dir.join(TRANSCRIPT_FILE)))
        })
        .map(|e| e.id.as_str())
        .collect();
    if !missing.is_empty() {
        return Err(EvalError::Invalid(format!(
            "eval: --reuse: no recorded planner calls (episodes/<id>/{TRANSCRIPT_FILE}) for {} of {} episodes: {} ({})",
            missing.len(),
            entries.len(),
            missing.join(", "),
            from.display()
        )));
    }
    Ok(())
}
