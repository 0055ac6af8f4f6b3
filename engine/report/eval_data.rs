//! Reading an evaluation folder for its report: the episode records of `results.jsonl` (or,
//! for a folder of bare run folders, records built from each `metrics.json` the way eval
//! builds them), the provenance of `summary.json`, and what each episode's `run.json` says
//! about perception profile and harness switches. The numbers are recomputed with
//! `EvalSummary::build`, the function that writes `table.md`, so the page and the table
//! cannot disagree.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use serde_json::Value;

use super::ReportError;
use super::run_folder::read_json_opt;
use crate::eval::episode_folder_name;
use crate::eval::record::{EpisodeMeta, from_run_folder};
use crate::eval::{
    EPISODES_DIR, EpisodeRecord, EvalSummary, Provenance, RESULTS_FILE, SUMMARY_FILE, read_results,
};
use crate::record::untrusted::{is_real_dir, read_record_text};

/// One evaluation folder, read.
pub struct EvalData {
    pub dir: PathBuf,
    pub records: Vec<EpisodeRecord>,
    pub summary: EvalSummary,
    /// Distinct values over the episodes' run.json, for the header.
    pub profiles: Vec<String>,
    pub switches: Vec<String>,
    /// Episode folders that exist on disk (real folders, not symlinks), by folder name.
    pub episode_dirs: BTreeMap<String, PathBuf>,
    pub notes: Vec<String>,
}

impl EvalData {
    /// The folder of episode `id`, named the way eval names it ([`episode_folder_name`]);
    /// None when there is no such folder (or only a symlink, which is not followed).
    pub fn episode_dir(&self, id: &str) -> Option<&Path> {
        self.episode_dirs
            .get(&episode_folder_name(id))
            .map(PathBuf::as_path)
    }
}

/// Whether `dir` looks like an evaluation folder (has `episodes/`).
pub fn is_eval_dir(dir: &Path) -> bool {
    dir.join(EPISODES_DIR).is_dir()
}

fn list_episode_dirs(
    dir: &Path,
    notes: &mut Vec<String>,
) -> Result<BTreeMap<String, PathBuf>, ReportError> {
    let ep_dir = dir.join(EPISODES_DIR);
    let entries = std::fs::read_dir(&ep_dir).map_err(|cause| ReportError::Read {
        what: "episodes folder",
        path: ep_dir.clone(),
        cause,
    })?;
    let mut out = BTreeMap::new();
    for e in entries.filter_map(Result::ok) {
        let p = e.path();
        let name = e.file_name().to_string_lossy().into_owned();
        // `.partial-*` folders are episodes eval is still running (or abandoned).
        if name.starts_with('.') {
            continue;
        }
        if p.is_symlink() {
            notes.push(format!(
                "episodes/{name} is a symlink; not followed, left out of the report"
            ));
        } else if is_real_dir(&p) {
            out.insert(name, p);
        }
    }
    Ok(out)
}

/// Records from `metrics.json` files, for folders that were never merged by eval: the
/// family is the task kind, as a suite without `family:` would have it.
fn records_from_metrics(
    dirs: &BTreeMap<String, PathBuf>,
    notes: &mut Vec<String>,
) -> Vec<EpisodeRecord> {
    let mut out = Vec::new();
    for (id, dir) in dirs {
        if std::fs::symlink_metadata(dir.join("metrics.json")).is_err() {
            notes.push(format!(
                "episode {id}: no metrics.json (unfinished?); left out of the numbers"
            ));
            continue;
        }
        let kind = read_record_text(&dir.join("metrics.json"))
            .ok()
            .and_then(|t| serde_json::from_str::<Value>(&t).ok())
            .and_then(|m| m.get("task_kind").and_then(Value::as_str).map(String::from))
            .unwrap_or_else(|| "unknown".into());
        let meta = EpisodeMeta {
            id,
            family: &kind,
            task_kind: &kind,
            scenario: "",
            sha256: "",
        };
        match from_run_folder(dir, &meta, None) {
            Ok(r) => out.push(r),
            Err(e) => notes.push(format!("episode {id}: {e}; left out of the numbers")),
        }
    }
    out
}

fn distinct(values: impl Iterator<Item = String>) -> Vec<String> {
    values.collect::<BTreeSet<_>>().into_iter().collect()
}

fn on_off(v: Option<&Value>) -> &'static str {
    match v.and_then(Value::as_bool) {
        Some(true) => "on",
        Some(false) => "off",
        None => "?",
    }
}

/// Read `dir` as an evaluation folder.
pub fn read_eval(dir: &Path) -> Result<EvalData, ReportError> {
    let mut notes = Vec::new();
    let episode_dirs = list_episode_dirs(dir, &mut notes)?;
    let summary_json = read_json_opt(&dir.join(SUMMARY_FILE), "summary.json")?;
    let records = if dir.join(RESULTS_FILE).is_file() {
        read_results(dir).map_err(|e| ReportError::Invalid {
            what: "results.jsonl",
            detail: e.to_string(),
            path: dir.join(RESULTS_FILE),
        })?
    } else {
        notes.push(
            "results.jsonl is missing; families are the episodes' task kinds, read from metrics.json"
                .into(),
        );
        records_from_metrics(&episode_dirs, &mut notes)
    };
    let known: BTreeSet<String> = records
        .iter()
        .map(|r| episode_folder_name(&r.episode_id))
        .collect();
    for name in episode_dirs.keys() {
        if !known.contains(name) && dir.join(RESULTS_FILE).is_file() {
            notes.push(format!(
                "episode folder {name} is not in results.jsonl (unfinished?); left out of the numbers"
            ));
        }
    }
    let provenance = match summary_json.as_ref().and_then(|s| s.get("provenance")) {
        Some(p) => serde_json::from_value::<Provenance>(p.clone()).unwrap_or_else(|e| {
            notes.push(format!(
                "summary.json provenance is unreadable ({e}); rebuilt from run.json"
            ));
            Provenance::default().with_runs(dir, &records)
        }),
        None => {
            if summary_json.is_none() {
                notes.push(
                    "summary.json is missing; provenance is rebuilt from each run.json".into(),
                );
            }
            Provenance::default().with_runs(dir, &records)
        }
    };
    let runs: Vec<Value> = records
        .iter()
        .filter_map(|r| episode_dirs.get(&episode_folder_name(&r.episode_id)))
        .filter_map(|d| {
            read_json_opt(&d.join("run.json"), "run.json")
                .ok()
                .flatten()
        })
        .collect();
    let profiles = distinct(runs.iter().filter_map(|r| {
        r.pointer("/perception/profile")
            .and_then(Value::as_str)
            .map(String::from)
    }));
    let switches = distinct(runs.iter().filter_map(|r| {
        let h = r.get("harness")?;
        Some(format!(
            "memory {}, graph {}, stop validation {}",
            on_off(h.get("memory")),
            on_off(h.get("graph")),
            on_off(h.get("stop_validation"))
        ))
    }));
    let summary = EvalSummary::build(&records, provenance);
    Ok(EvalData {
        dir: dir.to_path_buf(),
        records,
        summary,
        profiles,
        switches,
        episode_dirs,
        notes,
    })
}
