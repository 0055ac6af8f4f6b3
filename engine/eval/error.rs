//! Errors of the eval subsystem. Messages say what failed, then where (paths last).

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum EvalError {
    #[error("{action}: {source} ({path})")]
    Io {
        action: &'static str,
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("invalid YAML: {source} ({path})")]
    Yaml {
        path: PathBuf,
        source: serde_yaml::Error,
    },
    #[error("invalid JSON: {source} ({path})")]
    Json {
        path: PathBuf,
        source: serde_json::Error,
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
    #[error("could not start the episode runner '{program}': {source}")]
    Spawn {
        program: String,
        source: std::io::Error,
    },
    #[error("bad run folder: {detail} ({path})")]
    RunFolder { path: PathBuf, detail: String },
    #[error("{0}")]
    Invalid(String),
}

pub type Result<T> = std::result::Result<T, EvalError>;

pub(crate) fn io(
    action: &'static str,
    path: impl Into<PathBuf>,
) -> impl FnOnce(std::io::Error) -> EvalError {
    let path = path.into();
    move |source| EvalError::Io {
        action,
        path,
        source,
    }
}
