//! Errors of the benchmark generator. Messages say what failed, then where (paths last); each
//! includes its cause, so none also reports it as `source()` (a printed chain says it once).

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum BenchError {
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
    #[error("generator: {0}")]
    Generate(String),
    #[error("{0}")]
    Invalid(String),
}

pub type Result<T> = std::result::Result<T, BenchError>;

pub(crate) fn io(
    action: &'static str,
    path: impl Into<PathBuf>,
) -> impl FnOnce(std::io::Error) -> BenchError {
    let path = path.into();
    move |cause| BenchError::Io {
        action,
        path,
        cause,
    }
}
