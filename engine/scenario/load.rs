//! Reading a scenario: YAML -> typed [`Scenario`] (schema errors with line, column and field
//! path) -> semantic checks (each located in the text).

use std::path::Path;

use super::error::{Diagnostic, ScenarioError};
use super::locate::locate;
use super::spec::Scenario;
use super::validate;

/// Reads and checks the scenario at `path`.
pub fn load(path: impl AsRef<Path>) -> Result<Scenario, ScenarioError> {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).map_err(|cause| ScenarioError::Read {
        path: path.to_path_buf(),
        cause,
    })?;
    from_str(&text, &path.display().to_string())
}

/// Parses and checks scenario text; `file` is only used in messages and, without a `name:`
/// key, for the scenario name (its stem).
pub fn from_str(text: &str, file: &str) -> Result<Scenario, ScenarioError> {
    let deserializer = serde_yaml::Deserializer::from_str(text);
    let mut scenario: Scenario = serde_path_to_error::deserialize(deserializer)
        .map_err(|err| ScenarioError::Parse(parse_diagnostic(err, file)))?;
    if scenario.name.is_empty() {
        scenario.name = Path::new(file)
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
    }
    let issues = validate::check(&scenario);
    if issues.is_empty() {
        return Ok(scenario);
    }
    let diagnostics = issues
        .into_iter()
        .map(|issue| {
            let position = locate(text, &issue.path);
            Diagnostic {
                file: file.to_string(),
                line: position.map(|p| p.0),
                column: position.map(|p| p.1),
                field: issue.path,
                message: issue.message,
            }
        })
        .collect();
    Err(ScenarioError::Invalid(diagnostics))
}

fn parse_diagnostic(err: serde_path_to_error::Error<serde_yaml::Error>, file: &str) -> Diagnostic {
    let path = err.path().to_string();
    let field = if path == "." { String::new() } else { path };
    let inner = err.into_inner();
    let location = inner.location();
    Diagnostic {
        file: file.to_string(),
        line: location.as_ref().map(|l| l.line()),
        column: location.as_ref().map(|l| l.column()),
        message: bare_message(&inner.to_string(), location.as_ref(), &field),
        field,
    }
}

/// serde_yaml's Display is `[its path: ]message[ at line L column C]`; we print the
/// location and path ourselves, so strip both. Its path is our path or an ancestor of it.
fn bare_message(text: &str, location: Option<&serde_yaml::Location>, field: &str) -> String {
    let mut message = text;
    if let Some(l) = location {
        let suffix = format!(" at line {} column {}", l.line(), l.column());
        message = message.strip_suffix(&suffix).unwrap_or(message);
    }
    let mut prefix = field;
    loop {
        if !prefix.is_empty()
            && let Some(rest) = message
                .strip_prefix(prefix)
                .and_then(|r| r.strip_prefix(": "))
        {
            return rest.to_string();
        }
        match prefix.rfind(['.', '[']) {
            Some(cut) => prefix = &prefix[..cut],
            None => return message.to_string(),
        }
    }
}
