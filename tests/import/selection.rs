//! `--episodes-list` and `--sample N --seed S` (stratified: scenes in turn), with the
//! sample's ids written with a checksum that a later import verifies.

use std::collections::BTreeMap;

use serde_json::{Value, json};

use crate::fixtures::*;

/// An R2R file of `per_scene` episodes in each of three scenes (ids 1..), scenes stubbed.
fn three_scenes(d: &std::path::Path, per_scene: &[usize]) -> std::path::PathBuf {
    let template = r2r_episodes()["episodes"][0].clone();
    let mut episodes = Vec::new();
    let mut id = 1;
    for (k, n) in per_scene.iter().enumerate() {
        let scene = format!("mp3d/S{k}/S{k}.glb");
        touch_scene(&d.join("scenes"), &scene);
        for _ in 0..*n {
            let mut e = template.clone();
            e["episode_id"] = json!(id);
            e["scene_id"] = json!(scene);
            episodes.push(e);
            id += 1;
        }
    }
    let file = d.join("val.json.gz");
    write_gz(
        &file,
        &json!({"episodes": episodes, "instruction_vocab": {"word_list": ["a"]}}),
    );
    file
}

fn import(
    d: &std::path::Path,
    file: &std::path::Path,
    out: &str,
    extra: &[&str],
) -> std::process::Output {
    let mut args = vec!["import", "vlnce", "--episodes", p(file), "--scenes"];
    let scenes = d.join("scenes");
    let out = d.join(out);
    args.extend([p(&scenes), "--out", p(&out)]);
    args.extend(extra);
    harnessvln(&args)
}

fn scenes_of(d: &std::path::Path, out: &str) -> BTreeMap<String, usize> {
    let suite: serde_yaml::Value =
        serde_yaml::from_str(&std::fs::read_to_string(d.join(out).join("suite.yaml")).unwrap())
            .unwrap();
    let mut counts = BTreeMap::new();
    for e in suite["episodes"].as_sequence().unwrap() {
        *counts
            .entry(e["scene"].as_str().unwrap().to_string())
            .or_insert(0) += 1;
    }
    counts
}

#[test]
fn a_sample_takes_scenes_in_turn_and_is_reproducible() {
    let d = tempdir("sample");
    let file = three_scenes(&d, &[6, 1, 3]);
    let out = import(&d, &file, "a", &["--sample", "5", "--seed", "7"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Round-robin over scenes: two rounds of three (the one-episode scene runs dry) -> 2, 1, 2.
    let counts = scenes_of(&d, "a");
    assert_eq!(
        counts.values().copied().collect::<Vec<_>>(),
        [2, 1, 2],
        "{counts:?}"
    );
    let sample: Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("a/sample.json")).unwrap()).unwrap();
    assert_eq!(sample["sample"], 5);
    assert_eq!(sample["seed"], 7);
    let ids: Vec<String> = serde_json::from_value(sample["ids"].clone()).unwrap();
    assert_eq!(ids.len(), 5);
    // The checksum is sha256 of the sorted ids joined by newlines.
    let expected = harnessvln::record::sha256_hex(ids.join("\n").as_bytes());
    assert_eq!(sample["sha256"], json!(expected));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains(&format!("ids sha256 {expected}")),
        "{stdout}"
    );
    // Same seed, same draw; another seed, another.
    import(&d, &file, "b", &["--sample", "5", "--seed", "7"]);
    let again: Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("b/sample.json")).unwrap()).unwrap();
    assert_eq!(again["ids"], sample["ids"]);
    let other = (0..20).map(|seed| {
        import(
            &d,
            &file,
            "c",
            &["--sample", "5", "--seed", &seed.to_string()],
        );
        let v: Value =
            serde_json::from_str(&std::fs::read_to_string(d.join("c/sample.json")).unwrap())
                .unwrap();
        v["ids"].clone()
    });
    assert!(
        other.into_iter().any(|ids| ids != sample["ids"]),
        "the seed changes the draw"
    );
}

#[test]
fn an_episodes_list_takes_a_subset_and_a_sample_file_is_verified() {
    let d = tempdir("list");
    let file = three_scenes(&d, &[2, 2, 2]);
    std::fs::write(d.join("ids.json"), r#"[3, "r2r-5"]"#).unwrap();
    let out = import(&d, &file, "a", &["--episodes-list", p(&d.join("ids.json"))]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let names: Vec<String> = std::fs::read_dir(d.join("a"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("r2r"))
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect();
    assert_eq!(names, ["r2r-3.yaml", "r2r-5.yaml"]);

    // A sample.json is itself a list; its checksum must match.
    import(&d, &file, "b", &["--sample", "3", "--seed", "1"]);
    let out = import(
        &d,
        &file,
        "c",
        &["--episodes-list", p(&d.join("b/sample.json"))],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(scenes_of(&d, "c"), scenes_of(&d, "b"));
    let mut edited: Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("b/sample.json")).unwrap()).unwrap();
    edited["ids"][0] = json!("r2r-6");
    std::fs::write(d.join("edited.json"), edited.to_string()).unwrap();
    let out = import(
        &d,
        &file,
        "d",
        &["--episodes-list", p(&d.join("edited.json"))],
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("edited.json: sha256:") && err.contains("the list was edited"),
        "{err}"
    );

    std::fs::write(d.join("bad.json"), r#"["r2r-1", 99, 100]"#).unwrap();
    let out = import(&d, &file, "e", &["--episodes-list", p(&d.join("bad.json"))]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("2 id(s) name no episode of the file: 100, 99"),
        "{err}"
    );
}

#[test]
fn the_out_folder_is_never_mixed_into() {
    let d = tempdir("out");
    let file = three_scenes(&d, &[1]);
    std::fs::create_dir_all(d.join("busy")).unwrap();
    std::fs::write(d.join("busy/notes.txt"), "mine").unwrap();
    let err = String::from_utf8_lossy(&import(&d, &file, "busy", &[]).stderr).to_string();
    assert!(err.contains("not an imported suite"), "{err}");
    // An earlier import is replaced.
    assert!(import(&d, &file, "again", &[]).status.success());
    assert!(
        import(&d, &file, "again", &["--sample", "1"])
            .status
            .success()
    );
    assert!(d.join("again/sample.json").is_file());
}
