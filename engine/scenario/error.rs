//! Scenario errors. Every parse or semantic problem is a [`Diagnostic`] that prints as
//! `file:line:col: field.path: message`, the form editors and terminals make clickable.

use std::fmt;
use std::path::PathBuf;

/// The field of problems with the document as a whole (too large, not a mapping, not UTF-8).
pub const DOCUMENT_FIELD: &str = "(document)";

/// One problem in a scenario file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Diagnostic {
    /// The file as the caller named it.
    pub file: String,
    /// 1-based; `None` when the parser could not tell (e.g. an empty document).
    pub line: Option<usize>,
    pub column: Option<usize>,
    /// Field path such as `task.target` or `world.doors[0].at`; [`DOCUMENT_FIELD`] for the
    /// document as a whole.
    pub field: String,
    pub message: String,
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let (Some(line), Some(column)) = (self.line, self.column) {
            write!(f, ":{line}:{column}")?;
        }
        if !self.field.is_empty() {
            write!(f, ": {}", self.field)?;
        }
        write!(f, ": {}", self.message)
    }
}

/// Messages are complete (a read error includes the OS reason), so no variant also reports
/// its cause as `source()`: printed as a chain, the reason appears once.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    #[error("cannot read scenario {}: {cause}", .path.display())]
    Read {
        path: PathBuf,
        cause: std::io::Error,
    },
    /// The YAML is malformed or does not match the schema (unknown field, wrong type, ...).
    #[error("{0}")]
    Parse(Diagnostic),
    /// The document is refused (tags, alias expansion) or parsed but does not make sense or
    /// lies out of bounds; every problem found is listed.
    #[error("{}", join_lines(.0))]
    Invalid(Vec<Diagnostic>),
}

impl ScenarioError {
    /// The individual problems (empty for read errors).
    pub fn diagnostics(&self) -> &[Diagnostic] {
        match self {
            ScenarioError::Read { .. } => &[],
            ScenarioError::Parse(d) => std::slice::from_ref(d),
            ScenarioError::Invalid(ds) => ds,
        }
    }
}

fn join_lines(diagnostics: &[Diagnostic]) -> String {
    diagnostics
        .iter()
        .map(Diagnostic::to_string)
        .collect::<Vec<_>>()
        .join("\n")
}
