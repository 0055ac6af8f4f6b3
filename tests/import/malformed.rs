//! Malformed benchmark files are refused with the file, the episode's index (and id) and the
//! field, through the real CLI.

use serde_json::{Value, json};

use crate::fixtures::*;

/// Import `doc` (as an R2R or ObjectNav file) and return the error text.
fn refused(tag: &str, kind: &str, doc: &Value) -> String {
    let d = tempdir(tag);
    let file = if kind == "objectnav" {
        write_gz(&d.join("val.json.gz"), &json!({"episodes": []}));
        write_gz(&d.join("content/House.json.gz"), doc);
        d.join("val.json.gz")
    } else {
        write_gz(&d.join("val.json.gz"), doc);
        d.join("val.json.gz")
    };
    touch_scene(&d.join("scenes"), SCENE_ID);
    let out = harnessvln(&[
        "import",
        kind,
        "--episodes",
        p(&file),
        "--scenes",
        p(&d.join("scenes")),
        "--out",
        p(&d.join("suite")),
    ]);
    assert!(!out.status.success(), "{tag} was accepted");
    assert!(
        !d.join("suite/suite.yaml").exists(),
        "{tag}: a refused import writes no suite"
    );
    String::from_utf8_lossy(&out.stderr).to_string()
}

fn r2r_with(edit: impl FnOnce(&mut Value)) -> Value {
    let mut doc = r2r_episodes();
    edit(&mut doc);
    doc
}

fn expect(err: &str, parts: &[&str]) {
    for part in parts {
        assert!(err.contains(part), "expected `{part}` in: {err}");
    }
}

#[test]
fn a_missing_field_names_file_episode_and_field() {
    let err = refused(
        "miss-scene",
        "vlnce",
        &r2r_with(|d| {
            d["episodes"][1].as_object_mut().unwrap().remove("scene_id");
        }),
    );
    expect(
        &err,
        &["val.json.gz: episode 1 (episode_id 2): scene_id: missing field `scene_id`"],
    );
}

#[test]
fn a_wrong_type_deep_in_an_episode_names_its_path() {
    let err = refused(
        "bad-text",
        "vlnce",
        &r2r_with(|d| {
            d["episodes"][0]["instruction"]["instruction_text"] = json!(42);
        }),
    );
    expect(
        &err,
        &[
            "val.json.gz: episode 0 (episode_id 1): instruction.instruction_text: invalid type: integer `42`, expected a string",
        ],
    );
}

#[test]
fn a_short_position_is_refused() {
    let err = refused(
        "short-pos",
        "vlnce",
        &r2r_with(|d| {
            d["episodes"][1]["start_position"] = json!([1.0, 2.0]);
        }),
    );
    expect(
        &err,
        &["episode 1 (episode_id 2): start_position: invalid length 2"],
    );
}

#[test]
fn a_zero_quaternion_is_refused() {
    let err = refused(
        "zero-quat",
        "vlnce",
        &r2r_with(|d| {
            d["episodes"][0]["start_rotation"] = json!([0, 0, 0, 0]);
        }),
    );
    expect(
        &err,
        &[
            "episode 0 (episode_id 1): start_rotation: [0.0, 0.0, 0.0, 0.0] is not a rotation quaternion [x, y, z, w]",
        ],
    );
}

#[test]
fn an_episode_without_goals_is_refused() {
    let err = refused(
        "no-goals",
        "vlnce",
        &r2r_with(|d| d["episodes"][1]["goals"] = json!([])),
    );
    expect(
        &err,
        &["episode 1 (episode_id 2): goals: needs at least one goal"],
    );
}

#[test]
fn a_missing_scene_file_is_named() {
    let err = refused(
        "no-scene",
        "vlnce",
        &r2r_with(|d| d["episodes"][1]["scene_id"] = json!("mp3d/X/X.glb")),
    );
    expect(
        &err,
        &[
            "episode 1 (episode_id 2): scene_id: scene file ",
            "mp3d/X/X.glb does not exist",
        ],
    );
}

#[test]
fn a_file_without_episodes_or_not_gzip_json_is_refused() {
    let err = refused(
        "no-episodes",
        "vlnce",
        &json!({"instruction_vocab": {"word_list": []}}),
    );
    expect(&err, &["val.json.gz: episodes: missing"]);
    let d = tempdir("not-json");
    std::fs::write(d.join("val.json.gz"), b"\x1f\x8bnot really gzip").unwrap();
    let out = harnessvln(&[
        "import",
        "vlnce",
        "--episodes",
        p(&d.join("val.json.gz")),
        "--scenes",
        p(&d),
        "--out",
        p(&d.join("s")),
    ]);
    expect(
        &String::from_utf8_lossy(&out.stderr),
        &["val.json.gz: not a gzip JSON file: gzip:"],
    );
}

#[test]
fn a_ground_truth_without_the_episode_is_refused() {
    let d = tempdir("gt-missing");
    write_gz(&d.join("val.json.gz"), &r2r_episodes());
    write_gz(&d.join("val_gt.json.gz"), &json!({"1": r2r_gt_doc()["1"]}));
    touch_scene(&d.join("scenes"), SCENE_ID);
    let out = harnessvln(&[
        "import",
        "vlnce",
        "--episodes",
        p(&d.join("val.json.gz")),
        "--gt",
        p(&d.join("val_gt.json.gz")),
        "--scenes",
        p(&d.join("scenes")),
        "--out",
        p(&d.join("s")),
    ]);
    expect(
        &String::from_utf8_lossy(&out.stderr),
        &["episode 1 (episode_id 2): episode_id: no entry in the ground truth"],
    );
    write_gz(
        &d.join("val_gt.json.gz"),
        &json!({"1": {"locations": [[1, 2]]}}),
    );
    let out = harnessvln(&[
        "import",
        "vlnce",
        "--episodes",
        p(&d.join("val.json.gz")),
        "--gt",
        p(&d.join("val_gt.json.gz")),
        "--scenes",
        p(&d.join("scenes")),
        "--out",
        p(&d.join("s")),
    ]);
    expect(
        &String::from_utf8_lossy(&out.stderr),
        &["val_gt.json.gz: \"1\".locations[0]: invalid length 2"],
    );
}

fn objectnav_doc() -> Value {
    json!({
        "episodes": [{
            "episode_id": "0", "scene_id": SCENE_ID, "start_position": hab(1.5, 2.5), "start_rotation": FACE_X,
            "object_category": "chair"
        }],
        "goals_by_category": {"House.basis.glb_chair": [{
            "position": hab_at(8.0, 1.5, 0.8), "object_id": 6, "object_category": "chair",
            "view_points": [{"agent_state": {"position": hab(7.4, 1.5)}, "iou": 0.5}]
        }]}
    })
}

#[test]
fn objectnav_goal_and_category_errors_name_the_field() {
    let mut doc = objectnav_doc();
    doc["goals_by_category"]["House.basis.glb_chair"][0]["view_points"][0]["agent_state"]
        .as_object_mut()
        .unwrap()
        .remove("position");
    let err = refused("vp-missing", "objectnav", &doc);
    expect(
        &err,
        &[
            "House.json.gz: goals_by_category.House.basis.glb_chair[0].view_points[0].agent_state.position: missing field `position`",
        ],
    );

    let mut doc = objectnav_doc();
    doc["episodes"][0]["object_category"] = json!("sofa");
    let err = refused("no-goal-key", "objectnav", &doc);
    expect(
        &err,
        &[
            "House.json.gz: episode 0 (episode_id 0): object_category: no goals for `sofa`: goals_by_category has no key `House.basis.glb_sofa`",
        ],
    );

    let mut doc = objectnav_doc();
    doc["episodes"][0]
        .as_object_mut()
        .unwrap()
        .remove("object_category");
    let err = refused("no-category", "objectnav", &doc);
    expect(
        &err,
        &["episode 0 (episode_id 0): object_category: missing field `object_category`"],
    );
}

#[test]
fn an_objectnav_split_without_episodes_anywhere_is_refused() {
    let d = tempdir("objnav-empty");
    write_gz(&d.join("val.json.gz"), &json!({"episodes": []}));
    let out = harnessvln(&[
        "import",
        "objectnav",
        "--episodes",
        p(&d.join("val.json.gz")),
        "--scenes",
        p(&d),
        "--out",
        p(&d.join("s")),
    ]);
    expect(
        &String::from_utf8_lossy(&out.stderr),
        &[
            "val.json.gz: episodes: no episodes, in it nor in",
            "content",
        ],
    );
}
