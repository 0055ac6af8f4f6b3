//! Step-budget rescoring of a hand-made recorded run: truncation keeps the first N steps,
//! success needs a STOP within N, and the rotation share is pooled over recorded steps.

use std::path::{Path, PathBuf};

use harnessvln::eval::rescore;
use serde_json::json;

fn tempdir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("harnessvln-rescore-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Walks +x one metre per step for 10 steps from the origin and stops at (10, 0); the goal is
/// at (10, 0), so the full run succeeds. 4 of its 10 steps were rotations.
fn write_episode(root: &Path, id: &str) {
    let dir = root.join("episodes").join(id);
    std::fs::create_dir_all(&dir).unwrap();
    let trajectory: Vec<[f64; 3]> = (0..=10).map(|i| [i as f64, 0.0, 0.0]).collect();
    let m = json!({
        "episode_id": id, "task_kind": "instruction", "success": true, "oracle_success": true, "spl": 1.0,
        "ne": 0.0, "oracle_ne": 0.0, "path_length": 10.0, "steps": 10, "ndtw": 1.0, "sdtw": 1.0, "stopped": true,
        "trajectory": trajectory, "reference_path": [[0.0, 0.0], [5.0, 0.0], [10.0, 0.0]], "goals": [[10.0, 0.0]],
        "shortest_path_length": 10.0, "success_distance": 3.0, "rotation_steps": 4,
    });
    std::fs::write(dir.join("metrics.json"), m.to_string()).unwrap();
}

#[test]
fn truncation_cuts_the_trajectory_and_needs_a_stop_within_the_cap() {
    let run = tempdir("cut");
    write_episode(&run, "ep-a");
    let full = rescore(&run, 20).unwrap();
    assert_eq!(full.truncated, full.full);
    assert_eq!(full.truncated.mean.success, 1.0);
    assert_eq!(full.episodes_cut, 0);

    let cut = rescore(&run, 6).unwrap();
    let e = &cut.episodes[0];
    // After 6 steps the agent is at (6, 0): 4 m from the goal, never stopped.
    assert!(!e.success);
    assert!((e.ne - 4.0).abs() < 1e-12);
    assert!((e.path_length - 6.0).abs() < 1e-12);
    assert_eq!(e.steps, 6);
    // Oracle: nearest point (6, 0) is 4 m away, outside 3 m.
    assert!(!e.oracle_success);
    assert_eq!(cut.episodes_cut, 1);
    // At 7 steps it is exactly 3 m away: success and oracle need a strict `<`.
    assert!(!rescore(&run, 7).unwrap().episodes[0].oracle_success);
    // At 8 steps it is within 3 m (oracle) but has still not stopped.
    let eight = rescore(&run, 8).unwrap();
    assert!(eight.episodes[0].oracle_success && !eight.episodes[0].success);
    assert!((cut.rotation_share_pct - 40.0).abs() < 1e-12);
    assert!(run.join("rescore-6.json").is_file());
}

#[test]
fn a_folder_without_episodes_is_an_error() {
    let run = tempdir("empty");
    std::fs::create_dir_all(run.join("episodes")).unwrap();
    assert!(rescore(&run, 10).is_err());
}
