//! Observation rotations are environment steps: a 12-view panorama costs 12 steps, the
//! 4-view observation 12 (four 90-degree turns of three 30-degree steps), and both end
//! facing where they started.

use std::process::Command;

const PLANNER: &str = r#"
fn plan(role, ctx) {
    if role == "init" { return #{ todos: [] }; }
    if ctx.state.decision == 0 { return #{ action: "observe_panorama" }; }
    #{ action: "request_stop", stop: true }
}
"#;

const SCENARIO: &str = r#"
name: observation-cost
world:
  rooms:
    - {name: room, type: living_room, min: [0, 0], max: [6, 5]}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [4.5, 2.5], color: [0.6, 0.3, 0.1]}
agent:
  start: {at: [1.0, 2.5], yaw: 40}
task: {kind: objectnav, target: chair}
limits: {max_steps: 100}
planner: {script: planner.rhai}
"#;

#[test]
fn a_panorama_costs_twelve_steps_and_ends_at_the_start_heading() {
    let dir = crate::common::scenario_run::temp_dir("observation-cost");
    std::fs::write(dir.join("planner.rhai"), PLANNER).unwrap();
    std::fs::write(dir.join("cost.yaml"), SCENARIO).unwrap();
    let out_dir = dir.join("run");
    let out = Command::new(env!("CARGO_BIN_EXE_harnessvln"))
        .arg("run")
        .arg(dir.join("cost.yaml"))
        .arg("--out")
        .arg(&out_dir)
        .arg("--quiet")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let events = harnessvln::score::read_events(&out_dir.join("events.jsonl")).unwrap();
    let first = &events[0];
    assert_eq!(first.tool.as_deref(), Some("observe_panorama"), "{first}");
    let feedback = first.feedback.as_ref().unwrap();
    assert_eq!(feedback.steps_used, 12, "{first}");
    assert_eq!(feedback.measurements["views"].as_array().unwrap().len(), 12);
    // The loop's 4-view observation came first: 12 steps, then the panorama's 12.
    assert_eq!(first.step, 24, "{first}");
    let yaw = first.pose.yaw_rad;
    assert!(
        (yaw - 40f64.to_radians()).abs() < 1e-6,
        "ends facing the start heading, yaw {yaw}"
    );
    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("metrics.json")).unwrap())
            .unwrap();
    // Every observation turns a full circle, so rotation steps come in twelves.
    let rotations = metrics["rotation_steps"].as_u64().unwrap();
    assert!(rotations >= 24 && rotations.is_multiple_of(12), "{metrics}");
}
