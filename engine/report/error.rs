//! Errors of the report subsystem: every failure names what failed, then the path. Each
//! message includes its cause, so none also reports it as `source()`.

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error("cannot read {what}: {cause} ({path})")]
    Read {
        what: &'static str,
        path: PathBuf,
        cause: std::io::Error,
    },
    #[error("cannot write {what}: {cause} ({path})")]
    Write {
        what: &'static str,
        path: PathBuf,
        cause: std::io::Error,
    },
    #[error("invalid JSON in {what}: {cause} ({path})")]
    Json {
        what: &'static str,
        path: PathBuf,
        cause: serde_json::Error,
    },
    #[error("cannot decode or encode image {what}: {cause} ({path})")]
    Image {
        what: &'static str,
        path: PathBuf,
        cause: image::ImageError,
    },
    /// A file of the folder refused as untrusted input (a symlink, a FIFO, too large...);
    /// the cause names the file.
    #[error("cannot use {what}: {cause}")]
    Untrusted {
        what: &'static str,
        cause: crate::record::untrusted::UntrustedError,
    },
    #[error("{what}: {detail} ({path})")]
    Invalid {
        what: &'static str,
        detail: String,
        path: PathBuf,
    },
}
