//! What particular scenarios must show beyond their `expect:` blocks (those are checked for
//! every file by the `scenario_runs` test binary).

use harnessvln::tool_api::Status;
use serde_json::json;

use crate::common::scenario_run::run_scenario;

#[test]
fn the_false_positive_stop_is_refused_on_fresh_depth_near_4_6_m() {
    let run = run_scenario("faults/ovon1297-false-positive.yaml", &[]);
    let refused = run
        .events
        .iter()
        .find(|l| l.stop_check("reason") == Some(&json!("stop_geometric_failed")))
        .expect("a refused stop");
    let depth = refused
        .stop_check("depth_median_m")
        .and_then(|d| d.as_f64())
        .unwrap();
    assert!((depth - 4.6).abs() < 0.15, "fresh depth {depth}");
    assert_eq!(refused.stop_check("mode"), Some(&json!("depth")));
    // The projected navigation target was close: only fresh depth caught the false positive.
    assert!(
        refused
            .stop_check("projected_dist_m")
            .and_then(|d| d.as_f64())
            .unwrap()
            <= 1.0,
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
        .find(|l| l.failure_type() == Some("python_exception"))
        .expect("a failed tool call");
    let feedback = failed.feedback.as_ref().unwrap();
    assert_eq!(feedback.status, Status::Failed);
    let tb = feedback.measurements["traceback"].as_str().unwrap();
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
        .find(|l| l.stop_check("accepted") == Some(&json!(true)))
        .expect("an accepted stop");
    assert_eq!(stop.stop_check("mode"), Some(&json!("projected")));
    assert!(stop.stop_check("depth_median_m").unwrap().is_null());
    assert!(
        stop.stop_check("projected_dist_m")
            .and_then(|d| d.as_f64())
            .unwrap()
            <= 1.0
    );
}

#[test]
fn every_decision_line_carries_todos_graph_counts_and_retrieval() {
    let run = run_scenario("smoke/objectnav-in-view.yaml", &[]);
    assert!(!run.events.is_empty());
    for line in &run.events {
        assert!(line.todos.is_array(), "{line}");
        assert!(line.graph.places > 0, "{line}");
        assert!(line.retrieval.is_some(), "{line}");
    }
    // The offline planner ended the episode through request_stop, validated by the engine.
    let last = run.events.last().unwrap();
    assert_eq!(last.tool.as_deref(), Some("request_stop"), "{last}");
    assert_eq!(last.stop_check("accepted"), Some(&json!(true)), "{last}");
}
