//! Validation before dispatch: a scripted planner sends one bad proposal per decision and
//! the test checks each rejection's reason code in events.jsonl, then lets the planner
//! finish the episode properly (the rejections were recoverable).

use std::process::Command;

use harnessvln::record::DecisionLine;
use harnessvln::tool_api::Status;
use serde_json::Value;

const SCENARIO: &str = r#"
name: validation-rules
world:
  rooms:
    - {name: room, type: living_room, min: [0, 0], max: [7, 5]}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [4.5, 2.5], color: [0.6, 0.3, 0.1]}
agent:
  start: {at: [1.0, 2.5], yaw: 0}
task: {kind: objectnav, target: chair}
limits: {max_steps: 300}
config:
  executor: {target_snap_m: 0.0}
"#;

/// One proposal per decision, then a small honest policy.
const PLANNER: &str = r#"
fn plan(role, ctx) {
    if role == "init" { return #{ todos: [#{ text: "find a chair", kind: "object" }] }; }
    if role == "verify" {
        let g = ctx.state.grounding;
        if g != () { return #{ analysis: "chair", decision: "STOP", target_view: g.view, bbox_2d: g.bbox_2d }; }
        return #{ analysis: "none", decision: "CONTINUE", target_view: (), bbox_2d: [] };
    }
    let s = ctx.state;
    let g = s.grounding;
    let script = [
        #{ action: "teleport" },
        #{ action: #{ tool: "navigate_to", args: #{ target: [1.0] } } },
        #{ action: #{ tool: "query_depth", args: #{ observation_id: "ob-999999" } } },
        #{ todo_updates: [#{ todo_id: "todo-1", status: "completed", result: "done", evidence_ids: ["ob-424242"] }],
           action: "ground_target" },
        #{ todo_updates: [#{ todo_id: "todo-9", status: "active" }, #{ todo_id: "todo-1", status: "maybe-later" }],
           action: "request_stop", stop: true },
        #{ action: #{ tool: "navigate_to", args: #{ entity_id: "en-0001" } } },
        #{ action: #{ tool: "navigate_to", args: #{ target: [3.0, 2.5], todo_id: "todo-7" } } },
        #{ action: #{ tool: "navigate_to", args: #{ target: [3.0, 2.5], evidence_ids: ["ob-777777"] } } },
        #{ action: #{ tool: "navigate_to", args: #{ target: [40.0, 40.0] } } },
        #{ action: #{ tool: "navigate_to", args: #{ entity_id: "en-9999" } } },
        #{ action: #{ tool: "navigate_to", args: #{ target: [0.02, 2.5] } } },
        "this reply is not a JSON object",
    ];
    let d = s.decision;
    if d < script.len() { return script[d]; }
    if d == script.len() {
        return #{ action: #{ tool: "navigate_to", args: #{ target: g.projected_xy, standoff_m: 0.6 } } };
    }
    if d == script.len() + 1 {
        return #{ action: #{ tool: "query_depth", args: #{ observation_id: "ob-000001" } } };
    }
    if g != () && g.fresh && g.depth_m != () && g.depth_m <= 0.9 {
        return #{ todo_updates: [#{ todo_id: "todo-1", status: "completed", result: "chair in view",
                                    evidence_ids: [g.observation_id] }],
                  action: "request_stop", stop: true };
    }
    if g != () && g.fresh && g.projected_xy != () && s.last_feedback.tool == "ground_target" {
        return #{ action: #{ tool: "navigate_to", args: #{ target: g.projected_xy, standoff_m: 0.6 } } };
    }
    #{ action: "ground_target" }
}
"#;

fn reason_of(line: &DecisionLine) -> Option<String> {
    line.validation.as_ref().map(|v| v.reason.clone())
}

fn update_reasons(line: &DecisionLine) -> Vec<String> {
    line.events
        .iter()
        .filter(|e| e.kind == "update_rejected")
        .filter_map(|e| e.reason.clone())
        .collect()
}

#[test]
fn each_bad_proposal_is_rejected_with_its_reason_and_the_episode_recovers() {
    let root = crate::common::scenario_run::root();
    let dir = crate::common::scenario_run::temp_dir("validation");
    let planner = dir.join("planner.rhai");
    std::fs::write(&planner, PLANNER).unwrap();
    let scenario = dir.join("validation.yaml");
    std::fs::write(
        &scenario,
        SCENARIO.replace(
            "limits:",
            &format!("planner: {{script: {}}}\nlimits:", planner.display()),
        ),
    )
    .unwrap();
    let out_dir = dir.join("run");
    let out = Command::new(env!("CARGO_BIN_EXE_harnessvln"))
        .arg("run")
        .arg(&scenario)
        .arg("--out")
        .arg(&out_dir)
        .arg("--quiet")
        .current_dir(&root)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let events = harnessvln::score::read_events(&out_dir.join("events.jsonl")).unwrap();
    let expect = [
        (0, "unknown_action"),
        (1, "invalid_arguments"),
        (2, "unknown_observation"),
        (5, "failure_history"),
        (6, "subgoal_mismatch"),
        (7, "unknown_evidence"),
        (8, "target_unknown_space"),
        (9, "unknown_entity"),
        (10, "target_in_obstacle"),
        (11, "malformed_proposal"),
        (13, "stale_observation"),
    ];
    for (i, code) in expect {
        let line = &events[i];
        assert_eq!(
            reason_of(line).as_deref(),
            Some(code),
            "decision {}: {line}",
            i + 1
        );
        assert_eq!(
            line.feedback.as_ref().map(|f| f.status),
            Some(Status::Rejected),
            "decision {}: {line}",
            i + 1
        );
        // The rejection reached reflection memory, so the planner sees it next time.
        assert!(
            line.events.iter().any(|e| e.kind == "proposal_rejected"),
            "{line}"
        );
    }
    assert_eq!(
        update_reasons(&events[3]),
        ["unknown_evidence"],
        "{}",
        events[3]
    );
    assert_eq!(
        update_reasons(&events[4]),
        ["unknown_todo", "unknown_status"],
        "{}",
        events[4]
    );
    // The far stop (depth 3.25 m > 2.5 m) was refused and annotated the entity.
    assert_eq!(
        events[4].failure_type(),
        Some("stop_geometric_failed"),
        "{}",
        events[4]
    );
    let metrics: Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("metrics.json")).unwrap())
            .unwrap();
    assert_eq!(metrics["success"], 1, "{metrics}");
}
