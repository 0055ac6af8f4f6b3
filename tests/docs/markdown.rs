//! Just enough Markdown for links and anchors: prose lines (fenced code left out, inline
//! code blanked), inline links and images, reference definitions, `href`/`src` of inline
//! HTML, and headings with the anchors GitHub gives them.

use std::collections::HashSet;

#[derive(Debug, Clone, PartialEq)]
pub struct Link {
    pub target: String,
    /// 1-based line in the file.
    pub line: usize,
    pub image: bool,
}

/// The lines outside fenced code blocks, numbered from 1, with inline code spans blanked
/// (a path in backticks is text, not a link).
fn prose_lines(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut fence: Option<String> = None;
    for (i, line) in text.lines().enumerate() {
        let trimmed = line.trim_start();
        let indent = line.len() - trimmed.len();
        let marker: String = trimmed
            .chars()
            .take_while(|&c| c == '`' || c == '~')
            .collect();
        let is_fence = indent <= 3
            && marker.len() >= 3
            && (marker.chars().all(|c| c == '`') || marker.chars().all(|c| c == '~'));
        match &fence {
            Some(open) => {
                if is_fence && marker.starts_with(open.as_str()) && trimmed.trim() == marker {
                    fence = None;
                }
            }
            None if is_fence => fence = Some(marker),
            None => out.push((i + 1, blank_code_spans(line))),
        }
    }
    out
}

/// `a `b` c` -> `a     c`: a run of n backticks opens a span that the next run of exactly n
/// backticks closes; an unclosed run is literal text.
fn blank_code_spans(line: &str) -> String {
    let chars: Vec<char> = line.chars().collect();
    let mut out = chars.clone();
    let mut i = 0;
    while i < chars.len() {
        if chars[i] != '`' {
            i += 1;
            continue;
        }
        let run = chars[i..].iter().take_while(|&&c| c == '`').count();
        let mut j = i + run;
        let mut close = None;
        while j < chars.len() {
            if chars[j] == '`' {
                let n = chars[j..].iter().take_while(|&&c| c == '`').count();
                if n == run {
                    close = Some(j);
                    break;
                }
                j += n;
            } else {
                j += 1;
            }
        }
        match close {
            Some(c) => {
                for ch in &mut out[i..c + run] {
                    *ch = ' ';
                }
                i = c + run;
            }
            None => i += run,
        }
    }
    out.into_iter().collect()
}

/// Every link target of the file: `[text](target)`, `![alt](target)`, `[label]: target`,
/// `href="target"` and `src="target"`.
pub fn links(text: &str) -> Vec<Link> {
    let mut out = Vec::new();
    for (line_no, line) in prose_lines(text) {
        let chars: Vec<char> = line.chars().collect();
        let mut i = 0;
        while i + 1 < chars.len() {
            if chars[i] == ']' && chars[i + 1] == '(' {
                let mut depth = 0;
                let mut j = i + 1;
                while j < chars.len() {
                    match chars[j] {
                        '(' => depth += 1,
                        ')' => {
                            depth -= 1;
                            if depth == 0 {
                                break;
                            }
                        }
                        _ => {}
                    }
                    j += 1;
                }
                let inner: String = chars[i + 2..j.min(chars.len())].iter().collect();
                let target = inner.split_whitespace().next().unwrap_or("");
                let target = target.trim_start_matches('<').trim_end_matches('>');
                let image =
                    opening_bracket(&chars, i).is_some_and(|o| o > 0 && chars[o - 1] == '!');
                out.push(Link {
                    target: target.to_string(),
                    line: line_no,
                    image,
                });
                i = j;
            }
            i += 1;
        }
        let trimmed = line.trim_start();
        if trimmed.starts_with('[')
            && let Some(close) = trimmed.find("]:")
            && !trimmed[1..close].contains(']')
        {
            let target = trimmed[close + 2..].split_whitespace().next().unwrap_or("");
            out.push(Link {
                target: target.to_string(),
                line: line_no,
                image: false,
            });
        }
        for attr in ["href=\"", "src=\""] {
            let mut rest = line.as_str();
            while let Some(k) = rest.find(attr) {
                rest = &rest[k + attr.len()..];
                let end = rest.find('"').unwrap_or(rest.len());
                out.push(Link {
                    target: rest[..end].to_string(),
                    line: line_no,
                    image: attr == "src=\"",
                });
                rest = &rest[end..];
            }
        }
    }
    out
}

/// The `[` that opens the link text closing at `close`.
fn opening_bracket(chars: &[char], close: usize) -> Option<usize> {
    let mut depth = 0;
    for k in (0..close).rev() {
        match chars[k] {
            ']' => depth += 1,
            '[' if depth == 0 => return Some(k),
            '[' => depth -= 1,
            _ => {}
        }
    }
    None
}

/// GitHub's anchor for a heading: lower case, punctuation other than `-` and `_` dropped,
/// each space a `-`.
pub fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The anchors a file has: one per heading (a repeated heading gets `-1`, `-2`, ...), plus
/// explicit `<a id="...">` / `<a name="...">`.
pub fn anchors(text: &str) -> HashSet<String> {
    let mut out = HashSet::new();
    let mut seen = std::collections::HashMap::<String, usize>::new();
    // Headings are read from the raw lines (code spans in a heading are part of its text).
    let prose: HashSet<usize> = prose_lines(text).into_iter().map(|(n, _)| n).collect();
    for (i, line) in text.lines().enumerate() {
        if !prose.contains(&(i + 1)) {
            continue;
        }
        let trimmed = line.trim_start();
        let hashes = trimmed.chars().take_while(|&c| c == '#').count();
        if (1..=6).contains(&hashes) && trimmed[hashes..].starts_with(' ') {
            let title = trimmed[hashes..].trim().trim_end_matches('#').trim();
            let base = slug(title);
            let n = seen.entry(base.clone()).or_insert(0);
            out.insert(if *n == 0 {
                base.clone()
            } else {
                format!("{base}-{n}")
            });
            *n += 1;
        }
        for attr in ["id=\"", "name=\""] {
            let mut rest = line;
            while let Some(k) = rest.find(attr) {
                rest = &rest[k + attr.len()..];
                let end = rest.find('"').unwrap_or(rest.len());
                out.insert(rest[..end].to_string());
                rest = &rest[end..];
            }
        }
    }
    out
}

#[test]
fn the_parser_finds_links_and_anchors_as_github_does() {
    let text = "# Running on R2R-CE / HM3D\n\
                See [a](docs/a.md#x-y) and ![pic](docs/p.png \"title\"), not `[b](nope.md)`.\n\
                ```sh\n[c](in-code.md)\n```\n\
                ## 9. Scenario format (a contract)\n## Notes\n## Notes\n\
                [ref]: other.md\n";
    let targets: Vec<(String, bool)> = links(text)
        .into_iter()
        .map(|l| (l.target, l.image))
        .collect();
    assert_eq!(
        targets,
        [
            ("docs/a.md#x-y".to_string(), false),
            ("docs/p.png".to_string(), true),
            ("other.md".to_string(), false),
        ]
    );
    let a = anchors(text);
    for want in [
        "running-on-r2r-ce--hm3d",
        "9-scenario-format-a-contract",
        "notes",
        "notes-1",
    ] {
        assert!(a.contains(want), "{want} in {a:?}");
    }
}
