//! What a run is asked to do: the overrides of its scenario (`eval::RunOverrides`, the one
//! struct `run` and `eval` both parse) and the options of the run itself (its folder, what
//! it draws and prints, a prompt to capture).

use std::path::PathBuf;

use crate::eval::RunOverrides;
use crate::planner::GateConfig;

/// One run: the scenario's overrides and how the run is kept and shown.
#[derive(Debug, Clone, Default)]
pub struct EpisodeOptions {
    /// Run folder (`--out`); default `runs/<unique run id>`.
    pub out_dir: Option<PathBuf>,
    /// `--force`: an existing run folder at `out_dir` is cleared and reused.
    pub force: bool,
    pub overrides: RunOverrides,
    /// `--llm-gate`: the folder shared by the processes under `--llm-concurrency/--llm-rpm`.
    pub llm_gate_dir: Option<PathBuf>,
    pub dashboard: bool,
    pub watch: bool,
    pub quiet: bool,
    pub scripts_dir: Option<PathBuf>,
    /// `harnessvln prompt`: (decision, role) at which to capture the request and stop.
    pub capture: Option<(u32, String)>,
}

impl EpisodeOptions {
    /// The request limits of the run, if any; without `--llm-gate` they hold within this
    /// process.
    pub fn gate(&self) -> Option<GateConfig> {
        self.overrides.gate(self.llm_gate_dir.as_deref())
    }
}
