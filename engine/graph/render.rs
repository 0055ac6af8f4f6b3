//! Compact prompt text of a retrieval set. Its size is bounded by the retrieval limits
//! alone: every line is clipped to `LINE_MAX_CHARS` and the number of lines is fixed by
//! the place, entity and failure caps, so a graph of 100k places renders no longer than
//! one of 1k (see [`max_rendered_chars`]).

use std::fmt::Write;

use crate::state::GraphConfig;

use super::retrieval::{MAX_SUBGOAL_CHARS, PlaceRole, RetrievalSet};

pub const LINE_MAX_CHARS: usize = 240;
/// Longest id or label printed; ids come from callers and are not trusted to be short.
const MAX_ID_CHARS: usize = 24;

fn clip(s: &str, n: usize) -> String {
    if s.chars().count() <= n {
        s.to_string()
    } else {
        s.chars().take(n.saturating_sub(1)).chain(['~']).collect()
    }
}

fn push_line(out: &mut String, line: &str) {
    out.push_str(&clip(line, LINE_MAX_CHARS));
    out.push('\n');
}

/// Upper bound on `render_text().chars().count()` for a config.
pub fn max_rendered_chars(config: &GraphConfig) -> usize {
    // header + links, and per place: its line, entity lines, a failures line, an evidence line.
    let lines = 2 + config.retrieval_place_limit * (3 + config.retrieval_entities_per_place);
    lines * (LINE_MAX_CHARS + 1)
}

impl RetrievalSet {
    /// Text for the planner: one line per place with its score parts, words and
    /// waypoints, indented lines for its entities, applicable failures and evidence, and
    /// one line of the navigable links among the retrieved places.
    pub fn render_text(&self) -> String {
        let mut out = String::new();
        // One-storey memory reads as it always did; once a place is upstairs, each names its floor.
        let name_floors = self.places.iter().any(|p| p.floor != 0);
        push_line(
            &mut out,
            &format!(
                "memory for {} \"{}\" at step {}: {} place(s)",
                clip(&self.subgoal_key, MAX_ID_CHARS),
                clip(&self.subgoal_text, MAX_SUBGOAL_CHARS),
                self.now_step,
                self.places.len()
            ),
        );
        for p in &self.places {
            let mut line = format!("[{}] ", clip(&p.place_id, MAX_ID_CHARS));
            match (p.role, &p.via) {
                (PlaceRole::Neighbor, Some(v)) => {
                    let _ = write!(line, "next to {}", clip(v, MAX_ID_CHARS));
                }
                _ => line.push_str("seed"),
            }
            let s = &p.score;
            let _ = write!(
                line,
                " s={:.2} (R {:.2} C {:.2} A {:.2} fail {}) at ({:.1},{:.1})",
                s.total,
                s.relevance,
                s.recency,
                s.salience,
                s.applicable_failures,
                p.position[0],
                p.position[1]
            );
            if name_floors {
                let _ = write!(line, " on floor {}", p.floor);
            }
            if let Some(d) = p.distance_m {
                let _ = write!(line, " {d:.1} m away");
            }
            let _ = write!(
                line,
                "; seen {}..{}, visits {}",
                p.first_seen, p.last_seen, p.visits
            );
            if !p.tokens.is_empty() {
                let words: Vec<String> = p.tokens.iter().map(|t| clip(t, MAX_ID_CHARS)).collect();
                let _ = write!(line, "; words: {}", words.join(" "));
            }
            if !p.waypoints.is_empty() {
                let wps: Vec<String> = p
                    .waypoints
                    .iter()
                    .map(|w| format!("({:.1},{:.1})", w[0], w[1]))
                    .collect();
                let _ = write!(line, "; waypoints {}", wps.join(" "));
            }
            push_line(&mut out, &line);
            for e in &p.entities {
                let mut l = format!(
                    "  {} {} conf {:.2} at ({:.1},{:.1}) seen {}",
                    clip(&e.entity_id, MAX_ID_CHARS),
                    clip(&e.category, MAX_ID_CHARS),
                    e.confidence,
                    e.position[0],
                    e.position[1],
                    e.last_seen
                );
                if !e.aliases.is_empty() {
                    let a: Vec<String> = e.aliases.iter().map(|a| clip(a, MAX_ID_CHARS)).collect();
                    let _ = write!(l, " aka {}", a.join("/"));
                }
                if !e.supporting_views.is_empty() {
                    let v: Vec<String> = e
                        .supporting_views
                        .iter()
                        .map(|v| clip(v, MAX_ID_CHARS))
                        .collect();
                    let _ = write!(l, " views {}", v.join(","));
                }
                push_line(&mut out, &l);
            }
            if !p.failures.is_empty() {
                let f: Vec<String> = p
                    .failures
                    .iter()
                    .map(|a| {
                        let ev = a
                            .event_ids
                            .last()
                            .map(|e| clip(e, MAX_ID_CHARS))
                            .unwrap_or_default();
                        format!(
                            "{} w {:.2} step {} ({ev})",
                            clip(&a.failure_type, MAX_ID_CHARS),
                            a.weight,
                            a.step
                        )
                    })
                    .collect();
                push_line(&mut out, &format!("  failed here: {}", f.join("; ")));
            }
            if !p.observation_ids.is_empty() {
                let v: Vec<String> = p
                    .observation_ids
                    .iter()
                    .map(|v| clip(v, MAX_ID_CHARS))
                    .collect();
                push_line(&mut out, &format!("  evidence: {}", v.join(" ")));
            }
        }
        if !self.relations.is_empty() {
            let links: Vec<String> = self
                .relations
                .iter()
                .map(|r| {
                    let mark = if r.failures.is_empty() {
                        ""
                    } else {
                        " (failed)"
                    };
                    format!(
                        "{}<->{}{mark}",
                        clip(&r.from, MAX_ID_CHARS),
                        clip(&r.to, MAX_ID_CHARS)
                    )
                })
                .collect();
            push_line(&mut out, &format!("links: {}", links.join(", ")));
        }
        out
    }
}
