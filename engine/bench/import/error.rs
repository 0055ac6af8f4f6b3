//! Errors of the dataset importers. A malformed episode file names the file, the episode's
//! index (and id when it has one) and the field path, so the user can find it with `zcat |
//! jq '.episodes[3]'`.

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    #[error("{action}: {source} ({path})")]
    Io {
        action: &'static str,
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: not a gzip JSON file: {detail}")]
    Format { path: PathBuf, detail: String },
    /// A field of the file (outside any episode) is missing or wrong.
    #[error("{path}: {field}: {message}")]
    File {
        path: PathBuf,
        field: String,
        message: String,
    },
    /// A field of one episode is missing or wrong.
    #[error("{path}: episode {index}{id}: {field}: {message}", id = episode_id.as_ref().map(|i| format!(" (episode_id {i})")).unwrap_or_default())]
    Episode {
        path: PathBuf,
        index: usize,
        episode_id: Option<String>,
        field: String,
        message: String,
    },
    #[error("{0}")]
    Invalid(String),
}

/// An episode's `scene_id` names no file under the scenes folder; the caller adds the
/// episode and the field.
#[derive(Debug, thiserror::Error)]
#[error(
    "scene file {} does not exist (scene_id resolves against --scenes)",
    .path.display()
)]
pub struct MissingScene {
    pub path: PathBuf,
}

pub type Result<T> = std::result::Result<T, ImportError>;

pub(crate) fn io(
    action: &'static str,
    path: impl Into<PathBuf>,
) -> impl FnOnce(std::io::Error) -> ImportError {
    let path = path.into();
    move |source| ImportError::Io {
        action,
        path,
        source,
    }
}
