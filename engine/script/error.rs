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
        Self {
            file: file.to_string(),
            line,
            col,
            message: err.err_type().to_string(),
            code: None,
        }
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
    let (mut line, mut col) = split_position(current.position());
    let limit = matches!(
        current,
        EvalAltResult::ErrorTooManyOperations(_)
            | EvalAltResult::ErrorStackOverflow(_)
            | EvalAltResult::ErrorDataTooLarge(..)
            | EvalAltResult::ErrorTerminated(..)
    );
    if limit {
        // Rhai moves a limit error to the call site at each function boundary (and to
        // nowhere at `call_fn`); the statement that hit it is the last one stepped.
        if let Some((source, pos)) = super::engine::last_position() {
            if !source.is_empty() {
                file = source;
            }
            (line, col) = split_position(pos);
        }
    }
    let code = match current {
        EvalAltResult::ErrorTooManyOperations(_) => Some("too_many_operations".to_string()),
        EvalAltResult::ErrorStackOverflow(_) => Some("call_depth".to_string()),
        EvalAltResult::ErrorDataTooLarge(..) => Some("data_too_large".to_string()),
        EvalAltResult::ErrorTerminated(..) => Some("time_limit".to_string()),
        EvalAltResult::ErrorRuntime(value, _) => value
            .read_lock::<rhai::Map>()
            .and_then(|m| m.get("code").map(|c| c.to_string())),
        _ => None,
    };
    let mut message = match current {
        // The token is the reason (the time limit's message).
        EvalAltResult::ErrorTerminated(token, _) => token.to_string(),
        EvalAltResult::ErrorRuntime(value, _) => match value.read_lock::<rhai::Map>() {
            Some(m) => m
                .get("message")
                .map(|v| v.to_string())
                .unwrap_or_else(|| value.to_string()),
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
    ScriptError {
        file,
        line,
        col,
        message,
        code,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::script::{ScriptLimits, new_engine};

    fn run_plan(body: &str) -> ScriptError {
        let limits = ScriptLimits {
            max_operations_per_decision: 20_000,
            max_string_size: 4096,
            ..ScriptLimits::default()
        };
        let engine = new_engine(&limits);
        let text = format!(
            "// planner\nfn plan(role) {{\n    let i = 0;\n{body}\n}}\nfn deep(n) {{\n    deep(n + 1)\n}}\n"
        );
        let mut ast = engine.compile(text).expect("compile");
        ast.set_source("runaway.rhai");
        let err = engine
            .call_fn::<rhai::Dynamic>(&mut rhai::Scope::new(), &ast, "plan", ("plan".to_string(),))
            .expect_err("a limit");
        describe_eval_error("fallback.rhai", &err)
    }

    #[test]
    fn limits_inside_functions_name_the_statement_that_hit_them() {
        let e = run_plan("    loop { i += 1; }");
        assert_eq!(
            (e.file.as_str(), e.line, e.code.as_deref()),
            ("runaway.rhai", Some(4), Some("too_many_operations")),
            "{e}"
        );
        let e = run_plan("    deep(0)");
        assert_eq!(
            (e.file.as_str(), e.line, e.code.as_deref()),
            ("runaway.rhai", Some(7), Some("call_depth")),
            "{e}"
        );
        let e = run_plan("    let s = \"xxxxxxxx\";\n    loop { s += s; }");
        assert_eq!(
            (e.file.as_str(), e.line, e.code.as_deref()),
            ("runaway.rhai", Some(5), Some("data_too_large")),
            "{e}"
        );
        assert!(e.to_string().starts_with("runaway.rhai:5:"), "{e}");
    }
}
