//! What an evaluation is asked to do: the suite, the output folder layout, parallelism,
//! the flags forwarded to every episode, and the runner process.

use std::path::{Path, PathBuf};
use std::time::Duration;

use super::error::{EvalError, Result};
use super::suite::Shard;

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

/// Flags forwarded to every episode run (absent = the scenario's own setting).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunOverrides {
    pub memory: Option<bool>,
    pub graph: Option<bool>,
    pub stop_validation: Option<bool>,
    pub profile: Option<String>,
    pub max_steps: Option<u32>,
    pub seed: Option<u64>,
    /// `--llm-timeout` seconds per planner call.
    pub llm_timeout_s: Option<f64>,
    /// `--llm-max-failures` failed calls in a row.
    pub llm_max_failures: Option<u32>,
    /// `--planner heuristic | llm | replay`.
    pub planner: Option<String>,
    pub base_url: Option<String>,
    pub model: Option<String>,
    /// The NAME of the variable holding the key (never the key).
    pub api_key_env: Option<String>,
    /// `--planner-config FILE.yaml`, handed to every episode.
    pub planner_config: Option<PathBuf>,
    /// Requests in flight at once over all workers (`--llm-concurrency`).
    pub llm_concurrency: Option<u32>,
    /// Requests started per minute over all workers (`--llm-rpm`).
    pub llm_rpm: Option<u32>,
    /// With `--planner replay`: the eval folder whose episodes are replayed, each from its
    /// own `episodes/<id>/transcripts.jsonl`.
    pub replay_from: Option<PathBuf>,
    pub renderer: Option<crate::state::Renderer>,
}

/// The folder of the request gate shared by an evaluation's workers.
pub const LLM_GATE_DIR: &str = ".llm-gate";

fn on_off(b: bool) -> String {
    if b { "on".into() } else { "off".into() }
}

impl RunOverrides {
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
        if let Some(p) = &self.profile {
            a.extend(["--profile".into(), p.clone()]);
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
        for (flag, v) in [
            ("--planner", &self.planner),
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
