//! What the CLI writes. An error is printed once on stderr; a JSON document is alone on
//! stdout; every human line has the characters a terminal would act on escaped, because
//! names, paths and messages carry user data.

use std::fmt::Write;

use crate::record::names::{acts_on_terminal, terminal_text};

/// The error and its causes joined by `: `, each said once. Library errors include their
/// cause in their own message, and a context names what was being done; a link whose text
/// is already there (an error that still also reports its cause as `source()`) is skipped.
pub fn error_text(e: &anyhow::Error) -> String {
    let mut text = String::new();
    for link in e.chain() {
        let message = link.to_string();
        if message.is_empty() || text.contains(&message) {
            continue;
        }
        if !text.is_empty() {
            text.push_str(": ");
        }
        text.push_str(&message);
    }
    text
}

/// `harnessvln: error: ...` on stderr.
pub fn print_error(e: &anyhow::Error) {
    eprintln!("harnessvln: error: {}", terminal_text(&error_text(e)));
}

/// A human line on stdout.
pub fn say(text: &str) {
    println!("{}", terminal_text(text));
}

/// A human line on stderr (the channel for everything but a command's result).
pub fn note(text: &str) {
    eprintln!("{}", terminal_text(text));
}

/// Pretty JSON with the characters JSON leaves raw but a terminal acts on (DEL, C1 controls,
/// bidirectional overrides) written as `\uXXXX` escapes: the same document, safe to print.
pub fn json_text(value: &impl serde::Serialize) -> serde_json::Result<String> {
    let text = serde_json::to_string_pretty(value)?;
    let escaped = |c: char| c != '\n' && acts_on_terminal(c);
    if !text.chars().any(escaped) {
        return Ok(text);
    }
    let mut out = String::with_capacity(text.len() + 16);
    for c in text.chars() {
        // Outside strings pretty JSON holds only ASCII punctuation, digits, spaces and `\n`,
        // so every escape lands inside a string. These characters are all in the BMP.
        if escaped(c) {
            let _ = write!(out, "\\u{:04x}", c as u32);
        } else {
            out.push(c);
        }
    }
    Ok(out)
}

/// One JSON document on stdout.
pub fn print_json(value: &impl serde::Serialize) -> serde_json::Result<()> {
    println!("{}", json_text(value)?);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, thiserror::Error)]
    #[error("outer: {0}")]
    struct Outer(#[source] std::io::Error);

    #[test]
    fn a_cause_already_in_the_message_is_not_repeated() {
        let io = std::io::Error::new(std::io::ErrorKind::NotFound, "no such file");
        let e = anyhow::Error::new(Outer(io)).context("running x.yaml");
        assert_eq!(error_text(&e), "running x.yaml: outer: no such file");
    }

    #[test]
    fn a_cause_not_in_the_message_is_kept() {
        let e = anyhow::anyhow!("no such file").context("cannot read x.yaml");
        assert_eq!(error_text(&e), "cannot read x.yaml: no such file");
    }

    #[test]
    fn json_stays_one_valid_document_with_terminal_characters_escaped() {
        let v = serde_json::json!({"name": "a\u{1b}[31m\u{9b}b\u{7f}\u{202e}c"});
        let text = json_text(&v).unwrap();
        assert!(!text.chars().any(|c| c.is_control() && c != '\n'), "{text}");
        assert!(!text.contains('\u{202e}'));
        let back: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(back, v);
    }
}
