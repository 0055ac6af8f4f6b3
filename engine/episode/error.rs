use std::path::PathBuf;

use crate::harness::HarnessError;
use crate::planner::{GateError, LlmError, TranscriptError};
use crate::record::RunDirError;
use crate::script::ScriptError;
use crate::tools::ToolLoadError;

/// Why an episode did not run to its end. Each message is complete (it includes its
/// cause), so a variant that prints its cause does not also report it as `source()`: an
/// error chain printed link by link says it once.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error(transparent)]
    Scenario(#[from] crate::scenario::ScenarioError),
    #[error(transparent)]
    Harness(#[from] HarnessError),
    #[error(transparent)]
    Script(#[from] ScriptError),
    /// The MLLM client refused its settings (e.g. a key variable that is not a name).
    #[error("planner: {0}")]
    Llm(LlmError),
    #[error("planner: {0}")]
    Gate(GateError),
    #[error("planner: replay needs --from runs/<id>")]
    ReplayWithoutSource,
    #[error("planner: replay from {from}: {cause}")]
    Replay {
        from: String,
        cause: TranscriptError,
    },
    /// `--reuse FROM` cannot answer this run's calls.
    #[error("planner: --reuse {}: {cause}", .from.display())]
    Reuse {
        from: PathBuf,
        cause: super::reuse_source::ReuseError,
    },
    /// `--from` and `--out` name one folder: the run would overwrite what it replays.
    #[error(
        "planner: replay source {} and --out must be different folders",
        .from.display()
    )]
    ReplayIntoSource { from: PathBuf },
    /// The run's transcript could not be opened.
    #[error("planner: {0}")]
    Transcript(TranscriptError),
    /// A value bound for the Python side or a record did not serialize.
    #[error("serializing {what}: {cause}")]
    Serialize {
        what: &'static str,
        cause: serde_json::Error,
    },
    #[error("run folder {path}: {cause}")]
    Io { path: String, cause: std::io::Error },
    #[error(transparent)]
    Python(#[from] crate::state::SensorError),
    #[error(transparent)]
    Tool(#[from] ToolLoadError),
    #[error(transparent)]
    RunDir(#[from] RunDirError),
    #[error("perception profiles: {0}")]
    Profiles(#[from] crate::python::ProfileError),
}

impl RunError {
    /// `RunError::Serialize` of `what`, for `map_err`.
    pub fn serialize(what: &'static str) -> impl FnOnce(serde_json::Error) -> RunError {
        move |cause| RunError::Serialize { what, cause }
    }
}

/// `RunError::Io` at `path`, for `map_err`.
pub(super) fn io_err(path: &std::path::Path) -> impl FnOnce(std::io::Error) -> RunError + '_ {
    move |cause| RunError::Io {
        path: path.display().to_string(),
        cause,
    }
}
