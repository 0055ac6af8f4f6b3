//! `harnessvln compare` on the real binary: two runs of one episode that differ by one edit
//! of the planner script report the decision where they part; two evaluations that differ
//! by the step cap report the outcome change and the SR/SPL deltas; two evaluations of one
//! suite get the exact McNemar p-value and paired-bootstrap intervals, over the episodes
//! matched by id.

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
    // One pair, A's success only: no evidence (p = 1), the difference is -100 points.
    let p = &json["paired"];
    assert_eq!(p["paired"], 1, "{json}");
    assert_eq!(p["mcnemar"]["a_only"], 1);
    assert_eq!(p["mcnemar"]["p_value"], 1.0);
    assert_eq!(p["sr_difference_ci95"]["lo"], -1.0);
    assert_eq!(p["sr_difference_ci95"]["hi"], -1.0);
    let text = ok(harnessvln(&["compare", s(&a), s(&b)]));
    assert!(text.contains("exact McNemar: p = 1.0000"), "{text}");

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

/// An eval folder of hand-made records, (episode id, success, SPL) each; without episode
/// folders, so the decisions are reported as not compared.
fn eval_folder(dir: &Path, outcomes: &[(String, bool, f64)]) {
    std::fs::create_dir_all(dir).expect("eval folder");
    let lines: Vec<String> = outcomes
        .iter()
        .map(|(id, success, spl)| {
            serde_json::json!({
                "episode_id": id, "family": "objectnav", "task_kind": "objectnav",
                "scenario": "s.yaml", "scenario_sha256": "00",
                "failure_category": if *success { "success" } else { "stopped_early" },
                "metrics": {"episode_id": id, "success": u8::from(*success),
                    "oracle_success": 1, "spl": spl, "ne": 1.0},
            })
            .to_string()
        })
        .collect();
    std::fs::write(dir.join("results.jsonl"), lines.join("\n") + "\n").expect("results");
}

#[test]
fn two_evaluations_get_mcnemar_and_paired_intervals_over_matched_episodes() {
    let tmp = temp_dir("compare-paired");
    let id = |k: usize| format!("e{k:02}");
    // A solves e00 and e01 (SPL 0.6); B solves e01..e09 (SPL 0.4): discordant pairs 1 and 8.
    let mut a: Vec<(String, bool, f64)> = (0..10)
        .map(|k| (id(k), k < 2, if k < 2 { 0.6 } else { 0.0 }))
        .collect();
    let mut b: Vec<(String, bool, f64)> = (0..10)
        .map(|k| (id(k), k >= 1, if k >= 1 { 0.4 } else { 0.0 }))
        .collect();
    a.push(("only-a".into(), true, 1.0));
    b.push(("only-b".into(), false, 0.0));
    let (da, db) = (tmp.join("a"), tmp.join("b"));
    eval_folder(&da, &a);
    eval_folder(&db, &b);

    let json: Value = serde_json::from_str(&ok(harnessvln(&["compare", s(&da), s(&db), "--json"])))
        .expect("json");
    let p = &json["paired"];
    assert_eq!(p["paired"], 10, "{json}");
    assert_eq!(json["only_in_a"], serde_json::json!(["only-a"]));
    assert_eq!(json["only_in_b"], serde_json::json!(["only-b"]));
    let m = &p["mcnemar"];
    assert_eq!(
        (m["a_only"].as_u64(), m["b_only"].as_u64()),
        (Some(1), Some(8))
    );
    // 2 (C(9,0) + C(9,1)) / 2^9.
    assert_eq!(m["p_value"], 0.0390625);
    // SR 20 -> 90 %; SPL 0.12 -> 0.36.
    let diff = |k: &str| p[k].as_f64().expect(k);
    assert!((diff("sr_difference") - 0.7).abs() < 1e-12);
    assert!((diff("spl_difference") - 0.24).abs() < 1e-12);
    let (lo, hi) = (
        p["sr_difference_ci95"]["lo"].as_f64().unwrap(),
        p["sr_difference_ci95"]["hi"].as_f64().unwrap(),
    );
    assert!(0.0 < lo && lo < 0.7 && 0.7 < hi && hi <= 1.0, "{p}");

    let text = ok(harnessvln(&["compare", s(&da), s(&db)]));
    for want in [
        "paired: 10 episode(s) matched by id; unpaired: 1 only in A, 1 only in B",
        "success, exact McNemar: p = 0.0391 (A only 1, B only 8, both 1, neither 0)",
        "B - A, paired bootstrap 95% (2000 resamples, seed 26): SR +70.0 points [",
        "; SPL +24.0 points [",
        "only in A: only-a",
        "only in B: only-b",
    ] {
        assert!(text.contains(want), "{want}\n{text}");
    }
    // The bootstrap is seeded: the same folders print the same bytes.
    assert_eq!(ok(harnessvln(&["compare", s(&da), s(&db)])), text);
}
