//! Reading a scenario: bounded read -> raw YAML guard (tags, alias expansion, nesting) ->
//! typed [`Scenario`] (schema errors with line, column and field path) -> semantic and range
//! checks (each located in the text).

use std::io::Read;
use std::path::Path;

use super::bounds::FILE_BYTES_MAX;
use super::error::{DOCUMENT_FIELD, Diagnostic, ScenarioError};
use super::spec::Scenario;
use super::validate;
use super::yaml_guard;

/// Reads and checks the scenario at `path`.
pub fn load(path: impl AsRef<Path>) -> Result<Scenario, ScenarioError> {
    let (text, file) = read_text(path.as_ref())?;
    from_str(&text, &file)
}

/// The text of a YAML file (at most `FILE_BYTES_MAX`, UTF-8) and its name for messages.
pub(super) fn read_text(path: &Path) -> Result<(String, String), ScenarioError> {
    let file = path.display().to_string();
    let read_error = |cause| ScenarioError::Read {
        path: path.to_path_buf(),
        cause,
    };
    // Read at most one byte past the cap, so a huge file (or /dev/zero) costs nothing.
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(FILE_BYTES_MAX as u64 + 1).read_to_end(&mut bytes))
        .map_err(read_error)?;
    if bytes.len() > FILE_BYTES_MAX {
        return Err(too_large(&file));
    }
    let text = String::from_utf8(bytes).map_err(|err| {
        let valid = &err.as_bytes()[..err.utf8_error().valid_up_to()];
        let line = valid.iter().filter(|b| **b == b'\n').count() + 1;
        let column = valid.iter().rev().take_while(|b| **b != b'\n').count() + 1;
        ScenarioError::Parse(Diagnostic {
            file: file.clone(),
            line: Some(line),
            column: Some(column),
            field: DOCUMENT_FIELD.to_string(),
            message: "a scenario is UTF-8 text; this byte is not".to_string(),
        })
    })?;
    Ok((text, file))
}

/// Parses and checks scenario text; `file` is only used in messages and, without a `name:`
/// key, for the scenario name (its stem).
pub fn from_str(text: &str, file: &str) -> Result<Scenario, ScenarioError> {
    let mut scenario: Scenario = parse(text, file)?;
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
    Err(located(issues, text, file))
}

/// Guarded YAML to `T`, every problem with its line, column and field path.
pub(super) fn parse<T: serde::de::DeserializeOwned>(
    text: &str,
    file: &str,
) -> Result<T, ScenarioError> {
    if text.len() > FILE_BYTES_MAX {
        return Err(too_large(file));
    }
    let problems = yaml_guard::check(text);
    if !problems.is_empty() {
        let diagnostic = |p: yaml_guard::Problem| Diagnostic {
            file: file.to_string(),
            line: Some(p.line),
            column: Some(p.column),
            field: or_document(p.path),
            message: p.message,
        };
        // A syntax error ends the pass: it is the one thing to fix.
        let syntax = problems.iter().position(|p| p.syntax);
        return Err(match syntax {
            Some(i) => ScenarioError::Parse(diagnostic(problems[i].clone())),
            None => ScenarioError::Invalid(problems.into_iter().map(diagnostic).collect()),
        });
    }
    let deserializer = serde_yaml::Deserializer::from_str(text);
    serde_path_to_error::deserialize(deserializer)
        .map_err(|err| ScenarioError::Parse(parse_diagnostic(err, text, file)))
}

/// Semantic issues of `text` as diagnostics pointing at their fields.
pub(super) fn located(issues: Vec<validate::Issue>, text: &str, file: &str) -> ScenarioError {
    let paths: Vec<String> = issues.iter().map(|i| i.path.clone()).collect();
    let positions = yaml_guard::locate_all(text, &paths);
    let diagnostics = issues
        .into_iter()
        .zip(positions)
        .map(|(issue, position)| Diagnostic {
            file: file.to_string(),
            line: position.map(|p| p.0),
            column: position.map(|p| p.1),
            field: or_document(issue.path),
            message: issue.message,
        })
        .collect();
    ScenarioError::Invalid(diagnostics)
}

fn too_large(file: &str) -> ScenarioError {
    ScenarioError::Parse(Diagnostic {
        file: file.to_string(),
        line: Some(1),
        column: Some(1),
        field: DOCUMENT_FIELD.to_string(),
        message: format!("a scenario file is at most {FILE_BYTES_MAX} bytes"),
    })
}

fn or_document(path: String) -> String {
    if path.is_empty() {
        DOCUMENT_FIELD.to_string()
    } else {
        path
    }
}

fn parse_diagnostic(
    err: serde_path_to_error::Error<serde_yaml::Error>,
    text: &str,
    file: &str,
) -> Diagnostic {
    let path = err.path().to_string();
    let mut field = if path == "." { String::new() } else { path };
    let inner = err.into_inner();
    let location = inner.location();
    let message = bare_message(&inner.to_string(), location.as_ref(), &field);
    // serde names the parent of a missing field; the field itself is what to add.
    if let Some(missing) = message
        .strip_prefix("missing field `")
        .and_then(|m| m.strip_suffix('`'))
    {
        field = if field.is_empty() {
            missing.to_string()
        } else {
            format!("{field}.{missing}")
        };
    }
    // Errors raised before deserialization (YAML syntax) carry a position but no path.
    if field.is_empty()
        && let Some(l) = &location
    {
        field = yaml_guard::path_at(text, l.line(), l.column());
    }
    Diagnostic {
        file: file.to_string(),
        line: location.as_ref().map(|l| l.line()),
        column: location.as_ref().map(|l| l.column()),
        message,
        field: or_document(field),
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
