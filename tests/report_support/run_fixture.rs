//! Run folders as the `record` module writes them (ARCH.md "Run folder"), built in a
//! temp dir: events.jsonl lines, JPEG frames, run.json, metrics.json.

use std::io::Write;
use std::path::{Path, PathBuf};

use image::{Rgb, RgbImage};
use serde_json::{Value, json};

pub const EVIL_REPLY: &str =
    "{\"tool\":\"navigate_to\"} <script>alert(1)</script><img src=x onerror=\"alert(2)\"> & done";
pub const EVIL_SCENARIO: &str = "scenarios/smoke/</script><script>alert(3)</script>.yaml";

/// A fresh empty directory under the system temp dir, unique per test.
pub fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "harnessvln-{tag}-{}-{}",
        std::process::id(),
        nanos()
    ));
    std::fs::create_dir_all(&d).expect("create temp dir");
    d
}

fn nanos() -> u128 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos())
        .unwrap_or(0)
}

/// A 64x48 frame whose colour encodes the decision, so frames differ per step.
pub fn write_frame(path: &Path, decision: u32) {
    let img = RgbImage::from_fn(64, 48, |u, v| {
        let k = (decision * 40 % 256) as u8;
        if v > 24 {
            Rgb([k, 90, 60])
        } else {
            Rgb([200, k, (u * 3) as u8])
        }
    });
    img.save(path).expect("write JPEG frame");
}

pub fn event(decision: u32, reply: &str) -> Value {
    let ob = format!("ob-{:06}", decision + 1);
    json!({
        "decision": decision, "step": decision * 4, "t_s": 0.1 * f64::from(decision),
        "pose": {"x_m": 1.0 + 0.25 * f64::from(decision), "y_m": 1.0, "yaw_rad": 0.0},
        "observation_ids": [ob], "frame": format!("frames/{ob}.jpg"),
        "subgoal": {"todo_id": "todo-1", "text": "Leave the living room through the door"},
        "todos": [
            {"todo_id": "todo-1", "text": "Leave the living room through the door", "status": "active", "result": null, "evidence_ids": [ob]},
            {"todo_id": "todo-2", "text": "Find the chair", "status": "pending", "result": null, "evidence_ids": []}
        ],
        "graph": {"places": decision + 1, "entities": decision, "edges": 2 * decision, "failure_annotations": 0},
        "retrieval": {"place_ids": ["pl-0001"], "text": "pl-0001: living room, door to the east"},
        "planner": {"kind": "heuristic", "role": "plan", "prompt": format!("Decision {decision}: where next? <b>bold?</b>"),
                    "images": 1, "reply": reply, "latency_ms": 3},
        "proposal": {"tool": "navigate_to", "args": {"target": [2.0, 1.0]}, "evidence_ids": [ob]},
        "validation": {"accepted": true, "reason": "ok", "detail": ""},
        "tool": "navigate_to", "args": {"target": [2.0, 1.0], "note": "</script><script>alert(4)</script>"},
        "feedback": {"status": "ok", "measurements": {"dist_m": 0.25}, "failure": null, "evidence_ids": [ob], "steps_used": 4},
        "stop_checks": null,
        "events": [{"kind": "navigation_progress", "event_id": format!("ev-{:06}", decision + 1), "detail": "moved 0.25 m"}],
        "executor": {"actions": 4 * decision, "replans": 0, "collisions": 0},
        "map": {"explored_cells": 100 * decision, "frontiers": 3},
        "box": null, "goal_distance_m": 6.0 - 0.25 * f64::from(decision), "terminal": false
    })
}

pub struct RunOptions {
    pub decisions: u32,
    pub truncated_tail: bool,
    pub dashboards: bool,
}

/// Write a run folder with `decisions` decisions; the planner reply of decision 1
/// carries a script payload and the scenario path another.
pub fn write_run(dir: &Path, opts: &RunOptions) {
    std::fs::create_dir_all(dir.join("frames")).expect("frames dir");
    let mut log = std::fs::File::create(dir.join("events.jsonl")).expect("events.jsonl");
    for d in 0..opts.decisions {
        let reply = if d == 1 {
            EVIL_REPLY.to_string()
        } else {
            format!("{{\"tool\":\"navigate_to\",\"step\":{d}}}")
        };
        let ev = event(d, &reply);
        writeln!(
            log,
            "{}",
            serde_json::to_string(&ev).expect("serialise event")
        )
        .expect("write event");
        write_frame(&dir.join(format!("frames/ob-{:06}.jpg", d + 1)), d);
    }
    if opts.truncated_tail {
        let partial = serde_json::to_string(&event(opts.decisions, "cut")).expect("serialise");
        write!(log, "{}", &partial[..partial.len() / 2]).expect("write partial");
    }
    if opts.dashboards {
        std::fs::create_dir_all(dir.join("dashboard")).expect("dashboard dir");
        for d in 0..opts.decisions {
            let img = RgbImage::from_pixel(120, 70, Rgb([(d * 50 % 256) as u8, 200, 40]));
            img.save(dir.join(format!("dashboard/step-{d:04}.png")))
                .expect("dashboard png");
        }
    }
    let run = json!({
        "run_id": "20261212-smoke-</title><script>alert(5)</script>", "created_unix": 1797000000,
        "git_rev": "ff699ea", "scenario_path": EVIL_SCENARIO, "scenario_sha256": "00",
        "script_sha256": {"scripts/loop.rhai": "11"}, "planner": {"kind": "heuristic", "model": null},
        "seed": 7, "success_distance_m": 1.0, "max_steps": 500,
        "harness": {"memory": true, "graph": true, "stop_validation": true}
    });
    std::fs::write(dir.join("run.json"), run.to_string()).expect("run.json");
    let metrics = metrics("smoke-1", "objectnav", true, 4 * opts.decisions);
    std::fs::write(dir.join("metrics.json"), metrics.to_string()).expect("metrics.json");
}

pub fn metrics(id: &str, kind: &str, success: bool, steps: u32) -> Value {
    let traj: Vec<Value> = (0..=steps)
        .map(|k| json!([1.0 + 0.05 * f64::from(k), 1.0, 0.0]))
        .collect();
    let end = 1.0 + 0.05 * f64::from(steps);
    json!({
        "episode_id": id, "task_kind": kind, "success": success, "oracle_success": true,
        "spl": if success { 0.8 } else { 0.0 }, "ne": if success { 0.5 } else { 4.0 }, "oracle_ne": 0.5,
        "path_length": 0.05 * f64::from(steps), "steps": steps, "ndtw": 0.7, "sdtw": if success { 0.7 } else { 0.0 },
        "stopped": success, "failure_category": if success { Value::Null } else { json!("never_stopped") },
        "trajectory": traj, "reference_path": [[1.0, 1.0], [end, 1.0]], "goals": [[end + 0.5, 1.0]],
        "shortest_path_length": 0.05 * f64::from(steps), "success_distance": 1.0, "rotation_steps": 0,
        "timing": {"render_s": 1.0, "python_s": 0.2, "planner_s": 0.1, "harness_s": 0.01, "total_s": 1.4}
    })
}
