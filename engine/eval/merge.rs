//! `harnessvln merge DIR1 DIR2 ... --out DIR`: join shard outputs into one evaluation.
//! An episode present in several inputs must have the same result in each (timing aside);
//! otherwise the merge is refused, because silently picking one would hide a reproducibility
//! problem. The inputs' summaries name their suite's episodes: a merge that lacks some is
//! refused (listing them) unless partial results are asked for, and the merged summary
//! carries the inputs' provenance.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::error::{EvalError, Result, io};
use super::options::{EPISODES_DIR, RESULTS_FILE, SUMMARY_FILE, episode_dir};
use super::provenance::Provenance;
use super::record::{EpisodeRecord, check_metric_ranges};
use super::runner::{write_outputs, write_results};
use super::summary::EvalSummary;
use crate::record::names::terminal_name;
use crate::record::untrusted::{
    check_regular, is_real_dir, read_record_text, read_record_text_opt,
};

#[derive(Debug)]
pub struct MergeOutcome {
    pub out: PathBuf,
    pub records: Vec<EpisodeRecord>,
    /// Episodes found in more than one input (with identical results).
    pub duplicates: usize,
    /// Suite episodes in no input (empty unless partial results were allowed).
    pub missing: Vec<String>,
    /// Episodes in the suite the inputs ran.
    pub suite_episodes: usize,
    pub summary: EvalSummary,
}

/// Whether `merge` insists on every episode of the suite.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Completeness {
    /// Refuse a merge that lacks an episode of the suite.
    Required,
    /// Merge what is there (`--allow-partial`); the outcome lists what is missing.
    AllowPartial,
}

/// The records of one eval output, last line per episode winning (a resumed run may have
/// appended an episode twice before its final rebuild).
pub fn read_results(dir: &Path) -> Result<Vec<EpisodeRecord>> {
    let path = dir.join(RESULTS_FILE);
    let text = read_record_text(&path)?;
    let mut by_id: BTreeMap<String, EpisodeRecord> = BTreeMap::new();
    for (n, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let at = || PathBuf::from(format!("{}:{}", path.display(), n + 1));
        let rec: EpisodeRecord =
            serde_json::from_str(line).map_err(|cause| EvalError::Json { path: at(), cause })?;
        check_metric_ranges(&rec.metrics).map_err(|detail| EvalError::RunFolder {
            path: at(),
            detail: format!("episode {}: {detail}", terminal_name(&rec.episode_id)),
        })?;
        by_id.insert(rec.episode_id.clone(), rec);
    }
    Ok(by_id.into_values().collect())
}

/// Refuse a tree with anything but real folders and regular files in it, before anything
/// is written: a symlink would link or copy what it points to, outside the shard, into the
/// merge, and a FIFO would block the copy.
fn check_tree(from: &Path) -> Result<()> {
    if !is_real_dir(from) {
        check_regular(from, u64::MAX)?;
    }
    for item in std::fs::read_dir(from).map_err(io("list", from))? {
        let src = item.map_err(io("list", from))?.path();
        if is_real_dir(&src) {
            check_tree(&src)?;
        } else {
            check_regular(&src, u64::MAX)?;
        }
    }
    Ok(())
}

/// Copy a tree checked by [`check_tree`]: hard links where the filesystem allows, else copies.
fn copy_tree(from: &Path, to: &Path) -> Result<()> {
    std::fs::create_dir_all(to).map_err(io("create directory", to))?;
    for item in std::fs::read_dir(from).map_err(io("list", from))? {
        let src = item.map_err(io("list", from))?.path();
        let Some(name) = src.file_name() else {
            continue;
        };
        let dst = to.join(name);
        if is_real_dir(&src) {
            copy_tree(&src, &dst)?;
        } else {
            check_regular(&src, u64::MAX)?;
            if std::fs::hard_link(&src, &dst).is_err() {
                // Different filesystems: fall back to a copy.
                std::fs::copy(&src, &dst).map_err(io("copy", &src))?;
            }
        }
    }
    Ok(())
}

/// The provenance recorded in `dir/summary.json`, `None` when there is no summary (the eval
/// was stopped before its end); a summary that cannot be read is an error.
fn read_provenance(dir: &Path) -> Result<Option<Provenance>> {
    #[derive(serde::Deserialize)]
    struct WithProvenance {
        provenance: Provenance,
    }
    let path = dir.join(SUMMARY_FILE);
    let Some(text) = read_record_text_opt(&path)? else {
        return Ok(None);
    };
    let s: WithProvenance =
        serde_json::from_str(&text).map_err(|cause| EvalError::Json { path, cause })?;
    Ok(Some(s.provenance))
}

/// The suite's episode ids, the same in every input that names them.
fn suite_episodes(inputs: &[PathBuf], provenance: &[Option<Provenance>]) -> Result<Vec<String>> {
    let mut found: Option<(&Path, &Vec<String>)> = None;
    for (dir, p) in inputs.iter().zip(provenance) {
        let Some(p) = p.as_ref().filter(|p| !p.suite_episodes.is_empty()) else {
            continue;
        };
        match found {
            None => found = Some((dir, &p.suite_episodes)),
            Some((first, ids)) if *ids != p.suite_episodes => {
                return Err(EvalError::Invalid(format!(
                    "merge: {} and {} come from different suites ({} and {} episodes)",
                    first.display(),
                    dir.display(),
                    ids.len(),
                    p.suite_episodes.len()
                )));
            }
            Some(_) => {}
        }
    }
    found.map(|(_, ids)| ids.clone()).ok_or_else(|| {
        EvalError::Invalid(
            "merge: no input has a summary.json naming its suite's episodes, so completeness \
             cannot be checked; finish the shards (eval --resume) or pass --allow-partial"
                .into(),
        )
    })
}

/// Shards of one evaluation ran with the same flags; a mix would make a table of two setups.
fn check_same_flags(inputs: &[PathBuf], provenance: &[Option<Provenance>]) -> Result<()> {
    let mut known = inputs
        .iter()
        .zip(provenance)
        .filter_map(|(d, p)| p.as_ref().map(|p| (d, &p.overrides)));
    let Some((first, flags)) = known.next() else {
        return Ok(());
    };
    match known.find(|(_, o)| *o != flags) {
        Some((dir, other)) => Err(EvalError::Invalid(format!(
            "merge: {} ran with flags [{}] but {} with [{}]",
            first.display(),
            flags.join(" "),
            dir.display(),
            other.join(" ")
        ))),
        None => Ok(()),
    }
}

pub fn merge(inputs: &[PathBuf], out: &Path, completeness: Completeness) -> Result<MergeOutcome> {
    if inputs.is_empty() {
        return Err(EvalError::Invalid(
            "merge: give at least one eval output folder".into(),
        ));
    }
    let provenance: Vec<Option<Provenance>> = inputs
        .iter()
        .map(|d| read_provenance(d))
        .collect::<Result<_>>()?;
    check_same_flags(inputs, &provenance)?;
    let mut merged: BTreeMap<String, (EpisodeRecord, PathBuf)> = BTreeMap::new();
    let mut duplicates = 0;
    for dir in inputs {
        for rec in read_results(dir)? {
            match merged.get(&rec.episode_id) {
                Some((prev, from)) => {
                    if prev.comparable() != rec.comparable() {
                        return Err(EvalError::MergeConflict {
                            episode: rec.episode_id.clone(),
                            first: from.clone(),
                            second: dir.clone(),
                        });
                    }
                    duplicates += 1;
                }
                None => {
                    merged.insert(rec.episode_id.clone(), (rec, dir.clone()));
                }
            }
        }
    }
    let expected = match (suite_episodes(inputs, &provenance), completeness) {
        (Ok(ids), _) => ids,
        (Err(_), Completeness::AllowPartial) => Vec::new(),
        (Err(e), Completeness::Required) => return Err(e),
    };
    if let Some(stray) = merged
        .keys()
        .find(|id| !expected.is_empty() && expected.binary_search(id).is_err())
    {
        return Err(EvalError::Invalid(format!(
            "merge: episode '{stray}' ({}) is not in the suite of the other inputs",
            merged[stray].1.display()
        )));
    }
    let missing: Vec<String> = expected
        .iter()
        .filter(|id| !merged.contains_key(*id))
        .cloned()
        .collect();
    if !missing.is_empty() && completeness == Completeness::Required {
        return Err(EvalError::Incomplete {
            missing,
            expected: expected.len(),
        });
    }
    let episodes = out.join(EPISODES_DIR);
    if episodes.is_dir()
        && std::fs::read_dir(&episodes)
            .map_err(io("list", &episodes))?
            .next()
            .is_some()
    {
        return Err(EvalError::Invalid(format!(
            "merge: {} already holds episodes; choose an empty --out",
            out.display()
        )));
    }
    // Every source folder is checked before anything is written.
    let mut sources = Vec::new();
    for (id, (_, from)) in &merged {
        let src = episode_dir(from, id);
        if std::fs::symlink_metadata(&src).is_ok() {
            check_tree(&src)?;
            sources.push((src, episode_dir(out, id)));
        }
    }
    std::fs::create_dir_all(&episodes).map_err(io("create directory", &episodes))?;
    for (src, dst) in &sources {
        copy_tree(src, dst)?;
    }
    let records: Vec<EpisodeRecord> = merged.into_values().map(|(r, _)| r).collect();
    write_results(out, &records)?;
    let labelled: Vec<(String, Option<Provenance>)> = inputs
        .iter()
        .map(|d| d.display().to_string())
        .zip(provenance)
        .collect();
    let mut provenance = Provenance::merged(&labelled);
    for r in &records {
        provenance
            .scenario_sha256
            .insert(r.episode_id.clone(), r.scenario_sha256.clone());
    }
    let provenance = provenance.with_runs(out, &records);
    let summary = write_outputs(out, &records, provenance)?;
    Ok(MergeOutcome {
        out: out.to_path_buf(),
        records,
        duplicates,
        missing,
        suite_episodes: expected.len(),
        summary,
    })
}
