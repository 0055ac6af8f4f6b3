use std::fmt;

use rhai::{EvalAltResult, ParseError, Position};

/// A script failure, located in its file.
#[derive(Debug, Clone, thiserror::Error)]
pub struct ScriptError {
    pub file: String,
    pub line: Option<usize>,
    pub col: Option<usize>,
    pub message: String,
    /// Stable code when the script threw `#{code, message}` or hit a limit.
    pub code: Option<String>,
}

impl fmt::Display for ScriptError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.line, self.col) {
            (Some(l), Some(c)) => write!(f, "{}:{}:{}: {}", self.file, l, c, self.message),
            (Some(l), None) => write!(f, "{}:{}: {}", self.file, l, self.message),
            _ => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

fn split_position(pos: Position) -> (Option<usize>, Option<usize>) {
    (pos.line(), pos.position())
}

impl ScriptError {
    pub fn from_parse(file: &str, err: &ParseError) -> Self {
        let (line, col) = split_position(err.position());
        Self { file: file.to_string(), line, col, message: err.err_type().to_string(), code: None }
    }
}

/// Turn a runtime error into a located `ScriptError`. The innermost position wins, since
/// errors inside called functions are wrapped by `ErrorInFunctionCall`.
pub fn describe_eval_error(default_file: &str, err: &EvalAltResult) -> ScriptError {
    let mut file = default_file.to_string();
    let mut current = err;
    let mut prefix = Vec::new();
    loop {
        match current {
            EvalAltResult::ErrorInFunctionCall(name, src, inner, _) => {
                if !src.is_empty() {
                    file = src.clone();
                }
                prefix.push(format!("in fn {name}"));
                current = inner;
            }
            EvalAltResult::ErrorInModule(name, inner, _) => {
                if !name.is_empty() {
                    file = name.clone();
                }
                current = inner;
            }
            _ => break,
        }
    }
    let (line, col) = split_position(current.position());
    let code = match current {
        EvalAltResult::ErrorTooManyOperations(_) => Some("too_many_operations".to_string()),
        EvalAltResult::ErrorStackOverflow(_) => Some("call_depth".to_string()),
        EvalAltResult::ErrorDataTooLarge(..) => Some("data_too_large".to_string()),
        EvalAltResult::ErrorRuntime(value, _) => value
            .read_lock::<rhai::Map>()
            .and_then(|m| m.get("code").map(|c| c.to_string())),
        _ => None,
    };
    let mut message = match current {
        EvalAltResult::ErrorRuntime(value, _) => match value.read_lock::<rhai::Map>() {
            Some(m) => m.get("message").map(|v| v.to_string()).unwrap_or_else(|| value.to_string()),
            None => value.to_string(),
        },
        other => {
            // Display appends " (line x, position y)"; we print the location ourselves.
            let text = other.to_string();
            match text.rfind(" (line ") {
                Some(i) => text[..i].to_string(),
                None => text,
            }
        }
    };
    if !prefix.is_empty() {
        message = format!("{message} ({})", prefix.join(", "));
    }
    ScriptError { file, line, col, message, code }
}
