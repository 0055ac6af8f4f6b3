//! No function reachable from a Rhai script returns ground truth. The scenario carries
//! sentinel coordinates for the goal and the target object; a probing loop calls every
//! function of the script API each decision and logs what it returned; none of the
//! sentinels may appear in what the scripts saw. Below that, the Python world object the
//! harness holds keeps no ground truth, and only the oracle and the runner name the
//! ground-truth handle.

use std::collections::BTreeSet;
use std::process::Command;

const SENTINELS: &[&str] = &["3.14159", "2.71828", "6.54321", "1.23987"];

const PROBE_LOOP: &str = r#"
fn probe(h) {
    let seen = [];
    seen.push(h.observation_stale());
    seen.push(h.active_subgoal());
    seen.push(h.retrieve("find the chair"));
    seen.push(h.task());
    seen.push(h.pose());
    seen.push(h.steps());
    seen.push(h.max_steps());
    seen.push(h.budget_left());
    seen.push(h.todos());
    seen.push(h.offered_actions());
    seen.push(h.frontiers());
    seen.push(h.last_grounding());
    seen.push(h.last_feedback());
    seen.push(h.recent_feedback());
    seen.push(h.target_hypothesis());
    seen.push(h.latest_views());
    seen.push(h.decision());
    seen.push(h.places());
    seen.push(h.entities());
    seen.push(h.failures());
    seen.push(h.tools());
    seen.push(h.terminal());
    seen.push(h.budget_auto_stop());
    seen.push(h.todo_rejections());
    seen.push(h.not_targets());
    seen.push(h.backtracked_places());
    seen.push(h.vanished_targets());
    seen.push(h.bbox_scale("ground"));
    seen.push(h.lean_json(#{ dist_m: 0.28499205142822426 }));
    seen.push(h.prompt("plan", h.retrieve("chair")));
    seen.push(h.prompt("verify", #{}));
    seen.push(h.prompt("init", #{}));
    seen.push(h.prompt("ground", #{}));
    seen.push(h.prompt("recover", #{}));
    seen.push(h.state());
    seen.push(h.state(h.retrieve("chair")));
    seen.push(h.map_image());
    seen.push(h.map_image_mode());
    seen.push(h.recalled_views());
    h.log(#{ seen: seen }.to_json());
}

fn init(h) {
    let context = h.prompt("init", #{});
    let reply = h.plan("init", context);
    h.log(reply.to_json());
    h.log("" + h.init_todos(reply));
    h.log(h.add_todo("probe item", "object"));
}

fn decide(h) {
    if h.observation_stale() {
        h.log(h.invoke("observe", #{ views: "four" }).to_json());
    }
    h.record_event();
    h.log("" + h.consolidate_graph());
    probe(h);
    let goal = h.active_subgoal();
    let memory = h.retrieve(goal);
    let context = h.prompt("plan", memory);
    let proposal = h.plan("plan", context);
    h.log(proposal.to_json());
    h.update_progress(proposal);
    let checked = h.validate(proposal);
    h.log(checked.accepted + " " + checked.reason + " " + checked.detail + " " + checked.tool);
    let feedback = h.dispatch(checked);
    h.log(feedback.to_json());
    h.update(feedback);
}
"#;

const SCENARIO: &str = r#"
name: no-ground-truth-probe
world:
  rooms:
    - {name: room, type: living_room, min: [0, 0], max: [7, 5]}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [3.14159, 2.71828], color: [0.6, 0.3, 0.1]}
    - {category: plant, shape: cylinder, radius: 0.2, height: 0.8, at: [6.54321, 1.23987], color: [0.1, 0.6, 0.2]}
agent:
  start: {at: [1.0, 1.0], yaw: 30}
task: {kind: objectnav, target: chair}
limits: {max_steps: 60}
"#;

#[test]
fn nothing_a_script_can_call_returns_ground_truth() {
    let root = crate::common::scenario_run::root();
    let dir = crate::common::scenario_run::temp_dir("no-gt");
    let scripts = dir.join("scripts");
    crate::common::scenario_run::copy_dir(&root.join("scripts"), &scripts);
    std::fs::write(scripts.join("loop.rhai"), PROBE_LOOP).unwrap();
    let scenario = dir.join("probe.yaml");
    std::fs::write(&scenario, SCENARIO).unwrap();
    let out_dir = dir.join("run");
    let out = Command::new(env!("CARGO_BIN_EXE_harnessvln"))
        .args(["run"])
        .arg(&scenario)
        .arg("--out")
        .arg(&out_dir)
        .arg("--scripts")
        .arg(&scripts)
        .arg("--quiet")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let events = std::fs::read_to_string(out_dir.join("events.jsonl")).unwrap();
    let probes = events.matches("script_log").count();
    assert!(probes > 10, "the probe loop ran only {probes} logs");
    for s in SENTINELS {
        assert!(
            !events.contains(s),
            "ground-truth sentinel {s} reached a script:\n{}",
            &events[..events.len().min(2000)]
        );
    }
    // The sentinels are real ground truth: the evaluator does see them.
    let scenario_copy = std::fs::read_to_string(out_dir.join("scenario.yaml")).unwrap();
    assert!(scenario_copy.contains("3.14159"));
}

#[test]
fn the_probe_covers_every_registered_harness_function() {
    let mut engine = harnessvln::script::new_engine(&Default::default());
    harnessvln::episode::register_api(&mut engine);
    let registered: BTreeSet<String> = engine
        .gen_fn_signatures(false)
        .into_iter()
        .filter(|sig| sig.contains("Harness"))
        .filter_map(|sig| {
            sig.split('(')
                .next()
                .map(|n| n.trim_start_matches("fn ").trim().to_string())
        })
        .collect();
    let listed: BTreeSet<String> = harnessvln::episode::API_FUNCTIONS
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(
        registered, listed,
        "script API changed: update API_FUNCTIONS and the probe loop"
    );
    for f in &listed {
        assert!(
            PROBE_LOOP.contains(&format!("h.{f}(")),
            "the probe loop does not call h.{f}()"
        );
    }
}

/// The Python object behind the harness's `PyWorld` has no ground-truth accessor and keeps
/// nothing that lists objects with positions; the separate ground-truth object does.
#[test]
fn the_sensor_world_object_has_no_ground_truth() {
    use pyo3::prelude::*;

    let dir = crate::common::scenario_run::temp_dir("no-gt-python");
    let path = dir.join("probe.yaml");
    std::fs::write(&path, SCENARIO).unwrap();
    let scenario = harnessvln::scenario::load(&path).unwrap();
    let args = serde_json::json!([scenario.world_json().unwrap(), scenario.start_json(), {}]);
    harnessvln::python::ensure_initialized().unwrap();
    Python::attach(|py| {
        let json = py.import("json").unwrap();
        let args = json.call_method1("loads", (args.to_string(),)).unwrap();
        let pair = py
            .import("world")
            .unwrap()
            .getattr("open_world")
            .unwrap()
            .call1((
                args.get_item(0).unwrap(),
                args.get_item(1).unwrap(),
                args.get_item(2).unwrap(),
            ))
            .unwrap();
        let world = pair.get_item(0).unwrap();
        let truth = pair.get_item(1).unwrap();
        let names: Vec<String> = world.dir().unwrap().extract().unwrap();
        let reachable: Vec<&String> = names
            .iter()
            .filter(|n| n.starts_with("gt_") || n.contains("truth") || *n == "layout")
            .collect();
        assert!(reachable.is_empty(), "sensor world exposes {reachable:?}");
        // What the world keeps, rendered as text, names no object position.
        let kept: String = world
            .getattr("__dict__")
            .unwrap()
            .call_method0("items")
            .unwrap()
            .try_iter()
            .unwrap()
            .map(|kv| {
                let kv = kv.unwrap();
                let name: String = kv.get_item(0).unwrap().extract().unwrap();
                let value = kv.get_item(1).unwrap();
                let text = json
                    .call_method1("dumps", (value,))
                    .map(|t| t.extract::<String>().unwrap())
                    .unwrap_or_else(|_| format!("<{name}: not plain data>"));
                format!("{name}={text}\n")
            })
            .collect();
        for s in SENTINELS {
            assert!(!kept.contains(s), "sensor world keeps {s}:\n{kept}");
        }
        let objects = json
            .call_method1("dumps", (truth.call_method0("gt_objects").unwrap(),))
            .unwrap()
            .extract::<String>()
            .unwrap();
        assert!(
            SENTINELS.iter().all(|s| objects.contains(s)),
            "the ground-truth object must hold the sentinels: {objects}"
        );
        world.call_method0("close").unwrap();
    });
}

/// Only the Python bridge, the oracle and the episode start-up (which hands it from one to
/// the other) may name the ground-truth handle; the harness, tools, validation and the script API
/// never see the type, so they cannot be given one.
#[test]
fn only_the_oracle_and_the_runner_name_the_ground_truth_handle() {
    let engine = crate::common::scenario_run::root().join("engine");
    let allowed = [
        "python/mod.rs",
        "python/ground_truth.rs",
        "python/world.rs",
        "score/oracle.rs",
        // The oracle's own parts: goal fields and protocol scorers read its occupancy.
        "score/goal_field.rs",
        "score/protocol.rs",
        // Episode start-up opens the world and hands its truth to the oracle.
        "episode/startup.rs",
    ];
    let mut named = Vec::new();
    let mut stack = vec![engine.clone()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let text = std::fs::read_to_string(&path).unwrap();
                let rel = path
                    .strip_prefix(&engine)
                    .unwrap()
                    .to_string_lossy()
                    .to_string();
                let mentions = ["PyGroundTruth", "gt_objects", "gt_occupancy", "GtOccupancy"]
                    .iter()
                    .any(|n| text.contains(n));
                if mentions {
                    named.push(rel);
                }
            }
        }
    }
    named.sort();
    let stray: Vec<&String> = named
        .iter()
        .filter(|n| !allowed.contains(&n.as_str()))
        .collect();
    assert!(
        stray.is_empty(),
        "ground truth named outside the oracle: {stray:?}"
    );
    assert!(named.iter().any(|n| n == "score/oracle.rs"), "{named:?}");
}
