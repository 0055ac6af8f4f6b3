//! Import inputs as found in the hardening issue: a re-import that fails at scenario
//! validation, a sample far larger than the file, negative lengths, and the 2020 ObjectNav
//! layout (goals inline in each episode).

use serde_json::{Value, json};

use crate::fixtures::*;

fn import(
    kind: &str,
    file: &std::path::Path,
    d: &std::path::Path,
    extra: &[&str],
) -> std::process::Output {
    let scenes = d.join("scenes");
    let out = d.join("suite");
    let mut args = vec!["import", kind, "--episodes", p(file), "--scenes"];
    args.extend([p(&scenes), "--out", p(&out)]);
    args.extend(extra);
    harnessvln(&args)
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

/// Every file of the folder with its bytes, sorted.
fn snapshot(dir: &std::path::Path) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap_or_default(),
            )
        })
        .collect();
    files.sort();
    files
}

#[test]
fn a_reimport_failing_scenario_validation_keeps_the_earlier_suite_and_names_real_files() {
    let d = tempdir("reimport-fails");
    touch_scene(&d.join("scenes"), SCENE_ID);
    let file = d.join("val.json.gz");
    write_gz(&file, &r2r_episodes());
    let first = import("vlnce", &file, &d, &["--sample", "2"]);
    assert!(first.status.success(), "{}", stderr(&first));
    let before = snapshot(&d.join("suite"));
    assert!(before.iter().any(|(n, _)| n == "suite.yaml"));

    // The defect's input: parses, converts, and fails only as a scenario.
    let mut doc = r2r_episodes();
    doc["episodes"][1]["start_position"] = json!([1e308, 1e308, -1e308]);
    write_gz(&file, &doc);
    let again = import("vlnce", &file, &d, &[]);
    assert!(!again.status.success(), "a start at 1e308 m was imported");
    let err = stderr(&again);
    assert!(
        err.contains(&format!("{}: episode_id 2", file.display()))
            && err.contains("agent.start.at: coordinates must lie in"),
        "{err}"
    );
    // Every file the error names exists; none is a scenario file of the refused import.
    for word in err.split_whitespace() {
        let word = word.trim_end_matches([':', ',', ')', ';']);
        if word.starts_with('/') {
            assert!(
                std::path::Path::new(word).exists(),
                "{word} named in: {err}"
            );
        }
    }
    assert!(!err.contains(".yaml"), "{err}");
    // The earlier import is intact, and nothing is left beside it.
    assert_eq!(snapshot(&d.join("suite")), before);
    let strays: Vec<String> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(strays.is_empty(), "{strays:?}");

    // A successful re-import replaces it and keeps a file the user put there.
    std::fs::write(d.join("suite/notes.txt"), "mine").unwrap();
    write_gz(&file, &r2r_episodes());
    let ok = import("vlnce", &file, &d, &[]);
    assert!(ok.status.success(), "{}", stderr(&ok));
    assert!(
        !d.join("suite/sample.json").exists(),
        "the old sample is replaced"
    );
    assert_eq!(
        std::fs::read_to_string(d.join("suite/notes.txt")).unwrap(),
        "mine"
    );
}

#[test]
fn a_sample_far_larger_than_the_file_takes_every_episode_without_allocating_for_it() {
    let d = tempdir("huge-sample");
    touch_scene(&d.join("scenes"), SCENE_ID);
    let file = d.join("val.json.gz");
    write_gz(&file, &r2r_episodes());
    let started = std::time::Instant::now();
    let out = import("vlnce", &file, &d, &["--sample", "100000000"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(started.elapsed().as_secs() < 30);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("--sample 100000000: the file has only 2 episode(s), all taken"),
        "{text}"
    );
}

#[test]
fn negative_goal_radius_and_geodesic_distance_are_refused_with_episode_and_field() {
    for (field, edit) in [
        ("goals[0].radius", "radius"),
        ("info.geodesic_distance", "geodesic"),
    ] {
        let d = tempdir(&format!("negative-{edit}"));
        touch_scene(&d.join("scenes"), SCENE_ID);
        let mut doc = r2r_episodes();
        if edit == "radius" {
            doc["episodes"][0]["goals"][0]["radius"] = json!(-3.0);
        } else {
            doc["episodes"][0]["info"]["geodesic_distance"] = json!(-5.5);
        }
        let file = d.join("val.json.gz");
        write_gz(&file, &doc);
        let out = import("vlnce", &file, &d, &[]);
        assert!(!out.status.success(), "{field} < 0 was imported");
        let err = stderr(&out);
        let want = format!(
            "val.json.gz: episode 0 (episode_id 1): {field}: a length, must not be negative"
        );
        assert!(err.contains(&want), "want `{want}` in {err}");
        assert!(!d.join("suite").exists());
    }
}

/// The 2020 habitat-challenge layout (MP3D v1 `val_mini`): no content/ folder, every
/// episode carries its goals (with view points) inline; the category may be named only in
/// the goals.
fn objectnav_2020() -> Value {
    let vp = |x: f64, y: f64| json!({"agent_state": {"position": hab(x, y), "rotation": FACE_Y}, "iou": 0.4});
    let goal = |id: i64, cat: &str, at: (f64, f64)| {
        json!({
            "position": hab_at(at.0, at.1, FLOOR_H + 0.45), "radius": null, "object_id": id,
            "object_name": format!("{cat}_{id}"), "object_category": cat, "room_id": null,
            "room_name": null, "view_points": [vp(at.0 - 0.6, at.1)]
        })
    };
    json!({
        "episodes": [
            {
                "episode_id": "0", "scene_id": "mp3d/House/House.glb",
                "start_position": hab(1.5, 2.5), "start_rotation": FACE_X,
                "info": {"geodesic_distance": 6.2, "euclidean_distance": 6.0, "closest_goal_object_id": 6},
                "goals": [goal(6, "chair", (8.0, 1.5)), goal(7, "chair", (8.6, 3.8))],
                "start_room": null, "shortest_paths": null, "object_category": "chair"
            },
            {
                "episode_id": "1", "scene_id": "mp3d/House/House.glb",
                "start_position": hab(1.5, 3.0), "start_rotation": FACE_Y,
                "info": {"geodesic_distance": 4.0},
                "goals": [goal(9, "bed", (2.0, 7.5))],
                "start_room": null, "shortest_paths": null
            }
        ],
        "category_to_task_category_id": {"chair": 0, "bed": 1}
    })
}

#[test]
fn the_2020_objectnav_layout_with_goals_inline_imports() {
    let d = tempdir("objnav-2020");
    touch_scene(&d.join("scenes"), "mp3d/House/House.glb");
    let file = d.join("objectnav_mp3d_v1/val_mini/val_mini.json.gz");
    write_gz(&file, &objectnav_2020());
    let out = import("objectnav", &file, &d, &[]);
    assert!(out.status.success(), "{}", stderr(&out));
    let suite: serde_yaml::Value =
        serde_yaml::from_str(&std::fs::read_to_string(d.join("suite/suite.yaml")).unwrap())
            .unwrap();
    let episodes = suite["episodes"].as_sequence().unwrap();
    assert_eq!(episodes.len(), 2);
    let chair: serde_yaml::Value = serde_yaml::from_str(
        &std::fs::read_to_string(d.join("suite/objnav-House-0.yaml")).unwrap(),
    )
    .unwrap();
    assert_eq!(chair["task"]["target"], "chair");
    let labels = chair["world"]["mesh"]["labels"].as_sequence().unwrap();
    assert_eq!(labels.len(), 2, "both inline chairs are goals: {labels:?}");
    let bed: serde_yaml::Value = serde_yaml::from_str(
        &std::fs::read_to_string(d.join("suite/objnav-House-1.yaml")).unwrap(),
    )
    .unwrap();
    assert_eq!(
        bed["task"]["target"], "bed",
        "the category named only in its goals"
    );
}
