//! A pass over the YAML event stream before serde sees the document: it refuses what the
//! scenario format never needs and what could hang or exhaust the loader: tags
//! (`!!python/object`, `!foo`), aliases that expand beyond a budget (a million aliases of
//! one 4 KB anchor would be 4 GB once deserialized), recursive aliases and deep nesting.
//! serde_yaml ignores most tags and bounds only the number of alias jumps, not what they
//! expand to. The pass also knows the field path at every position, which names the field
//! of a syntax error.

use std::collections::{HashMap, HashSet};

use saphyr_parser::{Event, Parser, ScanError, Span, Tag};

use super::bounds::{EXPANDED_BYTES_MAX, EXPANDED_NODES_MAX, NESTING_MAX};

/// One problem found in the raw YAML, at a 1-based line and column, under a field path.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) struct Problem {
    pub line: usize,
    pub column: usize,
    pub path: String,
    pub message: String,
    /// The YAML itself is malformed (the pass stopped there).
    pub syntax: bool,
}

/// Checks the raw document: every problem found (tags are all listed; the first budget,
/// nesting or syntax problem ends the pass).
pub(super) fn check(text: &str) -> Vec<Problem> {
    let mut walk = Walk::default();
    walk.run(text, None);
    walk.problems
}

/// The field path of the node at or just before `(line, column)` (1-based), for errors
/// whose path serde could not tell (e.g. a syntax error only serde_yaml's parser reports).
pub(super) fn path_at(text: &str, line: usize, column: usize) -> String {
    let mut walk = Walk::default();
    walk.run(text, Some((line, column)));
    walk.last_path
}

/// 1-based `(line, column)` of the value at each path, or of its deepest existing ancestor
/// when the path is absent (a missing `task.target` points at `task`); one pass for all.
pub(super) fn locate_all(text: &str, paths: &[String]) -> Vec<Option<(usize, usize)>> {
    let chains: Vec<Vec<String>> = paths.iter().map(|p| ancestors(p)).collect();
    let mut walk = Walk {
        wanted: chains.iter().flatten().cloned().collect(),
        ..Walk::default()
    };
    walk.run(text, None);
    chains
        .iter()
        .map(|chain| chain.iter().find_map(|p| walk.found.get(p).copied()))
        .collect()
}

/// `a.b[0].c`, `a.b[0]`, `a.b`, `a`, `` (the root).
fn ancestors(path: &str) -> Vec<String> {
    let mut out = vec![path.to_string()];
    let mut rest = path;
    while let Some(cut) = rest.rfind(['.', '[']) {
        rest = &rest[..cut];
        out.push(rest.to_string());
    }
    if !path.is_empty() {
        out.push(String::new());
    }
    out
}

/// Core-schema tags (`!!str`, `!!int`, ...) only restate what a plain scalar already is.
const CORE_TAGS: [&str; 7] = ["str", "int", "float", "bool", "null", "seq", "map"];

fn allowed(tag: &Tag) -> bool {
    tag.is_yaml_core_schema() && CORE_TAGS.contains(&tag.suffix.as_str())
}

/// An open sequence or mapping.
struct Frame {
    /// `.key` or `[i]`: how its parent reaches it (empty for the document root).
    segment: String,
    kind: Kind,
    /// Expanded totals when it opened, so its own size is known when it closes.
    nodes_before: u64,
    bytes_before: u64,
    anchor: usize,
}

enum Kind {
    Sequence {
        next: usize,
    },
    /// `key` is the latest key; `in_value` says the next node is its value.
    Mapping {
        key: String,
        in_value: bool,
    },
}

#[derive(Default)]
struct Walk {
    frames: Vec<Frame>,
    /// Expanded size `(nodes, bytes)` of each completed anchor, by anchor id.
    anchors: HashMap<usize, (u64, u64)>,
    nodes: u64,
    bytes: u64,
    last_path: String,
    problems: Vec<Problem>,
    /// Paths whose value positions to record (for [`locate_all`]).
    wanted: HashSet<String>,
    found: HashMap<String, (usize, usize)>,
}

impl Walk {
    fn run(&mut self, text: &str, stop_after: Option<(usize, usize)>) {
        let mut parser = Parser::new_from_str(text);
        while let Some(next) = parser.next_event() {
            let (event, span) = match next {
                Ok(found) => found,
                Err(err) => return self.syntax(&err),
            };
            let at = position(&span);
            if stop_after.is_some_and(|stop| at > stop) {
                return;
            }
            if !self.event(event, at) {
                return;
            }
        }
    }

    /// Handles one event; `false` ends the pass.
    fn event(&mut self, event: Event<'_>, at: (usize, usize)) -> bool {
        let is_sequence = matches!(event, Event::SequenceStart(..));
        match event {
            Event::Scalar(value, _, anchor, tag) => {
                let path = self.enter_child(&value, at);
                self.tag(tag.as_deref(), at, &path);
                self.nodes += 1;
                self.bytes += value.len() as u64;
                if anchor > 0 {
                    self.anchors.insert(anchor, (1, value.len() as u64));
                }
                self.leave_child();
                self.within_budget(at, &path)
            }
            Event::Alias(id) => {
                let path = self.enter_child("", at);
                let Some(&(nodes, bytes)) = self.anchors.get(&id) else {
                    self.problem(
                        at,
                        &path,
                        "an alias inside the node it refers to would repeat forever",
                    );
                    return false;
                };
                self.nodes = self.nodes.saturating_add(nodes);
                self.bytes = self.bytes.saturating_add(bytes);
                self.leave_child();
                self.within_budget(at, &path)
            }
            Event::SequenceStart(anchor, tag) | Event::MappingStart(anchor, tag) => {
                let path = self.enter_child("", at);
                self.tag(tag.as_deref(), at, &path);
                if self.frames.len() >= NESTING_MAX {
                    self.problem(
                        at,
                        &path,
                        format!(
                            "nested deeper than {NESTING_MAX} levels; the scenario format needs 5"
                        ),
                    );
                    return false;
                }
                let segment = self.child_segment();
                self.nodes += 1;
                self.frames.push(Frame {
                    segment,
                    kind: if is_sequence {
                        Kind::Sequence { next: 0 }
                    } else {
                        Kind::Mapping {
                            key: String::new(),
                            in_value: false,
                        }
                    },
                    nodes_before: self.nodes - 1,
                    bytes_before: self.bytes,
                    anchor,
                });
                self.within_budget(at, &path)
            }
            Event::SequenceEnd | Event::MappingEnd => {
                if let Some(frame) = self.frames.pop() {
                    if frame.anchor > 0 {
                        let size = (
                            self.nodes - frame.nodes_before,
                            self.bytes - frame.bytes_before,
                        );
                        self.anchors.insert(frame.anchor, size);
                    }
                    self.leave_child();
                }
                true
            }
            Event::DocumentStart(_) | Event::DocumentEnd => {
                // Anchors do not cross documents; the budget covers the whole stream.
                self.anchors.clear();
                true
            }
            Event::StreamStart | Event::StreamEnd | Event::Nothing => true,
        }
    }

    /// Called when a node starts: records a mapping key and returns the node's path (a key's
    /// path is the field it names, like its value's).
    fn enter_child(&mut self, scalar: &str, at: (usize, usize)) -> String {
        let is_key = matches!(
            self.frames.last().map(|f| &f.kind),
            Some(Kind::Mapping {
                in_value: false,
                ..
            })
        );
        let segment = match self.frames.last_mut().map(|f| &mut f.kind) {
            None => String::new(),
            Some(Kind::Sequence { next }) => format!("[{next}]"),
            Some(Kind::Mapping { key, in_value }) => {
                if !*in_value {
                    *key = if scalar.is_empty() { "?" } else { scalar }.to_string();
                }
                format!(".{key}")
            }
        };
        let path = format!("{}{segment}", self.container_path());
        let path = path.trim_start_matches('.').to_string();
        if !is_key && self.wanted.contains(&path) {
            self.found.entry(path.clone()).or_insert(at);
        }
        self.last_path = path.clone();
        path
    }

    /// The segment under which a container opening now is reached from its parent.
    fn child_segment(&self) -> String {
        match self.frames.last().map(|f| &f.kind) {
            Some(Kind::Sequence { next }) => format!("[{next}]"),
            Some(Kind::Mapping { key, .. }) => format!(".{key}"),
            None => String::new(),
        }
    }

    /// Called when a node ends: a mapping alternates key and value, a sequence counts.
    fn leave_child(&mut self) {
        match self.frames.last_mut().map(|f| &mut f.kind) {
            Some(Kind::Sequence { next }) => *next += 1,
            Some(Kind::Mapping { in_value, .. }) => *in_value = !*in_value,
            None => {}
        }
    }

    fn container_path(&self) -> String {
        self.frames.iter().map(|f| f.segment.as_str()).collect()
    }

    fn tag(&mut self, tag: Option<&Tag>, at: (usize, usize), path: &str) {
        if let Some(tag) = tag
            && !allowed(tag)
        {
            self.problem(
                at,
                path,
                format!(
                    "YAML tag `{}` is not allowed; scenario values are plain YAML",
                    written(tag)
                ),
            );
        }
    }

    fn within_budget(&mut self, at: (usize, usize), path: &str) -> bool {
        if self.nodes > EXPANDED_NODES_MAX || self.bytes > EXPANDED_BYTES_MAX {
            self.problem(
                at,
                path,
                format!(
                    "the document expands (through aliases) beyond {EXPANDED_NODES_MAX} nodes or {EXPANDED_BYTES_MAX} bytes of text"
                ),
            );
            return false;
        }
        true
    }

    fn syntax(&mut self, err: &ScanError) {
        let mark = err.marker();
        let path = self.last_path.clone();
        self.problem((mark.line(), mark.col() + 1), &path, err.info().to_string());
        if let Some(p) = self.problems.last_mut() {
            p.syntax = true;
        }
    }

    fn problem(&mut self, at: (usize, usize), path: &str, message: impl Into<String>) {
        self.problems.push(Problem {
            line: at.0,
            column: at.1,
            path: path.to_string(),
            message: message.into(),
            syntax: false,
        });
    }
}

/// A tag as it was written: `!!python/object`, `!foo`.
fn written(tag: &Tag) -> String {
    match tag.handle.as_str() {
        "tag:yaml.org,2002:" => format!("!!{}", tag.suffix),
        "!" => format!("!{}", tag.suffix),
        handle => format!("{handle}{}", tag.suffix),
    }
}

fn position(span: &Span) -> (usize, usize) {
    (span.start.line(), span.start.col() + 1)
}
