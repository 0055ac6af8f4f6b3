//! User-given names (scenario names, episode ids) where they land outside the program: in a
//! file name and on a terminal. A name is data, so it may hold anything YAML can spell.

use std::borrow::Cow;
use std::fmt::Write;

use sha2::{Digest, Sha256};

/// Longest name part of a file name, in bytes. NAME_MAX is 255 on common filesystems; run ids
/// and eval folders add prefixes and suffixes (timestamp, `.partial-`, pid) to it.
pub const MAX_FILE_NAME_PART: usize = 96;

const HASH_HEX: usize = 8;

fn allowed_in_file_name(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.')
}

/// `name` as one file name component: ASCII letters, digits, `-`, `_` and `.` (not leading),
/// at most [`MAX_FILE_NAME_PART`] bytes. A name already of that form is returned unchanged;
/// any other gets `-` for each other character, is cut to fit, and ends in `-` plus 8 hex
/// digits of its SHA-256, so two different names never share a folder.
pub fn file_name_part(name: &str) -> String {
    let clean = !name.is_empty()
        && name.len() <= MAX_FILE_NAME_PART
        && !name.starts_with('.')
        && name.chars().all(allowed_in_file_name);
    if clean {
        return name.to_string();
    }
    let mut safe: String = name
        .chars()
        .map(|c| if allowed_in_file_name(c) { c } else { '-' })
        .collect();
    if safe.starts_with('.') {
        safe.replace_range(0..1, "-");
    }
    // Only ASCII is left, so any byte index is a char boundary.
    safe.truncate(MAX_FILE_NAME_PART - HASH_HEX - 1);
    let digest = Sha256::digest(name.as_bytes());
    let mut hash = String::with_capacity(HASH_HEX);
    for b in &digest[..HASH_HEX / 2] {
        let _ = write!(hash, "{b:02x}");
    }
    if safe.is_empty() {
        hash
    } else {
        format!("{safe}-{hash}")
    }
}

/// Characters a terminal acts on instead of showing: C0/C1 controls, DEL, and the Unicode
/// bidirectional overrides that reorder what is displayed.
pub fn acts_on_terminal(c: char) -> bool {
    c.is_control()
        || matches!(c, '\u{200e}' | '\u{200f}' | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}')
}

/// `text` safe to print: each control character escaped as `\u{1b}` (newline and tab kept,
/// so multi-line messages stay readable). Borrowed when nothing needed escaping.
pub fn terminal_text(text: &str) -> Cow<'_, str> {
    if !text
        .chars()
        .any(|c| acts_on_terminal(c) && c != '\n' && c != '\t')
    {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if acts_on_terminal(c) && c != '\n' && c != '\t' {
            let _ = write!(out, "\\u{{{:x}}}", c as u32);
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

/// A single-line name for the terminal: like [`terminal_text`] but newlines and tabs are
/// escaped too, so a name cannot fake a second line.
pub fn terminal_name(name: &str) -> Cow<'_, str> {
    if !name.chars().any(acts_on_terminal) {
        return Cow::Borrowed(name);
    }
    let mut out = String::with_capacity(name.len() + 8);
    for c in name.chars() {
        if acts_on_terminal(c) {
            let _ = write!(out, "\\u{{{:x}}}", c as u32);
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plain_name_is_kept_as_it_is() {
        for name in ["objectnav-in-view", "gen-s0-h000-r2r", "a_b.c", "X1"] {
            assert_eq!(file_name_part(name), name);
        }
    }

    #[test]
    fn an_unsafe_name_is_replaced_and_told_apart_by_its_hash() {
        let a = file_name_part("living room/chair");
        assert!(a.starts_with("living-room-chair-"), "{a}");
        assert_eq!(a.len(), "living-room-chair-".len() + 8);
        // Same visible form, different names: different parts.
        assert_ne!(file_name_part("a b"), file_name_part("a-b"));
        assert_ne!(file_name_part("a b"), file_name_part("a*b"));
        assert_eq!(
            file_name_part("a b"),
            file_name_part("a b"),
            "deterministic"
        );
        assert!(!file_name_part("..").starts_with('.'));
        assert!(!file_name_part(".hidden").starts_with('.'));
        assert_eq!(file_name_part("").len(), 8);
        let ctl = file_name_part("ctl\u{1b}[31mred");
        assert!(ctl.chars().all(allowed_in_file_name), "{ctl}");
    }

    #[test]
    fn a_long_name_is_cut_to_the_bound_with_a_hash() {
        let long = "n".repeat(300);
        let part = file_name_part(&long);
        assert_eq!(part.len(), MAX_FILE_NAME_PART);
        assert_ne!(part, file_name_part(&"n".repeat(301)));
        let multibyte = "é".repeat(200);
        assert!(file_name_part(&multibyte).len() <= MAX_FILE_NAME_PART);
    }

    #[test]
    fn control_characters_are_escaped_for_the_terminal() {
        assert_eq!(terminal_text("plain"), Cow::Borrowed("plain"));
        assert_eq!(terminal_text("a\u{1b}[31mb\u{7}"), "a\\u{1b}[31mb\\u{7}");
        assert_eq!(terminal_text("two\nlines\ttab"), "two\nlines\ttab");
        assert_eq!(terminal_text("\u{9b}2J"), "\\u{9b}2J");
        assert_eq!(terminal_text("x\u{202e}y"), "x\\u{202e}y");
        assert_eq!(terminal_name("two\nlines"), "two\\u{a}lines");
    }
}
