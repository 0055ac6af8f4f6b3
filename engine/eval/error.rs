//! Errors of the eval subsystem. Messages say what failed, then where (paths last); each
//! includes its cause, so none also reports it as `source()` (a printed chain says it once).

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum EvalError {
    #[error("{action}: {cause} ({path})")]
    Io {
        action: &'static str,
        path: PathBuf,
        cause: std::io::Error,
    },
    #[error("invalid YAML: {cause} ({path})")]
    Yaml {
        path: PathBuf,
        cause: serde_yaml::Error,
    },
    #[error("invalid JSON: {cause} ({path})")]
    Json {
        path: PathBuf,
        cause: serde_json::Error,
    },
    #[error("bad suite: {detail} ({path})")]
    Suite { path: PathBuf, detail: String },
    #[error("bad shard '{0}': expected i/N with 0 <= i < N, e.g. 0/4")]
    Shard(String),
    #[error("generator: {0}")]
    Generate(String),
    #[error("merge: episode '{episode}' has different results in {first} and {second}")]
    MergeConflict {
        episode: String,
        first: PathBuf,
        second: PathBuf,
    },
    #[error("could not start the episode runner '{program}': {cause}")]
    Spawn {
        program: String,
        cause: std::io::Error,
    },
    #[error(
        "merge: {} of the suite's {expected} episodes are in no input: {}; run what is missing \
         (eval --resume on its shard) or pass --allow-partial",
        .missing.len(),
        .missing.join(", ")
    )]
    Incomplete {
        missing: Vec<String>,
        expected: usize,
    },
    #[error("bad run folder: {detail} ({path})")]
    RunFolder { path: PathBuf, detail: String },
    /// A file of a run or eval folder refused as untrusted input (symlink, FIFO, too large);
    /// the cause names the file.
    #[error("{0}")]
    Untrusted(#[from] crate::record::untrusted::UntrustedError),
    #[error("{0}")]
    Invalid(String),
}

pub type Result<T> = std::result::Result<T, EvalError>;

pub(crate) fn io(
    action: &'static str,
    path: impl Into<PathBuf>,
) -> impl FnOnce(std::io::Error) -> EvalError {
    let path = path.into();
    move |cause| EvalError::Io {
        action,
        path,
        cause,
    }
}

/// Why an episode's goal distances at each step budget could not be rebuilt exactly (the
/// report then counts its recorded outcome from its last step). The report prints these
/// after the episode's id, so they name the file of the episode's folder, not its path.
#[derive(Debug, thiserror::Error)]
pub enum RebuildError {
    #[error("{0}")]
    ReadMetrics(std::io::Error),
    #[error("metrics.json: {0}")]
    MetricsJson(serde_json::Error),
    #[error("metrics.json has no step count")]
    NoSteps,
    #[error("metrics.json has no trajectory")]
    NoTrajectory,
    #[error("trajectory is not a list of [x, y(, z)]")]
    BadTrajectory,
    #[error("trajectory has {positions} positions for {steps} steps (one per step expected)")]
    TrajectoryLength { positions: usize, steps: u64 },
    #[error("metrics.json has no success_distance")]
    NoSuccessDistance,
    #[error("{0}")]
    Scenario(crate::scenario::ScenarioError),
    #[error("config.json: {0}")]
    Config(serde_json::Error),
    /// The simulator configuration or the world did not convert to JSON for the world.
    #[error("{0}")]
    WorldJson(serde_json::Error),
    /// Opening the ground-truth world or building the oracle on it.
    #[error("{0}")]
    Oracle(crate::state::SensorError),
    #[error(
        "rescored success {rescored}/oracle {rescored_oracle} differs from the recorded {recorded}/{recorded_oracle}"
    )]
    Differs {
        rescored: bool,
        rescored_oracle: bool,
        recorded: bool,
        recorded_oracle: bool,
    },
}
