//! `harnessvln merge DIR1 DIR2 ... --out DIR`: join shard outputs into one evaluation.
//! An episode present in several inputs must have the same result in each (timing aside);
//! otherwise the merge is refused, because silently picking one would hide a reproducibility
//! problem.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::error::{EvalError, Result, io};
use super::options::{EPISODES_DIR, RESULTS_FILE};
use super::provenance::Provenance;
use super::record::EpisodeRecord;
use super::runner::{write_outputs, write_results};
use super::summary::EvalSummary;

#[derive(Debug)]
pub struct MergeOutcome {
    pub out: PathBuf,
    pub records: Vec<EpisodeRecord>,
    /// Episodes found in more than one input (with identical results).
    pub duplicates: usize,
    pub summary: EvalSummary,
}

/// The records of one eval output, last line per episode winning (a resumed run may have
/// appended an episode twice before its final rebuild).
pub fn read_results(dir: &Path) -> Result<Vec<EpisodeRecord>> {
    let path = dir.join(RESULTS_FILE);
    let text = std::fs::read_to_string(&path).map_err(io("read results", &path))?;
    let mut by_id: BTreeMap<String, EpisodeRecord> = BTreeMap::new();
    for (n, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let rec: EpisodeRecord = serde_json::from_str(line).map_err(|source| EvalError::Json {
            path: PathBuf::from(format!("{}:{}", path.display(), n + 1)),
            source,
        })?;
        by_id.insert(rec.episode_id.clone(), rec);
    }
    Ok(by_id.into_values().collect())
}

fn copy_tree(from: &Path, to: &Path) -> Result<()> {
    std::fs::create_dir_all(to).map_err(io("create directory", to))?;
    for item in std::fs::read_dir(from).map_err(io("list", from))? {
        let src = item.map_err(io("list", from))?.path();
        let Some(name) = src.file_name() else {
            continue;
        };
        let dst = to.join(name);
        if src.is_dir() {
            copy_tree(&src, &dst)?;
        } else if std::fs::hard_link(&src, &dst).is_err() {
            // Different filesystems: fall back to a copy.
            std::fs::copy(&src, &dst).map_err(io("copy", &src))?;
        }
    }
    Ok(())
}

pub fn merge(inputs: &[PathBuf], out: &Path) -> Result<MergeOutcome> {
    if inputs.is_empty() {
        return Err(EvalError::Invalid(
            "merge: give at least one eval output folder".into(),
        ));
    }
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
    std::fs::create_dir_all(&episodes).map_err(io("create directory", &episodes))?;
    for (id, (_, from)) in &merged {
        let src = from.join(EPISODES_DIR).join(id);
        if src.is_dir() {
            copy_tree(&src, &episodes.join(id))?;
        }
    }
    let records: Vec<EpisodeRecord> = merged.into_values().map(|(r, _)| r).collect();
    write_results(out, &records)?;
    let mut provenance = Provenance {
        suite: format!(
            "merge of {}",
            inputs
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
        ..Provenance::default()
    };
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
        summary,
    })
}
