//! Provenance of an evaluation: what was run, with which code, planner, seed, success
//! distances and step cap. The last three are printed before the first episode starts so a
//! wrong setting is caught immediately, not after a night of runs.

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

use serde::{Deserialize, Serialize};
use serde_yaml::Value;

use super::error::{EvalError, Result, io};
use super::options::{EvalOptions, episode_dir};
use super::record::{EpisodeRecord, RUN_FILE};
use super::suite::{Suite, SuiteEntry};
use crate::state::HarnessConfig;

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    pub suite: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<String>,
    /// Every episode id of the suite, sorted (a shard's summary lists the whole suite, so
    /// `merge` can tell which episodes are missing).
    #[serde(default)]
    pub suite_episodes: Vec<String>,
    /// The eval folders a `merge` joined.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub merged_from: Vec<String>,
    /// Revision of the project checkout eval ran from (None outside a git checkout; several,
    /// comma-separated, when merged shards ran from different checkouts).
    pub git_rev: Option<String>,
    /// Revisions the episode runs recorded in their run.json.
    #[serde(default)]
    pub run_git_revs: Vec<String>,
    pub planners: Vec<String>,
    pub seeds: Vec<u64>,
    /// Task kind -> distinct success distances (metres).
    pub success_distance_m: BTreeMap<String, Vec<f64>>,
    pub max_steps: Vec<u64>,
    /// Flags forwarded to every run (the variant of an ablation).
    pub overrides: Vec<String>,
    pub scenario_sha256: BTreeMap<String, String>,
    /// `--planner replay --from`: the evaluation whose recordings were replayed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub replayed_from: Option<String>,
    /// `--reuse`: the evaluation whose recorded calls answered the unchanged requests.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reused_from: Option<String>,
    /// `--planner-config`: sha256 of the file every episode was given (its path is in
    /// `overrides`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub planner_config_sha256: Option<String>,
    /// The price table the cost was computed at (USD per million tokens).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub prices: Option<crate::planner::PriceTable>,
    #[serde(skip)]
    pub(crate) per_episode_max_steps: BTreeMap<String, u64>,
}

fn push_unique<T: PartialEq>(v: &mut Vec<T>, x: T) {
    if !v.contains(&x) {
        v.push(x);
    }
}

fn sort_f64(v: &mut [f64]) {
    v.sort_by(|a, b| a.total_cmp(b));
}

/// HEAD of the project the binary runs (not of the working directory, which on a cluster
/// node is wherever the job started).
fn git_rev() -> Option<String> {
    let out = Command::new("git")
        .arg("-C")
        .arg(crate::python::project_root())
        .args(["rev-parse", "HEAD"])
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

/// The config default by task kind (combined tasks end at an object: the ObjectNav radius).
fn default_success_distance(kind: &str, config: &HarnessConfig) -> f64 {
    if kind == "instruction" {
        config.sim.success_distance_instruction_m
    } else {
        config.sim.success_distance_objectnav_m
    }
}

impl Provenance {
    /// From the scenario files and the forwarded flags, before anything runs. A scenario
    /// file that cannot be read or is not YAML is an error here, not a default step cap.
    pub fn planned(
        suite: &Suite,
        entries: &[SuiteEntry],
        opts: &EvalOptions,
    ) -> Result<Provenance> {
        let mut p = Provenance {
            suite: suite.source.display().to_string(),
            shard: opts.shard.map(|s| format!("{}/{}", s.index, s.count)),
            suite_episodes: suite.entries.iter().map(|e| e.id.clone()).collect(),
            git_rev: git_rev(),
            overrides: opts.overrides.args(),
            replayed_from: opts
                .overrides
                .replay_from
                .as_ref()
                .map(|p| p.display().to_string()),
            reused_from: opts
                .overrides
                .reuse_from
                .as_ref()
                .map(|p| p.display().to_string()),
            prices: opts.prices.clone(),
            planner_config_sha256: opts
                .overrides
                .planner_config
                .as_ref()
                .and_then(|p| std::fs::read(p).ok())
                .map(|b| crate::record::sha256_hex(&b)),
            ..Provenance::default()
        };
        let config = HarnessConfig::default();
        let default_cap = u64::from(config.sim.max_steps);
        for e in entries {
            p.scenario_sha256.insert(e.id.clone(), e.sha256.clone());
            let text = std::fs::read_to_string(&e.path).map_err(io("read scenario", &e.path))?;
            let doc: Value = serde_yaml::from_str(&text).map_err(|cause| EvalError::Yaml {
                path: e.path.clone(),
                cause,
            })?;
            let limits = doc.get("limits");
            let cap = opts
                .overrides
                .max_steps
                .map(u64::from)
                .or_else(|| {
                    limits
                        .and_then(|l| l.get("max_steps"))
                        .and_then(Value::as_u64)
                })
                .unwrap_or(default_cap);
            p.per_episode_max_steps.insert(e.id.clone(), cap);
            push_unique(&mut p.max_steps, cap);
            let sd = limits
                .and_then(|l| l.get("success_distance"))
                .and_then(Value::as_f64)
                .unwrap_or_else(|| default_success_distance(&e.task_kind, &config));
            let list = p.success_distance_m.entry(e.task_kind.clone()).or_default();
            push_unique(list, sd);
            let seed = opts
                .overrides
                .seed
                .or_else(|| doc.get("seed").and_then(Value::as_u64))
                .unwrap_or(0);
            push_unique(&mut p.seeds, seed);
            let planner = opts
                .overrides
                .planner
                .map(|k| k.as_str().to_string())
                .unwrap_or_else(|| {
                    doc.get("planner")
                        .and_then(|pl| pl.get("kind"))
                        .and_then(Value::as_str)
                        .unwrap_or("heuristic")
                        .to_string()
                });
            push_unique(&mut p.planners, planner);
        }
        p.normalise();
        Ok(p)
    }

    fn normalise(&mut self) {
        self.suite_episodes.sort();
        self.max_steps.sort_unstable();
        self.seeds.sort_unstable();
        self.planners.sort();
        self.run_git_revs.sort();
        for v in self.success_distance_m.values_mut() {
            sort_f64(v);
        }
    }

    /// The provenance of a merge: what the inputs agree on, the union of the rest (`merge`
    /// has checked that they share one suite and one set of flags). `None` entries are inputs
    /// without a summary.json (a shard stopped before its end).
    pub fn merged(inputs: &[(String, Option<Provenance>)]) -> Provenance {
        let known: Vec<&Provenance> = inputs.iter().filter_map(|(_, p)| p.as_ref()).collect();
        let joined = |values: Vec<String>| -> Option<String> {
            let mut unique: Vec<String> = Vec::new();
            for v in values {
                push_unique(&mut unique, v);
            }
            unique.sort();
            (!unique.is_empty()).then(|| unique.join(", "))
        };
        let mut p = Provenance {
            suite: joined(known.iter().map(|p| p.suite.clone()).collect()).unwrap_or_default(),
            suite_episodes: known
                .iter()
                .map(|p| &p.suite_episodes)
                .find(|ids| !ids.is_empty())
                .cloned()
                .unwrap_or_default(),
            merged_from: inputs.iter().map(|(dir, _)| dir.clone()).collect(),
            git_rev: joined(known.iter().filter_map(|p| p.git_rev.clone()).collect()),
            overrides: known
                .first()
                .map(|p| p.overrides.clone())
                .unwrap_or_default(),
            replayed_from: known.iter().find_map(|p| p.replayed_from.clone()),
            reused_from: known.iter().find_map(|p| p.reused_from.clone()),
            prices: known.iter().find_map(|p| p.prices.clone()),
            ..Provenance::default()
        };
        for k in &known {
            for v in &k.run_git_revs {
                push_unique(&mut p.run_git_revs, v.clone());
            }
            for v in &k.planners {
                push_unique(&mut p.planners, v.clone());
            }
            for &v in &k.seeds {
                push_unique(&mut p.seeds, v);
            }
            for &v in &k.max_steps {
                push_unique(&mut p.max_steps, v);
            }
            for (kind, list) in &k.success_distance_m {
                let into = p.success_distance_m.entry(kind.clone()).or_default();
                for &d in list {
                    push_unique(into, d);
                }
            }
        }
        p.normalise();
        p
    }

    pub fn max_steps_for(&self, id: &str) -> Option<f64> {
        self.per_episode_max_steps.get(id).map(|&n| n as f64)
    }

    /// Replace the planned values with what the runs recorded in run.json, where they did.
    pub fn with_runs(mut self, out: &Path, records: &[EpisodeRecord]) -> Provenance {
        let mut seen_any = false;
        let (mut planners, mut seeds, mut caps, mut sds) =
            (Vec::new(), Vec::new(), Vec::new(), BTreeMap::new());
        for r in records {
            let path = episode_dir(out, &r.episode_id).join(RUN_FILE);
            let Some(run) = std::fs::read_to_string(&path)
                .ok()
                .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
            else {
                continue;
            };
            seen_any = true;
            if let Some(rev) = run.get("git_rev").and_then(|v| v.as_str()) {
                push_unique(&mut self.run_git_revs, rev.to_string());
            }
            if let Some(pl) = run.get("planner") {
                let kind = pl.get("kind").and_then(|v| v.as_str()).unwrap_or("unknown");
                let model = pl
                    .get("model")
                    .and_then(|v| v.as_str())
                    .filter(|m| !m.is_empty());
                push_unique(
                    &mut planners,
                    model.map_or(kind.to_string(), |m| format!("{kind}:{m}")),
                );
            }
            if let Some(s) = run.get("seed").and_then(|v| v.as_u64()) {
                push_unique(&mut seeds, s);
            }
            if let Some(n) = run.get("max_steps").and_then(|v| v.as_u64()) {
                push_unique(&mut caps, n);
            }
            if let Some(d) = run.get("success_distance_m").and_then(|v| v.as_f64()) {
                let list: &mut Vec<f64> = sds.entry(r.task_kind.clone()).or_default();
                push_unique(list, d);
            }
        }
        if seen_any {
            if !planners.is_empty() {
                self.planners = planners;
            }
            if !seeds.is_empty() {
                self.seeds = seeds;
            }
            if !caps.is_empty() {
                self.max_steps = caps;
            }
            if !sds.is_empty() {
                self.success_distance_m = sds;
            }
        }
        self.normalise();
        self
    }

    fn list<T: std::fmt::Display>(v: &[T]) -> String {
        v.iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The start-of-run line: success distances, step cap and seed.
    pub fn header(&self) -> String {
        let sd = self
            .success_distance_m
            .iter()
            .map(|(k, v)| format!("{k} {} m", Self::list(v)))
            .collect::<Vec<_>>()
            .join("; ");
        format!(
            "eval: {} episodes{} | success distance: {sd} | step cap: {} | seed: {} | planner: {}",
            self.scenario_sha256.len(),
            self.shard
                .as_ref()
                .map(|s| format!(" (shard {s})"))
                .unwrap_or_default(),
            Self::list(&self.max_steps),
            Self::list(&self.seeds),
            Self::list(&self.planners),
        )
    }
}
