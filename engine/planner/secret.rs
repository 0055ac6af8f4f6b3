//! Keeping the API key out of everything a run writes. A server may echo the key back in
//! any encoding: raw, JSON-escaped (`sk\u002d...`, where any character may be a `\uXXXX`
//! escape), URL-encoded (`sk%2D...`), or base64, alone or inside a Basic credential
//! (`user:key`, `:key`). `Redactor` finds the key through those encodings, not only as raw
//! text, and is the one place redaction happens: the client passes every call record
//! through it, the transcript every line, the episode host its events.jsonl record.
//!
//! The key itself is never kept: a `Redactor` holds only the strings it searches for, and
//! its `Debug` prints how many there are.

use base64::Engine as _;
use base64::engine::general_purpose::{STANDARD_NO_PAD, URL_SAFE_NO_PAD};
use serde_json::Value;

/// What replaces the key.
pub const REDACTED: &str = "[redacted]";

/// Keys shorter than this are not searched for: they would redact ordinary words.
const MIN_KEY_CHARS: usize = 4;

/// A base64 fragment shorter than this could turn up by chance in other base64 (images).
const MIN_BASE64_CHARS: usize = 8;

/// Decoding rounds for text escaped more than once (`%252D`, `\\u002d` inside a JSON string).
const DECODE_ROUNDS: usize = 3;

/// Searches text for the key in every encoding and replaces each occurrence.
#[derive(Clone, Default)]
pub struct Redactor {
    /// The raw key, then the base64 fragments that only the key's bytes determine.
    needles: Vec<String>,
}

impl std::fmt::Debug for Redactor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Redactor({} patterns)", self.needles.len())
    }
}

impl Redactor {
    /// Redacts nothing (no key configured).
    pub fn none() -> Self {
        Self::default()
    }

    pub fn for_key(key: Option<&str>) -> Self {
        let Some(key) = key.map(str::trim) else {
            return Self::none();
        };
        if key.chars().count() < MIN_KEY_CHARS {
            return Self::none();
        }
        let mut needles = vec![key.to_string()];
        needles.extend(base64_fragments(key.as_bytes()));
        needles.sort();
        needles.dedup();
        Self { needles }
    }

    /// For the key held in environment variable `var` (none if unset or empty).
    pub fn from_env(var: Option<&str>) -> Self {
        let key = var
            .filter(|v| !v.is_empty())
            .and_then(|v| std::env::var(v).ok());
        Self::for_key(key.as_deref())
    }

    pub fn is_active(&self) -> bool {
        !self.needles.is_empty()
    }

    /// `text` with every occurrence of the key, in any encoding, replaced by `[redacted]`.
    pub fn redact(&self, text: &str) -> String {
        let mut out = text.to_string();
        self.redact_in_place(&mut out);
        out
    }

    /// Like `redact`, reusing the string when nothing is found.
    pub fn redact_string(&self, mut text: String) -> String {
        self.redact_in_place(&mut text);
        text
    }

    pub fn redact_opt(&self, text: &mut Option<String>) {
        if let Some(t) = text.as_mut() {
            self.redact_in_place(t);
        }
    }

    pub fn redact_in_place(&self, text: &mut String) {
        if !self.is_active() {
            return;
        }
        // A replacement can, in principle, join the pieces around it into a new match.
        for _ in 0..DECODE_ROUNDS {
            let ranges = self.find(text);
            if ranges.is_empty() {
                return;
            }
            *text = replace_ranges(text, &ranges);
        }
    }

    /// Every string in `value` (object keys too), recursively.
    pub fn redact_json(&self, value: &mut Value) {
        if !self.is_active() {
            return;
        }
        match value {
            Value::String(s) => self.redact_in_place(s),
            Value::Array(items) => items.iter_mut().for_each(|v| self.redact_json(v)),
            Value::Object(map) => {
                if map.keys().any(|k| !self.find(k).is_empty()) {
                    let old = std::mem::take(map);
                    for (k, mut v) in old {
                        self.redact_json(&mut v);
                        map.insert(self.redact(&k), v);
                    }
                } else {
                    map.values_mut().for_each(|v| self.redact_json(v));
                }
            }
            _ => {}
        }
    }

    /// Byte ranges of `text` that encode the key, sorted and merged.
    fn find(&self, text: &str) -> Vec<(usize, usize)> {
        let mut ranges = Vec::new();
        self.search(text, &mut ranges, |r| r);
        // Escaped forms: search decoded views, mapping each hit back to the source bytes.
        let mut views: Vec<View> = Vec::new();
        for _ in 0..DECODE_ROUNDS {
            let source = views.last().map_or(text, |v| v.text.as_str());
            let Some(view) = View::decode(source) else {
                break;
            };
            views.push(view);
            let top = views.len() - 1;
            let views = &views;
            self.search(&views[top].text, &mut ranges, |(mut s, mut e)| {
                for v in views[..=top].iter().rev() {
                    (s, e) = (v.source_start(s), v.source_end(e));
                }
                (s, e)
            });
        }
        merge(ranges)
    }

    fn search(
        &self,
        text: &str,
        out: &mut Vec<(usize, usize)>,
        to_source: impl Fn((usize, usize)) -> (usize, usize),
    ) {
        for needle in &self.needles {
            for (at, m) in text.match_indices(needle.as_str()) {
                out.push(to_source((at, at + m.len())));
            }
        }
    }
}

/// The base64 characters fixed by the key's bytes alone, for each of the three positions
/// the key can take within a 3-byte group (`key`, `:key`, `user:key`, ...), in the standard
/// and the URL-safe alphabet. Characters that mix in neighbouring bytes are left out, so
/// the fragment is found whatever surrounds the key.
fn base64_fragments(key: &[u8]) -> Vec<String> {
    let mut out = Vec::new();
    for offset in 0..3usize {
        let mut plain = vec![0u8; offset];
        plain.extend_from_slice(key);
        let first = (8 * offset).div_ceil(6);
        let end = 8 * (offset + key.len()) / 6;
        if end < first + MIN_BASE64_CHARS {
            continue;
        }
        for alphabet in [&STANDARD_NO_PAD, &URL_SAFE_NO_PAD] {
            let encoded = alphabet.encode(&plain);
            if let Some(fragment) = encoded.get(first..end) {
                out.push(fragment.to_string());
            }
        }
    }
    out
}

/// Sorted, overlapping or touching ranges joined.
fn merge(mut ranges: Vec<(usize, usize)>) -> Vec<(usize, usize)> {
    ranges.sort_unstable();
    let mut out: Vec<(usize, usize)> = Vec::with_capacity(ranges.len());
    for (s, e) in ranges {
        match out.last_mut() {
            Some(last) if s <= last.1 => last.1 = last.1.max(e),
            _ => out.push((s, e)),
        }
    }
    out
}

fn replace_ranges(text: &str, ranges: &[(usize, usize)]) -> String {
    let mut out = String::with_capacity(text.len());
    let mut at = 0;
    for &(s, e) in ranges {
        // Ranges come from char-aligned matches; refuse anything else rather than panic.
        let (Some(before), true) = (text.get(at..s), text.is_char_boundary(e)) else {
            continue;
        };
        out.push_str(before);
        out.push_str(REDACTED);
        at = e;
    }
    out.push_str(text.get(at..).unwrap_or(""));
    out
}

/// One piece of a decoded view: `len` decoded bytes at `at` standing for `source_len`
/// source bytes at `source`. A literal run maps byte for byte; an escape as a whole.
#[derive(Debug, Clone, Copy)]
struct Span {
    at: usize,
    len: usize,
    source: usize,
    source_len: usize,
    literal: bool,
}

/// Text with escapes decoded, leniently: `\uXXXX` after any run of backslashes is the
/// character (so doubly escaped JSON decodes too), other backslashes are dropped
/// (`\/` is `/`), `%XX` is the byte when it is ASCII. Over-matching only redacts more.
struct View {
    text: String,
    spans: Vec<Span>,
}

impl View {
    /// None when `source` holds nothing to decode.
    fn decode(source: &str) -> Option<View> {
        if !source.contains(['\\', '%']) {
            return None;
        }
        let bytes = source.as_bytes();
        let mut view = View {
            text: String::with_capacity(source.len()),
            spans: Vec::new(),
        };
        let mut i = 0;
        while i < bytes.len() {
            let (decoded, token_len) = match bytes[i] {
                b'\\' => {
                    let run = bytes[i..].iter().take_while(|&&b| b == b'\\').count();
                    let k = i + run;
                    if bytes.get(k) == Some(&b'u')
                        && let Some(code) = hex_value(bytes.get(k + 1..k + 5))
                    {
                        let c = char::from_u32(code).unwrap_or(char::REPLACEMENT_CHARACTER);
                        (Some(c), run + 5)
                    } else if let Some(c) = source.get(k..).and_then(|s| s.chars().next()) {
                        (Some(c), run + c.len_utf8())
                    } else {
                        (None, 0)
                    }
                }
                b'%' => match hex_value(bytes.get(i + 1..i + 3)) {
                    Some(v) => (
                        Some(
                            char::from_u32(v)
                                .filter(char::is_ascii)
                                .unwrap_or('\u{FFFD}'),
                        ),
                        3,
                    ),
                    None => (None, 0),
                },
                _ => (None, 0),
            };
            match decoded {
                Some(c) => {
                    view.push_escape(c, i, token_len);
                    i += token_len;
                }
                None => {
                    let c = source[i..].chars().next().unwrap_or('\u{FFFD}');
                    view.push_literal(&source[i..i + c.len_utf8()], i);
                    i += c.len_utf8();
                }
            }
        }
        Some(view)
    }

    fn push_literal(&mut self, s: &str, source: usize) {
        let at = self.text.len();
        self.text.push_str(s);
        if let Some(last) = self.spans.last_mut()
            && last.literal
            && last.source + last.source_len == source
        {
            last.len += s.len();
            last.source_len += s.len();
            return;
        }
        self.spans.push(Span {
            at,
            len: s.len(),
            source,
            source_len: s.len(),
            literal: true,
        });
    }

    fn push_escape(&mut self, c: char, source: usize, source_len: usize) {
        let at = self.text.len();
        self.text.push(c);
        self.spans.push(Span {
            at,
            len: c.len_utf8(),
            source,
            source_len,
            literal: false,
        });
    }

    /// The span holding decoded byte `x`.
    fn span_at(&self, x: usize) -> Option<&Span> {
        let i = self.spans.partition_point(|s| s.at <= x).checked_sub(1)?;
        self.spans.get(i).filter(|s| x < s.at + s.len)
    }

    /// Source offset where decoded byte `x` begins.
    fn source_start(&self, x: usize) -> usize {
        match self.span_at(x) {
            Some(s) if s.literal => s.source + (x - s.at),
            Some(s) => s.source,
            None => self.source_len(),
        }
    }

    /// Source offset just past decoded byte `x - 1` (for an exclusive range end `x`).
    fn source_end(&self, x: usize) -> usize {
        let Some(last) = x.checked_sub(1) else {
            return 0;
        };
        match self.span_at(last) {
            Some(s) if s.literal => s.source + (x - s.at),
            Some(s) => s.source + s.source_len,
            None => self.source_len(),
        }
    }

    fn source_len(&self) -> usize {
        self.spans.last().map_or(0, |s| s.source + s.source_len)
    }
}

/// The value of 2 or 4 ASCII hex digits.
fn hex_value(digits: Option<&[u8]>) -> Option<u32> {
    let digits = digits?;
    let s = std::str::from_utf8(digits).ok()?;
    if !s.bytes().all(|b| b.is_ascii_hexdigit()) {
        return None;
    }
    u32::from_str_radix(s, 16).ok()
}

#[cfg(test)]
mod tests {
    use super::*;
    use base64::engine::general_purpose::{STANDARD, URL_SAFE};

    /// Has `-`, `_`, `.`, `~`, `/`, `+`, `=` so every encoding changes something.
    const KEY: &str = "sk-proj_T3st.Key~9f/A+Zq=";

    fn r() -> Redactor {
        Redactor::for_key(Some(KEY))
    }

    /// Redacts `encoded` inside other text, and nothing of that text.
    fn gone(encoded: &str) {
        let text = format!("before «{encoded}» after");
        let out = r().redact(&text);
        assert!(out.contains(REDACTED), "not found: {encoded} -> {out}");
        assert!(
            out.starts_with("before «") && out.ends_with("» after"),
            "{out}"
        );
        assert!(!out.contains(KEY));
    }

    fn json_escape_all(s: &str, upper: bool) -> String {
        s.chars()
            .map(|c| {
                if upper {
                    format!("\\u{:04X}", c as u32)
                } else {
                    format!("\\u{:04x}", c as u32)
                }
            })
            .collect()
    }

    fn percent_all(s: &str) -> String {
        s.bytes().map(|b| format!("%{b:02X}")).collect()
    }

    #[test]
    fn raw_key() {
        gone(KEY);
        assert_eq!(
            r().redact(&format!("a {KEY} b {KEY}")),
            "a [redacted] b [redacted]"
        );
    }

    #[test]
    fn json_escapes_of_any_character() {
        gone(&KEY.replace('-', "\\u002d"));
        gone(&KEY.replace('-', "\\u002D"));
        gone(&json_escape_all(KEY, false));
        gone(&json_escape_all(KEY, true));
        gone(&KEY.replace('/', "\\/"));
        // Every other character escaped.
        let mixed: String = KEY
            .chars()
            .enumerate()
            .map(|(i, c)| {
                if i % 2 == 0 {
                    format!("\\u{:04x}", c as u32)
                } else {
                    c.to_string()
                }
            })
            .collect();
        gone(&mixed);
        // serde_json's own escaping, and a JSON string inside a JSON string.
        let once = serde_json::to_string(&json_escape_all(KEY, false)).expect("json");
        gone(&once);
        gone(&KEY.replace('-', "\\\\u002d"));
    }

    #[test]
    fn url_encodings() {
        gone(&percent_all(KEY));
        gone(&percent_all(KEY).to_lowercase());
        let reserved: String = KEY
            .chars()
            .map(|c| match c {
                '/' | '+' | '=' | '~' => format!("%{:02X}", c as u32),
                c => c.to_string(),
            })
            .collect();
        gone(&reserved);
        // Encoded twice.
        gone(&percent_all(KEY).replace('%', "%25"));
    }

    #[test]
    fn base64_of_the_key_and_of_basic_credentials() {
        for engine in [&STANDARD, &URL_SAFE, &STANDARD_NO_PAD, &URL_SAFE_NO_PAD] {
            gone(&engine.encode(KEY));
            for user in ["", "u", "us", "use", "user", "apikey", "x-api-user"] {
                let cred = engine.encode(format!("{user}:{KEY}"));
                gone(&cred);
                gone(&format!("Basic {cred}"));
                // A base64 credential that was then JSON- or URL-escaped.
                gone(&cred.replace('/', "\\/"));
                gone(&cred.replace('+', "%2B").replace('/', "%2F"));
            }
        }
    }

    #[test]
    fn what_is_left_of_a_base64_credential_does_not_decode_to_the_key() {
        for user in ["", "a", "ab", "abc", "abcd"] {
            let cred = STANDARD.encode(format!("{user}:{KEY}"));
            let out = r().redact(&cred);
            let (before, after) = out.split_once(REDACTED).expect("redacted");
            // Before: the user and `:`, plus at most one character shared with the key;
            // after: at most one shared character and the padding.
            assert!(
                before.len() <= ((user.len() + 1) * 8).div_ceil(6),
                "{user}: {out}"
            );
            assert!(after.len() <= 3, "{user}: {out}");
        }
    }

    #[test]
    fn json_values_and_keys() {
        let mut v = serde_json::json!({
            "reply": format!("key is {KEY}"),
            "nested": [{"error": KEY.replace('-', "\\u002d")}, 3, null],
            KEY: "a key as a map key",
        });
        r().redact_json(&mut v);
        let text = v.to_string();
        assert!(
            !text.contains("sk-proj") && !text.contains("\\u002d"),
            "{text}"
        );
        assert_eq!(v["reply"], "key is [redacted]");
        assert_eq!(v["[redacted]"], "a key as a map key");
        assert_eq!(v["nested"][1], 3);
    }

    #[test]
    fn text_without_the_key_is_unchanged() {
        let texts = [
            "",
            "plain words",
            "100% sure, 50%% off, %zz, %4",
            "\\u12 \\uXYZW trailing \\",
            "ünïcödé ✓ \\u00e9 %C3%A9 \u{1F600}",
            "sk-proj_T3st.Key~9f/A+Z",
        ];
        for t in texts {
            assert_eq!(r().redact(t), t);
        }
        let image = STANDARD.encode(vec![7u8; 3000]);
        assert_eq!(r().redact(&image), image);
    }

    #[test]
    fn no_key_or_a_short_key_redacts_nothing() {
        assert!(!Redactor::none().is_active());
        assert!(!Redactor::for_key(Some("ab")).is_active());
        assert_eq!(Redactor::for_key(None).redact("sk-1"), "sk-1");
        // A short key is still found raw, only not as base64.
        assert_eq!(
            Redactor::for_key(Some("k3y9")).redact("a k3y9 b"),
            "a [redacted] b"
        );
    }

    #[test]
    fn debug_does_not_show_the_key() {
        let d = format!("{:?}", r());
        assert!(!d.contains("sk-") && d.starts_with("Redactor("), "{d}");
    }

    proptest::proptest! {
        /// Any text around any mixture of escaped and raw characters of the key.
        #[test]
        fn escaped_key_in_random_text(prefix in ".{0,20}", suffix in ".{0,20}", mask in proptest::collection::vec(0u8..3, 25)) {
            let encoded: String = KEY.chars().zip(mask.iter().cycle()).map(|(c, m)| match m {
                0 => c.to_string(),
                1 => format!("\\u{:04x}", c as u32),
                _ => format!("%{:02x}", c as u32),
            }).collect();
            let out = r().redact(&format!("{prefix}{encoded}{suffix}"));
            proptest::prop_assert!(out.contains(REDACTED));
            proptest::prop_assert!(!out.contains(KEY));
        }
    }
}
