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
