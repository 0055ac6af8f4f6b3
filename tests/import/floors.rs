//! Episodes across floors: the two-storey fixture's house exported as a scene mesh
//! (`python_tools/house_mesh.py`), a hand-written R2R-CE file whose goal is upstairs, and a
//! start inside the refrigerator. The goal upstairs is imported as `task.goal_z` (no episode
//! is flagged as unable to succeed), the import counts the start that is not on a walkable
//! floor, with its reason, and the imported route up the stairs runs to success.

use std::process::Command;

use serde_json::json;

use harnessvln::scenario;

use crate::fixtures::*;

const TWO_STOREY_ID: &str = "hm3d/val/00002-TwoStorey/TwoStorey.basis.glb";

/// The house of tests/fixtures/two-storey-objectnav.yaml (storeys at 0 and 2.8, a stair up
/// the hall) as `scenes/<TWO_STOREY_ID>`, y up, its ground floor at height 0 in the file.
fn export_two_storey(scenes: &std::path::Path) -> std::path::PathBuf {
    let root = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let path = scenes.join(TWO_STOREY_ID);
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let out = Command::new(root.join(".venv/bin/python"))
        .arg(root.join("python_tools/house_mesh.py"))
        .arg(root.join("tests/fixtures/two-storey-objectnav.yaml"))
        .arg(&path)
        .output()
        .expect("run house_mesh.py (make demo creates the venv)");
    assert!(
        out.status.success(),
        "house_mesh.py: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    path
}

fn episode(id: i64, start: (f64, f64), goal: [f64; 3], text: &str) -> serde_json::Value {
    json!({
        "episode_id": id, "trajectory_id": 100 + id, "scene_id": TWO_STOREY_ID,
        "start_position": hab_at(start.0, start.1, 0.0), "start_rotation": FACE_X,
        "info": {"geodesic_distance": 9.0},
        "goals": [{"position": hab_at(goal[0], goal[1], goal[2]), "radius": 3.0}],
        "instruction": {"instruction_text": text, "instruction_tokens": [1, 2]},
        "reference_path": [hab_at(start.0, start.1, 0.0), hab_at(4.4, 0.65, 2.8), hab_at(goal[0], goal[1], goal[2])]
    })
}

#[test]
fn a_goal_upstairs_is_imported_with_its_floor_and_a_start_in_furniture_is_counted() {
    let d = tempdir("floors");
    let scenes = d.join("scenes");
    export_two_storey(&scenes);
    let file = d.join("data/R2R_VLNCE_v1-3_preprocessed/val_unseen/val_unseen.json.gz");
    write_gz(
        &file,
        &json!({
            "episodes": [
                episode(1, (1.0, 3.0), [7.0, 2.0, 2.8], "Climb the stairs along the wall and stop in the bedroom."),
                episode(2, (9.5, 3.5), [3.0, 3.0, 0.0], "Walk to the middle of the hall."),
            ],
            "instruction_vocab": {"word_list": ["<PAD>", "stairs", "bedroom"]}
        }),
    );
    let out = d.join("suite");
    let o = harnessvln(&[
        "import",
        "vlnce",
        "--episodes",
        p(&file),
        "--scenes",
        p(&scenes),
        "--out",
        p(&out),
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(!stdout.contains("cannot succeed"), "{stdout}");
    assert!(
        stdout.contains("note: 2 episode(s) cross floors (their goal, a route point"),
        "{stdout}"
    );
    assert!(
        stdout.contains(
            "walkability: 1 of 2 checked start(s) not on a walkable floor (1 no walkable floor under the start)"
        ),
        "{stdout}"
    );
    assert!(
        stdout.contains("  r2r-2: no floor under [9.50, 3.50]"),
        "{stdout}"
    );

    let up = scenario::load(out.join("r2r-1.yaml")).unwrap();
    assert_eq!(up.task.goal, Some([7.0, 2.0]));
    assert_eq!(up.task.goal_z, Some(2.8));
    assert_eq!(up.world.mesh.as_ref().unwrap().floor, 0.0);
    let same = scenario::load(out.join("r2r-2.yaml")).unwrap();
    assert_eq!(
        same.task.goal_z, None,
        "a goal on the start's floor has no height"
    );
    let suite = std::fs::read_to_string(out.join("suite.yaml")).unwrap();
    assert!(!suite.contains("multi_floor"), "{suite}");
    assert_eq!(suite.matches("cross_floor: true").count(), 2, "{suite}");

    // The imported route runs on the exported mesh: the mesh world finds its two floors,
    // the map climbs the stairs, and the agent stops in the bedroom upstairs.
    let run = d.join("run-up");
    let o = harnessvln(&["run", p(&out.join("r2r-1.yaml")), "--out", p(&run)]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("metrics.json")).unwrap()).unwrap();
    assert_eq!(metrics["success"], 1, "{metrics}");
    // Scored over the scan's floors: the shortest path goes round by the stairs (9.6 m),
    // not the 6.1 m straight line the flat map measured.
    let shortest = metrics["protocols"]["vlnce"]["shortest_path_length"]
        .as_f64()
        .unwrap();
    assert!((8.0..12.0).contains(&shortest), "{metrics}");
    let config = std::fs::read_to_string(run.join("config.json")).unwrap();
    let config: serde_json::Value = serde_json::from_str(&config).unwrap();
    assert_eq!(
        config["map"]["climb_steps"], true,
        "a scan with two floors climbs"
    );
    let events = std::fs::read_to_string(run.join("events.jsonl")).unwrap();
    assert!(
        events.contains("\"floor_changed\"") && events.contains("to floor 1 (z 2.80 m)"),
        "{events}"
    );
}

#[test]
fn a_scene_that_cannot_be_read_is_named_as_not_checked() {
    let d = tempdir("floors-unread");
    let [r2r, ..] = write_all(&d);
    touch_scene(&d.join("scenes"), SCENE_ID);
    let out = d.join("suite");
    let o = harnessvln(&[
        "import",
        "vlnce",
        "--episodes",
        p(&r2r),
        "--scenes",
        p(&d.join("scenes")),
        "--out",
        p(&out),
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{stdout}");
    assert!(
        stdout.contains("note: walkability was not checked for 2 episode(s): scene ")
            && stdout.contains("House.basis.glb could not be read"),
        "{stdout}"
    );
}
