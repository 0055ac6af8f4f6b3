//! `harnessvln report EVAL_DIR`: `report.html` for an evaluation folder. Episodes that
//! have an event log but no `viewer.html` yet get one, so that every link works.

use std::path::{Path, PathBuf};

use super::ReportError;
use super::budget::{self, family_curves};
use super::eval_data::{EvalData, read_eval};
use super::eval_page::{BudgetView, Viewers, body};
use super::page::{page, write_page};
use super::viewer::write_episode_viewer;
use crate::eval::{AtBudgets, at_budgets_recorded, episode_at_budgets};
use crate::limits::RECORD_FILE_BYTES;
use crate::record::untrusted::{check_regular, is_real_file};

/// Write `<eval_dir>/report.html` and return its path.
pub fn write_eval_report(eval_dir: &Path) -> Result<PathBuf, ReportError> {
    let data = read_eval(eval_dir)?;
    let mut notes = Vec::new();
    let viewers: Viewers = data
        .records
        .iter()
        .map(|r| {
            let ok = data
                .episode_dir(&r.episode_id)
                .is_some_and(|dir| ensure_viewer(dir, &mut notes));
            (r.episode_id.clone(), ok)
        })
        .collect();
    let budget = budget_view(&data, &mut notes);
    let html = page(
        &format!("HarnessVLN evaluation {}", dir_name(eval_dir)),
        &body(&data, &budget, &viewers, &notes),
    );
    let out = eval_dir.join("report.html");
    write_page(&out, "evaluation report", &html)?;
    Ok(out)
}

fn dir_name(dir: &Path) -> String {
    dir.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}

fn ensure_viewer(dir: &Path, notes: &mut Vec<String>) -> bool {
    // Only a viewer.html that is a file of the folder counts; a symlink is replaced.
    if is_real_file(&dir.join("viewer.html")) {
        return true;
    }
    if std::fs::symlink_metadata(dir.join("events.jsonl")).is_err() {
        return false;
    }
    match write_episode_viewer(dir) {
        Ok(_) => true,
        Err(e) => {
            notes.push(format!("viewer not written: {e}"));
            false
        }
    }
}

/// The step cap: the largest the runs had, and never below an episode's length.
fn step_cap(d: &EvalData) -> u64 {
    let caps = d.summary.provenance.max_steps.iter().copied();
    let recorded = d.records.iter().filter_map(|r| {
        r.metrics
            .get("max_steps")
            .and_then(serde_json::Value::as_u64)
    });
    let lengths = d.records.iter().map(|r| r.metrics().steps);
    caps.chain(recorded).chain(lengths).max().unwrap_or(1)
}

fn budget_view(d: &EvalData, notes: &mut Vec<String>) -> BudgetView {
    let budgets = budget::budgets(step_cap(d));
    let mut exact = 0;
    let per_episode: Vec<(String, AtBudgets)> = d
        .records
        .iter()
        .map(|r| {
            let m = r.metrics();
            // The rebuild reads metrics.json itself: only a regular file of a real folder.
            let rebuilt = match d.episode_dir(&r.episode_id) {
                None => Err("no episode folder".to_string()),
                Some(dir) => check_regular(&dir.join("metrics.json"), RECORD_FILE_BYTES)
                    .map_err(|e| e.to_string())
                    .and_then(|_| episode_at_budgets(dir, &budgets).map_err(|e| e.to_string())),
            };
            let at = match rebuilt {
                Ok(at) => {
                    exact += 1;
                    at
                }
                Err(e) => {
                    notes.push(format!(
                        "step-budget curve, episode {}: {e}; its recorded outcome counts from its last step",
                        r.episode_id
                    ));
                    at_budgets_recorded(m.success, m.oracle_success, m.steps, &budgets)
                }
            };
            (r.family.clone(), at)
        })
        .collect();
    BudgetView {
        curves: family_curves(&per_episode, budgets.len()),
        budgets,
        exact,
        total: d.records.len(),
    }
}
