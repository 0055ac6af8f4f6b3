//! Which episodes of a file become the suite: `--episodes-list ids.json` (a subset by id) and
//! `--sample N --seed S`, a stratified draw that takes scenes in turn so a small sample still
//! spans many scenes. A sample's ids are written with a checksum so a later run can prove it
//! evaluated the same subset.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use serde::{Deserialize, Serialize};
use serde_json::Value;

use super::super::rng::SplitMix64;
use super::episode::ImportedEpisode;
use super::error::{ImportError, Result};
use super::read::{self, Id};
use crate::record::sha256_hex;

/// What `sample.json` holds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SampleFile {
    pub source: String,
    pub sample: usize,
    pub seed: u64,
    /// Suite ids, sorted.
    pub ids: Vec<String>,
    /// sha256 of the sorted ids joined by newlines.
    pub sha256: String,
}

/// sha256 of the ids, sorted and joined by newlines (the order they were drawn in does not
/// matter).
pub fn checksum(ids: &[String]) -> String {
    let mut sorted = ids.to_vec();
    sorted.sort();
    sha256_hex(sorted.join("\n").as_bytes())
}

/// The ids of an `--episodes-list` file: a JSON list of ids (dataset `episode_id`s or suite
/// ids), or a `sample.json` whose checksum must match its ids.
pub fn read_id_list(path: &Path) -> Result<Vec<String>> {
    let doc = read::read_json(path)?;
    let bad = |field: &str, message: String| ImportError::File {
        path: path.to_path_buf(),
        field: field.to_string(),
        message,
    };
    let (list, expected) = match &doc {
        Value::Array(_) => (&doc, None),
        Value::Object(o) => (
            o.get("ids").ok_or_else(|| {
                bad(
                    "ids",
                    "expected a list of episode ids, or an object with `ids`".into(),
                )
            })?,
            o.get("sha256").and_then(Value::as_str),
        ),
        _ => {
            return Err(bad(
                "",
                "expected a list of episode ids, or an object with `ids`".into(),
            ));
        }
    };
    let ids: Vec<Id> = read::field(path, "ids", list)?;
    let ids: Vec<String> = ids.iter().map(Id::to_string).collect();
    if let Some(expected) = expected {
        let got = checksum(&ids);
        if got != expected {
            return Err(bad(
                "sha256",
                format!(
                    "{expected} does not match the ids listed (their sha256 is {got}); the list was edited"
                ),
            ));
        }
    }
    Ok(ids)
}

/// The episodes named by `ids` (a suite id or, when unambiguous, a dataset episode id), in
/// file order. Every id must name an episode.
pub fn by_list(
    episodes: Vec<ImportedEpisode>,
    ids: &[String],
    list: &Path,
) -> Result<Vec<ImportedEpisode>> {
    let wanted: BTreeSet<&str> = ids.iter().map(String::as_str).collect();
    let mut found: BTreeSet<&str> = BTreeSet::new();
    let mut by_source: BTreeMap<&str, usize> = BTreeMap::new();
    for e in &episodes {
        *by_source.entry(e.source_id.as_str()).or_default() += 1;
    }
    let mut ambiguous = Vec::new();
    let mut keep = vec![false; episodes.len()];
    for (k, e) in episodes.iter().enumerate() {
        if let Some(id) = wanted.get(e.id.as_str()) {
            found.insert(id);
            keep[k] = true;
        } else if let Some(id) = wanted.get(e.source_id.as_str()) {
            if by_source[e.source_id.as_str()] > 1 {
                ambiguous.push(e.source_id.clone());
                continue;
            }
            found.insert(id);
            keep[k] = true;
        }
    }
    if let Some(id) = ambiguous.first() {
        return Err(ImportError::Invalid(format!(
            "--episodes-list {}: episode_id `{id}` appears in several scenes; list suite ids (e.g. objnav-<scene>-{id}) instead",
            list.display()
        )));
    }
    let missing: Vec<&str> = wanted.difference(&found).copied().collect();
    if !missing.is_empty() {
        let shown: Vec<&str> = missing.iter().take(5).copied().collect();
        return Err(ImportError::Invalid(format!(
            "--episodes-list {}: {} id(s) name no episode of the file: {}{}",
            list.display(),
            missing.len(),
            shown.join(", "),
            if missing.len() > shown.len() {
                ", ..."
            } else {
                ""
            }
        )));
    }
    Ok(episodes
        .into_iter()
        .zip(keep)
        .filter_map(|(e, k)| k.then_some(e))
        .collect())
}

/// `n` episodes drawn scene by scene: scenes in a seeded order, each scene's episodes
/// shuffled by the seed, then one episode from each scene in turn until `n` are drawn.
/// Returned in the order drawn; fewer than `n` when the file has fewer.
pub fn stratified(episodes: Vec<ImportedEpisode>, n: usize, seed: u64) -> Vec<ImportedEpisode> {
    let mut by_scene: BTreeMap<String, Vec<ImportedEpisode>> = BTreeMap::new();
    for e in episodes {
        by_scene.entry(e.scene_id.clone()).or_default().push(e);
    }
    let mut rng = SplitMix64::fork(seed, 0x5A4D_504C);
    let mut scenes: Vec<Vec<ImportedEpisode>> = by_scene.into_values().collect();
    rng.shuffle(&mut scenes);
    for group in &mut scenes {
        rng.shuffle(group);
        group.reverse(); // pop() takes from the front of the shuffled order
    }
    // `n` is the user's number (`--sample 100000000`); allocate by what the file holds.
    let total: usize = scenes.iter().map(Vec::len).sum();
    let mut out = Vec::with_capacity(n.min(total));
    while out.len() < n && scenes.iter().any(|g| !g.is_empty()) {
        for group in &mut scenes {
            if out.len() == n {
                break;
            }
            if let Some(e) = group.pop() {
                out.push(e);
            }
        }
    }
    out
}
