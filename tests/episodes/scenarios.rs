//! Scenario tests: each YAML under scenarios/ is run for real (pybullet world, embedded
//! Python, Rhai loop, offline planner) and checked against its own `expect:` block.

mod common_run;
use common_run::{assert_expectations, run_scenario};

macro_rules! scenario_test {
    ($name:ident, $file:literal) => {
        #[test]
        fn $name() {
            let run = run_scenario($file, &[]);
            assert_expectations($file, &run);
        }
    };
}

scenario_test!(smoke_objectnav_in_view, "smoke/objectnav-in-view.yaml");
scenario_test!(smoke_objectnav_next_room, "smoke/objectnav-next-room.yaml");
scenario_test!(
    smoke_objectnav_facing_wall,
    "smoke/objectnav-facing-wall.yaml"
);

scenario_test!(
    fault_ovon1297_false_positive,
    "faults/ovon1297-false-positive.yaml"
);
scenario_test!(fault_depth_unavailable, "faults/depth-unavailable.yaml");
scenario_test!(fault_python_exception, "faults/python-exception.yaml");
scenario_test!(fault_unreachable, "faults/unreachable.yaml");
scenario_test!(fault_collision, "faults/collision.yaml");
scenario_test!(fault_no_progress, "faults/no-progress.yaml");

scenario_test!(
    instruction_corridor_to_landmark,
    "instruction/corridor-to-landmark.yaml"
);
scenario_test!(
    instruction_enter_kitchen,
    "instruction/enter-kitchen-stop-by-fridge.yaml"
);
scenario_test!(
    instruction_two_segment_route,
    "instruction/two-segment-route.yaml"
);
scenario_test!(
    combined_route_then_teddy,
    "instruction/combined-route-then-teddy.yaml"
);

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
fn a_misspelled_field_fails_to_load_with_file_line_and_column() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_harnessvln"))
        .arg("run")
        .arg(common_run::root().join("scenarios/smoke/bad-misspelled-field.yaml"))
        .arg("--quiet")
        .output()
        .expect("spawn");
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("bad-misspelled-field.yaml:"), "{stderr}");
    assert!(stderr.contains("unknown field"), "{stderr}");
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
