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

const REPEAT_PLANNER: &str = r#"
fn plan(role, ctx) {
    if role == "init" { return #{ todos: [] }; }
    let d = ctx.state.decision;
    if d == 0 || d == 2 { return #{ action: "observe" }; }
    if d == 1 { return #{ action: "ground_target", args: #{ query: "chair" } }; }
    if d == 3 { return #{ action: "navigate_to", args: #{ direction: "forward", distance_m: 0.5 } }; }
    if d == 4 { return #{ action: "observe_panorama" }; }
    #{ action: "request_stop", stop: true }
}
"#;

/// The world is static: four views asked for where the latest four were taken (same place,
/// same heading) come back as they are, without turning; after a move, or for a different
/// view set, the agent turns and looks again.
#[test]
fn an_observation_where_nothing_moved_reuses_the_views_without_steps() {
    let dir = crate::common::scenario_run::temp_dir("observation-reuse");
    std::fs::write(dir.join("planner.rhai"), REPEAT_PLANNER).unwrap();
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
    // The lines as written to events.jsonl, read as JSON.
    let events: Vec<serde_json::Value> =
        harnessvln::score::read_events(&out_dir.join("events.jsonl"))
            .unwrap()
            .iter()
            .map(|line| serde_json::to_value(line).unwrap())
            .collect();
    // The planner's decisions in order (ctx.state.decision counts from 0).
    let decisions: Vec<&serde_json::Value> =
        events.iter().filter(|e| e["tool"].is_string()).collect();
    let by_decision = |d: usize| {
        *decisions
            .get(d)
            .unwrap_or_else(|| panic!("no decision {d}"))
    };
    // Decision 0: the loop took four views (12 steps); the planner's observe reuses them.
    let first = by_decision(0);
    assert_eq!(first["tool"], "observe", "{first}");
    let fb = &first["feedback"];
    assert_eq!(fb["steps_used"], 0, "{first}");
    assert_eq!(fb["measurements"]["reused"], true, "{first}");
    assert_eq!(first["step"], 12, "{first}");
    let loop_views = first["observation_ids"].clone();
    assert_eq!(fb["measurements"]["observation_ids"], loop_views, "{first}");
    let cited: Vec<&serde_json::Value> = fb["evidence_ids"]
        .as_array()
        .unwrap()
        .iter()
        .take(4)
        .collect();
    let views: Vec<&serde_json::Value> = loop_views.as_array().unwrap().iter().collect();
    assert_eq!(cited, views, "{first}");
    // Decision 2, after a grounding (no motion): reused again.
    assert_eq!(by_decision(2)["feedback"]["steps_used"], 0);
    // Decision 4, after a move: the loop looks again; a panorama is a different set: 12 steps.
    let pano = by_decision(4);
    assert_eq!(pano["tool"], "observe_panorama", "{pano}");
    assert_eq!(pano["feedback"]["steps_used"], 12, "{pano}");
    assert!(
        pano["feedback"]["measurements"]["reused"].is_null(),
        "{pano}"
    );
}
