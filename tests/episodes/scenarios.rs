//! What particular scenarios must show beyond their `expect:` blocks (those are checked for
//! every file by the `scenario_runs` test binary).

use crate::common::scenario_run::run_scenario;

#[test]
fn the_false_positive_stop_is_refused_on_fresh_depth_near_4_6_m() {
    let run = run_scenario("faults/ovon1297-false-positive.yaml", &[]);
    let refused = run
        .events
        .iter()
        .find(|l| l["stop_checks"]["reason"] == "stop_geometric_failed")
        .expect("a refused stop");
    let depth = refused["stop_checks"]["depth_median_m"].as_f64().unwrap();
    assert!((depth - 4.6).abs() < 0.15, "fresh depth {depth}");
    assert_eq!(refused["stop_checks"]["mode"], "depth");
    // The projected navigation target was close: only fresh depth caught the false positive.
    assert!(
        refused["stop_checks"]["projected_dist_m"].as_f64().unwrap() <= 1.0,
        "{refused}"
    );
    assert_eq!(run.metrics["success"], 1);
}

#[test]
fn a_python_exception_is_failed_feedback_with_its_traceback() {
    let run = run_scenario("faults/python-exception.yaml", &[]);
    let failed = run
        .events
        .iter()
        .find(|l| l["feedback"]["failure"]["type"] == "python_exception")
        .expect("a failed tool call");
    assert_eq!(failed["feedback"]["status"], "failed");
    let tb = failed["feedback"]["measurements"]["traceback"]
        .as_str()
        .unwrap();
    assert!(
        tb.contains("Traceback") && tb.contains("faults.py") && tb.contains("InjectedFault"),
        "{tb}"
    );
    assert_eq!(run.metrics["success"], 1, "the episode went on");
}

#[test]
fn depth_unavailable_lets_the_projected_target_decide() {
    let run = run_scenario("faults/depth-unavailable.yaml", &[]);
    let stop = run
        .events
        .iter()
        .find(|l| l["stop_checks"]["accepted"] == true)
        .expect("an accepted stop");
    assert_eq!(stop["stop_checks"]["mode"], "projected");
    assert!(stop["stop_checks"]["depth_median_m"].is_null());
    assert!(stop["stop_checks"]["projected_dist_m"].as_f64().unwrap() <= 1.0);
}

#[test]
fn every_decision_line_carries_todos_graph_counts_and_retrieval() {
    let run = run_scenario("smoke/objectnav-in-view.yaml", &[]);
    assert!(!run.events.is_empty());
    for line in &run.events {
        assert!(line["todos"].is_array(), "{line}");
        assert!(line["graph"]["places"].is_number(), "{line}");
        assert!(line.get("retrieval").is_some(), "{line}");
    }
    // The offline planner ended the episode through request_stop, validated by the engine.
    let last = run.events.last().unwrap();
    assert_eq!(last["tool"], "request_stop", "{last}");
    assert_eq!(last["stop_checks"]["accepted"], true, "{last}");
}
