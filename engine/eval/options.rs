//! What an evaluation is asked to do: the suite, the output folder layout, parallelism,
//! the flags forwarded to every episode, and the runner process.

use std::path::{Path, PathBuf};
use std::time::Duration;

use super::error::{EvalError, Result};
use super::suite::Shard;
use crate::planner::GateConfig;
use crate::scenario::{DetectorKind, PerceptionProfile, PlannerKind, Scenario, ScenarioError};
use crate::state::Renderer;

pub const EPISODES_DIR: &str = "episodes";
pub const RESULTS_FILE: &str = "results.jsonl";
pub const SUMMARY_FILE: &str = "summary.json";

/// The folder name of episode `id` under `episodes/`: the id itself when it can name a file,
/// else a safe, bounded form of it (see [`crate::record::names::file_name_part`]).
pub fn episode_folder_name(id: &str) -> String {
    crate::record::names::file_name_part(id)
}

/// `OUT/episodes/<folder of id>`.
pub fn episode_dir(out: &Path, id: &str) -> PathBuf {
    out.join(EPISODES_DIR).join(episode_folder_name(id))
}

/// The process that runs one episode: `program args... SCENARIO --out DIR [flags]`.
#[derive(Debug, Clone, PartialEq)]
pub struct RunnerCommand {
    pub program: PathBuf,
    pub args: Vec<String>,
}

impl RunnerCommand {
    /// This executable's `run` subcommand.
    pub fn current_exe() -> Result<RunnerCommand> {
        let program = std::env::current_exe().map_err(|cause| EvalError::Spawn {
            program: "current executable".into(),
            cause,
        })?;
        Ok(RunnerCommand {
            program,
            args: vec!["run".into()],
        })
    }
}

/// The folder of the request gate shared by an evaluation's workers.
pub const LLM_GATE_DIR: &str = ".llm-gate";

/// Command-line overrides of a scenario: the ablation switches, perception, step cap, seed,
/// renderer and the planner's kind, endpoint and limits (absent = the scenario's own). One
/// struct for both commands: `run` applies it to its episode, `eval` forwards it to every
/// episode as `run` flags.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunOverrides {
    pub memory: Option<bool>,
    pub graph: Option<bool>,
    pub stop_validation: Option<bool>,
    pub profile: Option<PerceptionProfile>,
    /// `--detector sensor-model | nanodet`.
    pub detector: Option<DetectorKind>,
    pub max_steps: Option<u32>,
    pub seed: Option<u64>,
    /// `--renderer`: what draws observation frames (absent = the scenario's `sim.renderer`).
    pub renderer: Option<Renderer>,
    /// `--planner heuristic | llm | replay`.
    pub planner: Option<PlannerKind>,
    pub base_url: Option<String>,
    pub model: Option<String>,
    /// The NAME of the variable holding the key (never the key).
    pub api_key_env: Option<String>,
    /// `--planner-config FILE.yaml`: planner settings laid over the scenario's `planner:`
    /// block (the flags above win over both).
    pub planner_config: Option<PathBuf>,
    /// `--llm-timeout`: bound in seconds on one planner call (scenario `call_timeout_s`).
    pub llm_timeout_s: Option<f64>,
    /// `--llm-max-failures`: failed calls in a row before `planner_unavailable`.
    pub llm_max_failures: Option<u32>,
    /// Requests in flight at once over all processes sharing the gate (`--llm-concurrency`).
    pub llm_concurrency: Option<u32>,
    /// Requests started per minute over all processes sharing the gate (`--llm-rpm`).
    pub llm_rpm: Option<u32>,
    /// `--from`: with `run`, the run folder replayed; with `eval`, the evaluation folder whose
    /// episodes are replayed, each from its own `episodes/<id>/transcripts.jsonl`.
    pub replay_from: Option<PathBuf>,
    /// `--reuse`: with `run`, the recorded run whose calls answer this run's while the
    /// requests are byte-identical; with `eval`, the evaluation whose episode folders do so
    /// for the episodes of the same id.
    pub reuse_from: Option<PathBuf>,
}

fn on_off(b: bool) -> String {
    if b { "on".into() } else { "off".into() }
}

impl RunOverrides {
    /// Lays the overrides over the loaded scenario (a `--planner-config` file first, then
    /// the planner flags over it).
    pub fn apply(&self, s: &mut Scenario) -> std::result::Result<(), ScenarioError> {
        if let Some(m) = self.memory {
            s.harness.memory = m;
        }
        if let Some(g) = self.graph {
            s.harness.graph = g;
        }
        if let Some(v) = self.stop_validation {
            s.harness.stop_validation = v;
        }
        if let Some(p) = self.profile {
            s.perception.profile = p;
        }
        if let Some(d) = self.detector {
            s.perception.detector = d;
        }
        if let Some(n) = self.max_steps {
            s.limits.max_steps = Some(n);
        }
        if let Some(seed) = self.seed {
            s.seed = seed;
        }
        if let Some(r) = self.renderer {
            s.config.sim.renderer = r;
        }
        if let Some(path) = &self.planner_config {
            let file = crate::scenario::load_planner_file(path)?;
            s.planner.overlay(&file.spec, file.sets_kind);
        }
        if let Some(kind) = self.planner {
            s.planner.kind = kind;
        }
        if self.base_url.is_some() {
            s.planner.base_url = self.base_url.clone();
        }
        if self.model.is_some() {
            s.planner.model = self.model.clone();
        }
        if self.api_key_env.is_some() {
            s.planner.api_key_env = self.api_key_env.clone();
        }
        if self.llm_timeout_s.is_some() {
            s.planner.call_timeout_s = self.llm_timeout_s;
        }
        if self.llm_max_failures.is_some() {
            s.planner.max_consecutive_failures = self.llm_max_failures;
        }
        if let Some(from) = &self.replay_from {
            s.planner.from = Some(from.display().to_string());
        }
        Ok(())
    }

    /// The request limits, if any, held through the gate folder `dir` (default: one private
    /// to this process).
    pub fn gate(&self, dir: Option<&Path>) -> Option<GateConfig> {
        if self.llm_concurrency.is_none() && self.llm_rpm.is_none() {
            return None;
        }
        let dir = dir.map(Path::to_path_buf).unwrap_or_else(|| {
            std::env::temp_dir().join(format!("harnessvln-gate-{}", std::process::id()))
        });
        Some(GateConfig {
            dir,
            concurrency: self.llm_concurrency,
            rpm: self.llm_rpm,
        })
    }

    /// The overrides as `run` flags (what `eval` hands every episode; `--from` is per
    /// episode, see `episode_args`).
    pub fn args(&self) -> Vec<String> {
        let mut a = Vec::new();
        for (flag, v) in [
            ("--memory", self.memory),
            ("--graph", self.graph),
            ("--stop-validation", self.stop_validation),
        ] {
            if let Some(v) = v {
                a.extend([flag.to_string(), on_off(v)]);
            }
        }
        if let Some(p) = self.profile {
            a.extend(["--profile".into(), p.as_str().to_string()]);
        }
        if let Some(d) = self.detector {
            a.extend(["--detector".into(), d.as_str().to_string()]);
        }
        if let Some(n) = self.max_steps {
            a.extend(["--max-steps".into(), n.to_string()]);
        }
        if let Some(s) = self.seed {
            a.extend(["--seed".into(), s.to_string()]);
        }
        if let Some(t) = self.llm_timeout_s {
            a.extend(["--llm-timeout".into(), t.to_string()]);
        }
        if let Some(n) = self.llm_max_failures {
            a.extend(["--llm-max-failures".into(), n.to_string()]);
        }
        if let Some(k) = self.planner {
            a.extend(["--planner".into(), k.as_str().to_string()]);
        }
        for (flag, v) in [
            ("--base-url", &self.base_url),
            ("--model", &self.model),
            ("--api-key-env", &self.api_key_env),
        ] {
            if let Some(v) = v {
                a.extend([flag.to_string(), v.clone()]);
            }
        }
        if let Some(p) = &self.planner_config {
            a.extend(["--planner-config".into(), p.display().to_string()]);
        }
        for (flag, v) in [
            ("--llm-concurrency", self.llm_concurrency),
            ("--llm-rpm", self.llm_rpm),
        ] {
            if let Some(v) = v {
                a.extend([flag.to_string(), v.to_string()]);
            }
        }
        if let Some(r) = self.renderer {
            a.extend(["--renderer".into(), r.as_str().to_string()]);
        }
        a
    }

    /// The flags that differ per episode: the gate folder every worker shares (under `out`)
    /// and, in a replay, the recorded episode folder.
    pub fn episode_args(&self, out: &Path, episode_id: &str) -> Vec<String> {
        let mut a = Vec::new();
        if self.llm_concurrency.is_some() || self.llm_rpm.is_some() {
            a.extend([
                "--llm-gate".into(),
                out.join(LLM_GATE_DIR).display().to_string(),
            ]);
        }
        if let Some(from) = &self.replay_from {
            a.extend([
                "--from".into(),
                episode_dir(from, episode_id).display().to_string(),
            ]);
        }
        if let Some(from) = &self.reuse_from {
            a.extend([
                "--reuse".into(),
                episode_dir(from, episode_id).display().to_string(),
            ]);
        }
        a
    }
}

#[derive(Debug, Clone)]
pub struct EvalOptions {
    pub suite: PathBuf,
    pub out: PathBuf,
    pub jobs: usize,
    pub shard: Option<Shard>,
    pub resume: bool,
    pub overrides: RunOverrides,
    pub runner: RunnerCommand,
    /// Draw the progress bar (stderr) and the header lines.
    pub progress: bool,
    /// Wall-clock limit per episode: a runner still going after it is killed and the episode
    /// recorded as an error, so one hung episode cannot stall a benchmark.
    pub episode_timeout: Duration,
    /// Prices of the planner's tokens, for the cost in summary.json and the progress line.
    pub prices: Option<crate::planner::PriceTable>,
}

/// Default per-episode wall-clock limit (an LLM episode of a few hundred decisions fits).
pub const DEFAULT_EPISODE_TIMEOUT: Duration = Duration::from_secs(1800);
