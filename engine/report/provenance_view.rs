//! The header of an evaluation page: what was run, with which code, planner, seed, step cap,
//! perception profile, harness switches and scoring protocol, as readable rows.

use sha2::{Digest, Sha256};

use super::eval_data::EvalData;
use crate::eval::Provenance;

fn list<T: std::fmt::Display>(v: &[T]) -> String {
    if v.is_empty() {
        return "-".into();
    }
    v.iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

fn short(rev: &str) -> &str {
    rev.get(..12).unwrap_or(rev)
}

/// SHA-256 over the sorted `id<TAB>scenario-sha256` lines: one value that changes when any
/// episode of the suite is added, removed or edited.
pub fn suite_hash(p: &Provenance) -> Option<String> {
    if p.scenario_sha256.is_empty() {
        return None;
    }
    let mut h = Sha256::new();
    for (id, sha) in &p.scenario_sha256 {
        h.update(format!("{id}\t{sha}\n").as_bytes());
    }
    let hex: String = h.finalize().iter().map(|b| format!("{b:02x}")).collect();
    Some(hex)
}

/// The success criterion as the runs recorded it, per task kind (named `vlnce` where it is
/// exactly that protocol of docs/design.md §12).
pub fn protocol(p: &Provenance) -> String {
    let parts: Vec<String> = p
        .success_distance_m
        .iter()
        .map(|(kind, d)| {
            let ds = d
                .iter()
                .map(|x| format!("{x} m"))
                .collect::<Vec<_>>()
                .join(" / ");
            let target = if kind == "instruction" {
                "geodesic NE to the goal"
            } else {
                "geodesic distance to the nearest target object"
            };
            let name = match (kind.as_str(), d.as_slice()) {
                ("instruction", [x]) if (*x - 3.0).abs() < 1e-9 => " (vlnce)",
                _ => "",
            };
            format!("{kind}{name}: STOP required, {target} < {ds}")
        })
        .collect();
    if parts.is_empty() {
        "-".into()
    } else {
        parts.join("; ")
    }
}

pub fn rows(d: &EvalData) -> Vec<(&'static str, String)> {
    let p = &d.summary.provenance;
    let mut rows = vec![(
        "suite",
        match &p.shard {
            Some(s) if !p.suite.is_empty() => format!("{} (shard {s})", p.suite),
            _ if p.suite.is_empty() => "-".into(),
            _ => p.suite.clone(),
        },
    )];
    rows.push(("episodes", d.records.len().to_string()));
    let runs: Vec<&str> = p.run_git_revs.iter().map(|r| short(r)).collect();
    let eval_rev = p.git_rev.as_deref().map(short);
    let rev = match (eval_rev, runs.as_slice()) {
        (Some(e), [r]) if e.starts_with(r) || r.starts_with(e) => e.to_string(),
        (Some(e), []) => e.to_string(),
        (Some(e), rs) => format!("{e} (eval); episodes ran at {}", rs.join(", ")),
        (None, rs) => list(rs),
    };
    rows.push(("git revision", rev));
    rows.push((
        "suite hash",
        suite_hash(p)
            .map(|h| format!("{} ({} scenario files)", &h[..16], p.scenario_sha256.len()))
            .unwrap_or_else(|| "-".into()),
    ));
    rows.push(("planner / model", list(&p.planners)));
    rows.push(("seed", list(&p.seeds)));
    rows.push(("step cap", list(&p.max_steps)));
    rows.push(("perception profile", list(&d.profiles)));
    rows.push(("harness switches", list(&d.switches)));
    rows.push((
        "forwarded flags",
        if p.overrides.is_empty() {
            "none".into()
        } else {
            p.overrides.join(" ")
        },
    ));
    rows.push(("protocol", protocol(p)));
    rows
}
