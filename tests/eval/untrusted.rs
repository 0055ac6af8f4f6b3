//! Eval folders are untrusted input: `merge` links nothing a symlink points to, `compare`
//! never calls decisions "same" it could not read, out-of-range values are refused naming
//! the line, and `rescore` says which episodes it left out.

use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};

use harnessvln::eval::{Completeness, EvalError, compare, merge, rescore};
use serde_json::{Value, json};

fn tempdir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("harnessvln-untrusted-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn metrics(id: &str, success: Value) -> Value {
    let trajectory: Vec<[f64; 3]> = (0..=4).map(|i| [i as f64, 0.0, 0.0]).collect();
    json!({
        "episode_id": id, "task_kind": "objectnav", "success": success, "oracle_success": true, "spl": 1.0,
        "ne": 0.0, "oracle_ne": 0.0, "path_length": 4.0, "steps": 4, "ndtw": 1.0, "sdtw": 1.0, "stopped": true,
        "trajectory": trajectory, "reference_path": [[0.0, 0.0], [4.0, 0.0]], "goals": [[4.0, 0.0]],
        "shortest_path_length": 4.0, "success_distance": 1.0, "rotation_steps": 0,
    })
}

fn record(id: &str, success: Value) -> Value {
    let mut m = metrics(id, success);
    m.as_object_mut().unwrap().remove("trajectory");
    json!({"episode_id": id, "family": "objectnav", "task_kind": "objectnav", "scenario": "s.yaml",
        "scenario_sha256": "00", "failure_category": "success", "metrics": m})
}

const EVENT: &str = r#"{"decision":0,"step":0,"t_s":0.0,"pose":{"x_m":0.0,"y_m":0.0,"yaw_rad":0.0},"tool":"navigate_to","args":{"target":[4.0,0.0]},"terminal":false}"#;

/// An eval folder with one episode `id`: a results.jsonl line and (if `folder`) its
/// episode folder with metrics.json and (if `events`) events.jsonl.
fn eval_folder(root: &Path, id: &str, folder: bool, events: bool) {
    std::fs::create_dir_all(root.join("episodes")).unwrap();
    std::fs::write(
        root.join("results.jsonl"),
        format!("{}\n", record(id, json!(true))),
    )
    .unwrap();
    if folder {
        let ep = root.join("episodes").join(id);
        std::fs::create_dir_all(&ep).unwrap();
        std::fs::write(
            ep.join("metrics.json"),
            metrics(id, json!(true)).to_string(),
        )
        .unwrap();
        if events {
            std::fs::write(ep.join("events.jsonl"), format!("{EVENT}\n")).unwrap();
        }
    }
}

#[test]
fn merge_refuses_a_symlinked_episode_folder_and_links_nothing_outside() {
    let d = tempdir("merge-link");
    let shard = d.join("shard");
    eval_folder(&shard, "ep-1", false, false);
    let outside = d.join("outside");
    std::fs::create_dir_all(&outside).unwrap();
    std::fs::write(outside.join("secret.txt"), "secret").unwrap();
    std::os::unix::fs::symlink(&outside, shard.join("episodes/ep-1")).unwrap();
    let out = d.join("merged");
    let e = merge(&[shard], &out, Completeness::AllowPartial).unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("symlink") && msg.contains("ep-1"), "{msg}");
    assert!(!out.join("episodes/ep-1").exists(), "nothing merged");
    // No hard link was made to the file outside the shard.
    assert_eq!(
        std::fs::metadata(outside.join("secret.txt"))
            .unwrap()
            .nlink(),
        1
    );
}

#[test]
fn merge_refuses_a_symlinked_file_inside_an_episode_folder() {
    let d = tempdir("merge-file-link");
    let shard = d.join("shard");
    eval_folder(&shard, "ep-1", true, false);
    std::os::unix::fs::symlink("/etc/passwd", shard.join("episodes/ep-1/events.jsonl")).unwrap();
    let e = merge(&[shard], &d.join("merged"), Completeness::AllowPartial).unwrap_err();
    assert!(e.to_string().contains("events.jsonl"), "{e}");
}

#[test]
fn compare_does_not_call_decisions_same_when_b_has_no_event_log() {
    let d = tempdir("compare-no-log");
    let (a, b) = (d.join("a"), d.join("b"));
    eval_folder(&a, "ep-1", true, true);
    eval_folder(&b, "ep-1", true, false);
    let c = compare(&a, &b).unwrap();
    let text = c.text();
    assert!(!text.contains("same decisions"), "{text}");
    assert!(
        text.contains("decisions not compared: B has no events.jsonl"),
        "{text}"
    );

    // The whole episode folder missing on B's side.
    std::fs::remove_dir_all(b.join("episodes/ep-1")).unwrap();
    let text = compare(&a, &b).unwrap().text();
    assert!(
        text.contains("decisions not compared: B's episode folder is missing"),
        "{text}"
    );
}

#[test]
fn a_success_of_5_in_results_jsonl_is_refused_naming_the_line() {
    let d = tempdir("compare-range");
    let (a, b) = (d.join("a"), d.join("b"));
    eval_folder(&a, "ep-1", true, true);
    eval_folder(&b, "ep-1", true, true);
    std::fs::write(
        b.join("results.jsonl"),
        format!("{}\n", record("ep-1", json!(5))),
    )
    .unwrap();
    let e = compare(&a, &b).unwrap_err();
    assert!(matches!(e, EvalError::RunFolder { .. }), "{e}");
    let msg = e.to_string();
    assert!(
        msg.contains("success is 5") && msg.contains("results.jsonl:1"),
        "{msg}"
    );
}

#[test]
fn rescore_names_the_episodes_it_left_out() {
    let d = tempdir("rescore-left-out");
    eval_folder(&d, "ep-1", true, false);
    std::fs::create_dir_all(d.join("episodes/ep-unfinished")).unwrap();
    let report = rescore(&d, 10).unwrap();
    assert_eq!(report.episodes.len(), 1);
    assert_eq!(report.skipped.len(), 1);
    assert_eq!(report.skipped[0].folder, "ep-unfinished");
    let notes = report.notes.join("\n");
    assert!(
        notes.contains("1 episode folder(s) left out") && notes.contains("ep-unfinished"),
        "{notes}"
    );
}
