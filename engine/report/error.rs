//! Errors of the report subsystem: every failure names what failed, then the path.

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error("cannot read {what}: {source} ({path})")]
    Read {
        what: &'static str,
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("cannot write {what}: {source} ({path})")]
    Write {
        what: &'static str,
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("invalid JSON in {what}: {source} ({path})")]
    Json {
        what: &'static str,
        path: PathBuf,
        #[source]
        source: serde_json::Error,
    },
    #[error("cannot decode or encode image {what}: {source} ({path})")]
    Image {
        what: &'static str,
        path: PathBuf,
        #[source]
        source: image::ImageError,
    },
    #[error("{what}: {detail} ({path})")]
    Invalid {
        what: &'static str,
        detail: String,
        path: PathBuf,
    },
}
