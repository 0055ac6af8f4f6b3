//! `harnessvln compare` on the real binary: two runs of one episode that differ by one edit
//! of the planner script report the decision where they part; two evaluations that differ
//! by the step cap report the outcome change and the SR/SPL deltas.

use std::path::Path;
use std::process::{Command, Output};

use serde_json::Value;

use crate::common::scenario_run::{root, temp_dir};

const BIN: &str = env!("CARGO_BIN_EXE_harnessvln");
const SMOKE: &str = "scenarios/smoke/objectnav-in-view.yaml";

fn harnessvln(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .current_dir(root())
        .output()
        .expect("spawn harnessvln")
}

fn ok(out: Output) -> String {
    assert!(
        out.status.success(),
        "harnessvln failed ({:?}): {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("mkdir");
    for e in std::fs::read_dir(from).expect("list") {
        let p = e.expect("entry").path();
        let dest = to.join(p.file_name().expect("name"));
        if p.is_dir() {
            copy_dir(&p, &dest);
        } else {
            std::fs::copy(&p, &dest).expect("copy");
        }
    }
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

#[test]
fn one_script_edit_shows_as_the_first_diverging_decision() {
    let tmp = temp_dir("compare-episode");
    // B's planner keeps 0.9 m from the chair instead of 0.6 m when it approaches.
    let scripts = tmp.join("scripts");
    copy_dir(&root().join("scripts"), &scripts);
    let planner = scripts.join("planners/heuristic.rhai");
    let text = std::fs::read_to_string(&planner).expect("read planner");
    let edited = text.replacen(
        "return reply(updates, approach(s, g.projected_xy, 0.6));",
        "return reply(updates, approach(s, g.projected_xy, 0.9));",
        1,
    );
    assert_ne!(edited, text, "the edit applies");
    std::fs::write(&planner, edited).expect("write planner");
    let (a, b) = (tmp.join("a"), tmp.join("b"));
    ok(harnessvln(&["run", SMOKE, "--out", s(&a), "--quiet"]));
    ok(harnessvln(&[
        "run",
        SMOKE,
        "--out",
        s(&b),
        "--quiet",
        "--scripts",
        s(&scripts),
    ]));

    let json: Value =
        serde_json::from_str(&ok(harnessvln(&["compare", s(&a), s(&b), "--json"]))).expect("json");
    assert_eq!(json["kind"], "episode");
    let e = &json["episodes"][0];
    let d = &e["first_divergence"];
    // Decision 1 grounds the chair in both; the approach is where they part.
    assert_eq!(d["decision"], 2, "{json}");
    assert_eq!(d["a"]["tool"], "navigate_to");
    assert_eq!(d["b"]["tool"], "navigate_to");
    assert_ne!(d["a"]["args"], d["b"]["args"]);
    let text = ok(harnessvln(&["compare", s(&a), s(&b)]));
    assert!(text.contains("first divergence at decision 2"), "{text}");
    assert!(text.contains("A: navigate_to"), "{text}");

    // A run compared with itself parts nowhere.
    let same: Value =
        serde_json::from_str(&ok(harnessvln(&["compare", s(&a), s(&a), "--json"]))).expect("json");
    assert!(same["episodes"][0]["first_divergence"].is_null());
    assert_eq!(same["sr"]["delta"], 0.0);
}

#[test]
fn two_evaluations_compare_by_outcome_and_deltas() {
    let tmp = temp_dir("compare-eval");
    let suite = tmp.join("suite");
    std::fs::create_dir_all(&suite).expect("suite");
    std::fs::copy(root().join(SMOKE), suite.join("in-view.yaml")).expect("copy");
    let (a, b) = (tmp.join("a"), tmp.join("b"));
    ok(harnessvln(&["eval", s(&suite), "--out", s(&a), "--quiet"]));
    // Twelve steps are one observation turn: B cannot reach the chair.
    ok(harnessvln(&[
        "eval",
        s(&suite),
        "--out",
        s(&b),
        "--quiet",
        "--max-steps",
        "12",
    ]));
    let json: Value =
        serde_json::from_str(&ok(harnessvln(&["compare", s(&a), s(&b), "--json"]))).expect("json");
    assert_eq!(json["kind"], "eval");
    let e = &json["episodes"][0];
    assert_eq!(e["outcome_changed"], true, "{json}");
    assert_eq!(e["a"]["failure_category"], "success");
    assert_eq!(json["sr"]["a"], 1.0);
    assert_eq!(json["sr"]["b"], 0.0);
    assert_eq!(json["sr"]["delta"], -1.0);
    assert!(e["first_divergence"]["decision"].as_u64().is_some());

    // An eval folder against a run folder is refused, naming both.
    let run = a.join("episodes").join("objectnav-in-view");
    let out = harnessvln(&["compare", s(&a), s(&run)]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("is an eval folder") && err.contains("is an episode run folder"),
        "{err}"
    );
}
