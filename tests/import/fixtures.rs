//! Hand-written benchmark files in each format, on the four-room house of
//! `python_tools/mesh_fixture.py` (built by the tests; no downloads). Positions are written
//! in our frame and turned into habitat's (y up, forward -z) here, the way the datasets
//! store them: ours (x, y) at height h is habitat [x, h, -y].

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::{Value, json};

/// The house's floor in the scene file (its navmesh: 2 cm above the mesh's floor).
pub const FLOOR_H: f64 = 0.32;
pub const SCENE_ID: &str = "hm3d/val/00001-House/House.basis.glb";
const S: f64 = std::f64::consts::FRAC_1_SQRT_2;
/// Rotations [x, y, z, w] that face our +x (yaw 0) and our +y (yaw 90, habitat identity).
pub const FACE_X: [f64; 4] = [0.0, -S, 0.0, S];
pub const FACE_Y: [f64; 4] = [0.0, 0.0, 0.0, 1.0];

pub fn hab(x: f64, y: f64) -> Value {
    hab_at(x, y, FLOOR_H)
}

pub fn hab_at(x: f64, y: f64, h: f64) -> Value {
    json!([x, h, -y])
}

pub fn tempdir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("harnessvln-import-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

pub fn write_gz(path: &Path, doc: &Value) {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let file = std::fs::File::create(path).unwrap();
    let mut gz = flate2::write::GzEncoder::new(file, flate2::Compression::fast());
    gz.write_all(doc.to_string().as_bytes()).unwrap();
    gz.finish().unwrap();
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The house as `scenes/<SCENE_ID>` (a real glb, built by trimesh in the project venv).
pub fn build_scene(scenes: &Path) -> PathBuf {
    let path = scenes.join(SCENE_ID);
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let python = root().join(".venv/bin/python");
    let out = Command::new(&python)
        .arg(root().join("python_tools/mesh_fixture.py"))
        .arg(&path)
        .output()
        .unwrap_or_else(|e| {
            panic!(
                "{}: {e} (run `make demo` to create the venv)",
                python.display()
            )
        });
    assert!(
        out.status.success(),
        "mesh_fixture.py: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    path
}

/// A stand-in scene file for tests that import without loading the mesh.
pub fn touch_scene(scenes: &Path, scene_id: &str) {
    let path = scenes.join(scene_id);
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(path, b"glb").unwrap();
}

pub fn r2r_episodes() -> Value {
    json!({
        "episodes": [
            {
                "episode_id": 1, "trajectory_id": 10, "scene_id": SCENE_ID,
                "start_position": hab(1.5, 2.5), "start_rotation": FACE_X,
                "info": {"geodesic_distance": 5.5},
                "goals": [{"position": hab(7.0, 2.5), "radius": 3.0}],
                "instruction": {
                    "instruction_text": "Walk straight through the doorway into the kitchen and stop by the table.",
                    "instruction_tokens": [7, 3, 1, 9]
                },
                "reference_path": [hab(1.5, 2.5), hab(6.0, 2.5), hab(7.0, 2.5)]
            },
            {
                "episode_id": 2, "trajectory_id": 11, "scene_id": SCENE_ID,
                "start_position": hab(1.5, 4.0), "start_rotation": FACE_Y,
                "info": {"geodesic_distance": 3.1},
                "goals": [{"position": hab(3.5, 6.5), "radius": 3.0}],
                "instruction": {
                    "instruction_text": "Go into the bedroom ahead of you and wait next to the bed.",
                    "instruction_tokens": [4, 1, 2]
                },
                "reference_path": [hab(1.5, 4.0), hab(2.5, 5.0), hab(3.5, 6.5)]
            }
        ],
        "instruction_vocab": {"word_list": ["<PAD>", "the", "bedroom", "straight", "go", "bed", "table", "walk", "kitchen", "doorway"]}
    })
}

pub fn r2r_gt_doc() -> Value {
    json!({
        "1": {"locations": [hab(1.5, 2.5), hab(4.0, 2.5), hab(7.0, 2.5)], "actions": [1, 1, 1, 0], "forward_steps": 22},
        "2": {"locations": [hab(1.5, 4.0), hab(2.5, 5.0), hab(3.5, 6.5)], "actions": [1, 2, 1, 0], "forward_steps": 12}
    })
}

fn rxr_episode(id: &str, language: &str, start: (f64, f64), goal: (f64, f64), text: &str) -> Value {
    json!({
        "episode_id": id, "trajectory_id": format!("t{id}"), "scene_id": SCENE_ID,
        "start_position": hab(start.0, start.1), "start_rotation": FACE_Y,
        "info": {"geodesic_distance": 6.5},
        "goals": [{"position": hab(goal.0, goal.1), "radius": 3.0}],
        "instruction": {
            "instruction_id": format!("i{id}"), "instruction_text": text, "language": language,
            "annotator_id": "a7", "edit_distance": 0.12,
            "timed_instruction": [
                {"word": "walk", "start_time": 0.5, "end_time": 0.8},
                {"word": "ahead", "start_time": 0.9, "end_time": null}
            ]
        },
        "reference_path": [hab(start.0, start.1), hab(8.0, 5.0), hab(goal.0, goal.1)]
    })
}

/// Three guide instructions in three languages (the paper keeps en-US and en-IN).
pub fn rxr_episodes() -> Value {
    json!({"episodes": [
        rxr_episode("100", "en-US", (7.0, 0.6), (8.0, 6.5), "Walk ahead past the table and the chair, go through the door at the end and stop in the bathroom."),
        rxr_episode("101", "en-IN", (7.0, 0.6), (8.0, 6.5), "Go straight ahead, pass the dining table, enter the bathroom and stop there."),
        rxr_episode("102", "hi-IN", (7.0, 0.6), (8.0, 6.5), "Seedha jaiye aur bathroom mein ruk jaiye."),
    ]})
}

pub fn rxr_gt_doc() -> Value {
    let loc = json!([hab(7.0, 0.6), hab(7.2, 4.0), hab(8.0, 6.5)]);
    json!({
        "100": {"locations": loc, "actions": [1, 0], "forward_steps": 26},
        "101": {"locations": loc, "actions": [1, 0], "forward_steps": 26},
        "102": {"locations": loc, "actions": [1, 0], "forward_steps": 26}
    })
}

fn view_point(x: f64, y: f64, radius: Option<f64>) -> Value {
    let mut v = json!({"agent_state": {"position": hab(x, y), "rotation": FACE_Y}, "iou": 0.4});
    if let Some(r) = radius {
        v["radius"] = json!(r);
    }
    v
}

fn goal(object_id: i64, category: &str, centre: (f64, f64, f64), vps: Vec<Value>) -> Value {
    json!({
        "position": hab_at(centre.0, centre.1, FLOOR_H + centre.2),
        "radius": null, "object_id": object_id, "object_name": format!("{category}_{object_id}"),
        "object_category": category, "room_id": null, "room_name": null, "view_points": vps
    })
}

/// goals_by_category of the house, keyed as habitat keys them (scene file name + category).
fn house_goals(ovon: bool) -> Value {
    let r = if ovon { Some(0.3) } else { None };
    let key = |c: &str| format!("House.basis.glb_{c}");
    let mut chair_vps = vec![view_point(7.4, 1.5, r), view_point(8.0, 0.9, r)];
    // A view point from the floor above (a stairwell view): not on the episode's floor.
    chair_vps.push(json!({"agent_state": {"position": hab_at(8.0, 0.9, FLOOR_H + 2.9), "rotation": FACE_Y}, "iou": 0.1}));
    let chairs = json!([
        goal(6, "chair", (8.0, 1.5, 0.45), chair_vps),
        goal(7, "chair", (8.6, 3.8, 0.45), vec![view_point(8.0, 3.8, r)]),
    ]);
    let bed = json!([goal(
        9,
        "bed",
        (2.0, 7.5, 0.3),
        vec![view_point(3.4, 7.5, r), view_point(2.0, 6.3, r)]
    )]);
    let sofa = |c: &str| {
        json!([goal(
            5,
            c,
            (2.0, 0.8, 0.4),
            vec![view_point(2.0, 1.65, r), view_point(3.4, 0.8, r)]
        )])
    };
    let mut goals = serde_json::Map::new();
    goals.insert(key("chair"), chairs);
    goals.insert(key("bed"), bed);
    if ovon {
        goals.insert(key("couch"), sofa("couch"));
        goals.insert(key("seat"), sofa("seat"));
    } else {
        goals.insert(key("sofa"), sofa("sofa"));
    }
    Value::Object(goals)
}

fn objectnav_episode(
    id: &str,
    category: &str,
    start: (f64, f64),
    rotation: [f64; 4],
    children: Option<Vec<&str>>,
) -> Value {
    let mut e = json!({
        "episode_id": id, "scene_id": SCENE_ID, "scene_dataset_config": "hm3d_annotated_basis.scene_dataset_config.json",
        "start_position": hab(start.0, start.1), "start_rotation": rotation,
        "info": {"geodesic_distance": 6.2, "euclidean_distance": 6.0, "closest_goal_object_id": 6},
        "goals": [], "object_category": category
    });
    if let Some(c) = children {
        e["children_object_categories"] = json!(c);
    }
    e
}

/// ObjectNav v2: `{split}.json.gz` (no episodes) + `content/House.json.gz`.
pub fn write_objectnav(dir: &Path) -> PathBuf {
    let split = dir.join("objectnav_hm3d_v2/val/val.json.gz");
    write_gz(
        &split,
        &json!({"episodes": [], "category_to_task_category_id": {"chair": 0, "bed": 1, "sofa": 5}}),
    );
    write_gz(
        &dir.join("objectnav_hm3d_v2/val/content/House.json.gz"),
        &json!({
            "episodes": [
                objectnav_episode("0", "chair", (1.5, 2.5), FACE_X, None),
                objectnav_episode("1", "bed", (1.5, 3.0), FACE_Y, None),
            ],
            "goals_by_category": house_goals(false)
        }),
    );
    split
}

/// HM3D-OVON: as ObjectNav, with children categories and a radius per view point.
pub fn write_ovon(dir: &Path) -> PathBuf {
    let split = dir.join("hm3d_ovon/val_seen/val_seen.json.gz");
    write_gz(&split, &json!({"episodes": []}));
    write_gz(
        &dir.join("hm3d_ovon/val_seen/content/House.json.gz"),
        &json!({
            "episodes": [
                objectnav_episode("0", "couch", (4.0, 2.5), FACE_X, Some(vec![])),
                objectnav_episode("1", "seat", (7.0, 0.6), FACE_Y, Some(vec!["chair"])),
            ],
            "goals_by_category": house_goals(true)
        }),
    );
    split
}

/// Every format under `dir/data`; returns (r2r, r2r_gt, rxr, rxr_gt, objectnav, ovon).
pub fn write_all(dir: &Path) -> [PathBuf; 6] {
    let d = dir.join("data");
    let r2r = d.join("R2R_VLNCE_v1-3_preprocessed/val_seen/val_seen.json.gz");
    let r2r_gt = d.join("R2R_VLNCE_v1-3_preprocessed/val_seen/val_seen_gt.json.gz");
    let rxr = d.join("RxR_VLNCE_v0/val_unseen/val_unseen_guide.json.gz");
    let rxr_gt = d.join("RxR_VLNCE_v0/val_unseen/val_unseen_guide_gt.json.gz");
    write_gz(&r2r, &r2r_episodes());
    write_gz(&r2r_gt, &r2r_gt_doc());
    write_gz(&rxr, &rxr_episodes());
    write_gz(&rxr_gt, &rxr_gt_doc());
    [
        r2r,
        r2r_gt,
        rxr,
        rxr_gt,
        write_objectnav(&d),
        write_ovon(&d),
    ]
}

pub fn harnessvln(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_harnessvln"))
        .args(args)
        .output()
        .expect("run harnessvln")
}

pub fn p(path: &Path) -> &str {
    path.to_str().unwrap()
}
