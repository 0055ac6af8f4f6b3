//! Summary and tables from hand-made metrics.json files, checked against values computed by
//! hand; the same inputs must give byte-identical tables.

use std::path::Path;

use harnessvln::eval::Provenance;
use harnessvln::eval::record::{EpisodeMeta, EpisodeRecord, from_run_folder};
use harnessvln::eval::summary::EvalSummary;
use harnessvln::eval::tables;
use serde_json::json;

fn episode(
    root: &Path,
    id: &str,
    family: &str,
    kind: &str,
    metrics: serde_json::Value,
) -> EpisodeRecord {
    let dir = root.join(id);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("metrics.json"), metrics.to_string()).unwrap();
    let meta = EpisodeMeta {
        id,
        family,
        task_kind: kind,
        scenario: "s.yaml",
        sha256: "00",
    };
    from_run_folder(&dir, &meta, Some(500.0)).unwrap()
}

fn records(root: &Path) -> Vec<EpisodeRecord> {
    vec![
        episode(
            root,
            "o1",
            "objectnav",
            "objectnav",
            json!({"episode_id": "o1", "success": true, "oracle_success": true,
            "spl": 0.5, "ne": 0.4, "oracle_ne": 0.3, "path_length": 8.0, "steps": 120, "ndtw": null, "sdtw": null,
            "stopped": true, "rotation_steps": 60,
            "timing": {"render_s": 2.0, "python_s": 1.0, "planner_s": 0.5, "harness_s": 0.5, "total_s": 4.0}}),
        ),
        episode(
            root,
            "o2",
            "objectnav",
            "objectnav",
            json!({"episode_id": "o2", "success": 0, "oracle_success": 1,
            "spl": 0.0, "ne": 2.0, "oracle_ne": 0.8, "path_length": 9.0, "steps": 80, "stopped": true, "rotation_steps": 20,
            "timing": {"render_s": 1.0, "python_s": 1.0, "planner_s": 1.0, "harness_s": 1.0, "total_s": 4.0}}),
        ),
        episode(
            root,
            "r1",
            "r2r",
            "instruction",
            json!({"episode_id": "r1", "success": true, "oracle_success": true,
            "spl": 0.8, "ne": 1.5, "oracle_ne": 1.0, "path_length": 10.0, "steps": 100, "ndtw": 0.6, "sdtw": 0.6,
            "stopped": true, "rotation_steps": 20}),
        ),
        episode(
            root,
            "r2",
            "r2r",
            "instruction",
            json!({"episode_id": "r2", "success": false, "oracle_success": false,
            "spl": 0.0, "ne": 6.1, "oracle_ne": 4.0, "path_length": 3.0, "steps": 200, "ndtw": 0.2, "sdtw": 0.0,
            "stopped": false, "failure_category": "stuck", "rotation_steps": 100}),
        ),
    ]
}

#[test]
fn tables_match_hand_computed_values() {
    let tmp = tempdir("tables");
    let recs = records(&tmp);
    let summary = EvalSummary::build(&recs, Provenance::default());
    let md = tables::markdown(&summary);
    // objectnav: SR 1/2, SPL (0.5+0)/2, OSR 2/2, NE (0.4+2)/2, no nDTW, Gap 100-50.
    assert!(
        md.contains("| objectnav | 2 | 50.0 | 25.0 | 100.0 | 1.20 | - | - | 50.0 |"),
        "{md}"
    );
    // r2r: SR 1/2, SPL 0.4, OSR 1/2, NE (1.5+6.1)/2, nDTW 0.4, SDTW 0.3, Gap 0.
    assert!(
        md.contains("| r2r | 2 | 50.0 | 40.0 | 50.0 | 3.80 | 40.0 | 30.0 | 0.0 |"),
        "{md}"
    );
    // all: NE 10.0/4; nDTW/SDTW over the two episodes that define them (NaN-safe).
    assert!(
        md.contains("| all | 4 | 50.0 | 32.5 | 75.0 | 2.50 | 40.0 | 30.0 | 25.0 |"),
        "{md}"
    );
    // The 95 % intervals, row for row: Wilson for SR and OSR (1/2 is [9.5, 90.5], 2/2
    // [34.2, 100.0], scipy's binomtest); with two episodes a quarter of the bootstrap
    // resamples repeat each one, so SPL, NE, nDTW and SDTW span the two values exactly.
    assert!(
        md.contains(
            "| objectnav | 2 | [9.5, 90.5] | [0.0, 50.0] | [34.2, 100.0] | [0.40, 2.00] | - | - |"
        ),
        "{md}"
    );
    assert!(
        md.contains("| r2r | 2 | [9.5, 90.5] | [0.0, 80.0] | [9.5, 90.5] | [1.50, 6.10] | [20.0, 60.0] | [0.0, 60.0] |"),
        "{md}"
    );
    // all: SR 2/4 and OSR 3/4 by Wilson; SPL's lower end is 0 (a 1/16 chance of four zeros).
    let all = md
        .lines()
        .filter(|l| l.starts_with("| all | 4 |"))
        .nth(1)
        .unwrap_or_else(|| panic!("{md}"));
    assert!(
        all.starts_with("| all | 4 | [15.0, 85.0] | [0.0, "),
        "{all}"
    );
    assert!(all.contains("| [30.1, 95.4] |"), "{all}");
    let ci = &summary.ci95;
    assert!(ci.spl.contains(0.325) && ci.ne.contains(2.5) && ci.ndtw.contains(0.4));
    assert!(md.contains("seed 26."), "{md}");
    // o2 stopped away from the goal (derived), r2 is the run's own category.
    assert_eq!(summary.failures.get("success"), Some(&2));
    assert_eq!(summary.failures.get("stopped_early"), Some(&1));
    assert_eq!(summary.failures.get("stuck"), Some(&1));
    assert!(
        md.contains("| objectnav | 1 | 0 | 1 | 0 | 0 | 0 | 0 | 0 |"),
        "{md}"
    );
    // Rotations pooled: 200 of 500 steps.
    assert_eq!(summary.rotation.rotation_steps, 200.0);
    assert!((summary.rotation.share_pct - 40.0).abs() < 1e-9);
    // Timing over the two episodes that report it: harness 1.5 of 8 s.
    assert_eq!(summary.timing.episodes, 2);
    assert!((summary.timing.harness_pct - 18.75).abs() < 1e-9);
    let csv = tables::csv(&summary);
    assert!(
        csv.starts_with("family,episodes,sr,spl,osr,ne_m,ndtw,sdtw,gap,success,never_stopped"),
        "{csv}"
    );
    assert!(
        csv.contains(
            "\nobjectnav,2,50.0,25.0,100.0,1.20,,,50.0,1,0,1,0,0,0,0,0,9.5,90.5,0.0,50.0,34.2,100.0,0.40,2.00,,,,\n"
        ),
        "{csv}"
    );
    // Same inputs, same bytes.
    let again = EvalSummary::build(&records(&tempdir("tables-again")), Provenance::default());
    assert_eq!(tables::markdown(&again), md);
    assert_eq!(tables::csv(&again), csv);
    // summary.json keys of `harnessvln metrics` plus the eval sections; NaN is null.
    let v = serde_json::to_value(&summary).unwrap();
    for key in [
        "num_episodes",
        "mean",
        "episodes",
        "families",
        "failures",
        "rotation",
        "timing",
        "provenance",
        "ci95",
        "ci95_method",
    ] {
        assert!(v.get(key).is_some(), "summary lacks {key}");
    }
    assert!(v["families"]["objectnav"]["mean"]["ndtw"].is_null());
    assert!(v["families"]["objectnav"]["ci95"]["ndtw"]["lo"].is_null());
    assert_eq!(v["families"]["r2r"]["ci95"]["ndtw"]["hi"], 0.6);
}

#[test]
fn empty_and_all_nan_aggregate_without_panicking() {
    let summary = EvalSummary::build(&[], Provenance::default());
    let md = tables::markdown(&summary);
    assert!(
        md.contains("| all | 0 | - | - | - | - | - | - | - |"),
        "{md}"
    );
    assert!(summary.rotation.share_pct.is_nan());
    assert!(md.contains("| all | 0 | - | - | - | - | - | - |\n"), "{md}");
}

fn tempdir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("harnessvln-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}
