//! A planner config file (`run`/`eval --planner-config FILE.yaml`): the keys of a
//! scenario's `planner:` block, so one file carries a model's endpoint, per-role models and
//! request options across every scenario of a benchmark. Read like a scenario (guarded YAML,
//! errors as `file:line:col: field: message`), then laid over the scenario's block.

use std::path::{Path, PathBuf};

use super::error::ScenarioError;
use super::load::{located, parse, read_text};
use super::options::PlannerSpec;
use super::validate::check_planner_file;

/// A checked planner config file.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannerFile {
    pub path: PathBuf,
    pub spec: PlannerSpec,
    /// The file names `kind` (else the scenario's or `--planner` decides).
    pub sets_kind: bool,
    /// sha256 of the file's bytes, for provenance.
    pub sha256: String,
}

/// Reads and checks the planner config file at `path`.
pub fn load_planner_file(path: &Path) -> Result<PlannerFile, ScenarioError> {
    // A FIFO or device would block the open (or the read) until `--timeout`; only a
    // regular file (or a link to one) is opened.
    let meta = std::fs::metadata(path).map_err(|cause| ScenarioError::Read {
        path: path.to_path_buf(),
        cause,
    })?;
    if !meta.is_file() {
        return Err(ScenarioError::Read {
            path: path.to_path_buf(),
            cause: std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                "not a regular file (a planner config is a YAML file)",
            ),
        });
    }
    let (text, file) = read_text(path)?;
    let spec: PlannerSpec = parse(&text, &file)?;
    let issues = check_planner_file(&spec);
    if !issues.is_empty() {
        return Err(located(issues, &text, &file));
    }
    let sets_kind = serde_yaml::from_str::<serde_yaml::Value>(&text)
        .ok()
        .and_then(|v| v.as_mapping().map(|m| m.contains_key("kind")))
        .unwrap_or(false);
    Ok(PlannerFile {
        path: path.to_path_buf(),
        spec,
        sets_kind,
        sha256: crate::record::sha256_hex(text.as_bytes()),
    })
}
