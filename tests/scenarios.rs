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
scenario_test!(smoke_objectnav_facing_wall, "smoke/objectnav-facing-wall.yaml");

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
