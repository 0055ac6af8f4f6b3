//! The generator: byte-identical output for a seed, the episode mix the benchmark needs, and
//! scenarios the pybullet test world actually builds (start inside a room, not in collision).

use std::path::{Path, PathBuf};

use harnessvln::bench::generate;
use harnessvln::eval::Suite;
use serde_yaml::Value;

fn tempdir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("harnessvln-gen-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read(&p).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

#[test]
fn same_seed_same_bytes_and_other_seeds_differ() {
    let (a, b, c) = (tempdir("a"), tempdir("b"), tempdir("c"));
    let ra = generate(7, 3, &a).unwrap();
    generate(7, 3, &b).unwrap();
    generate(8, 3, &c).unwrap();
    assert_eq!(files(&a), files(&b));
    assert_ne!(files(&a), files(&c));
    assert_eq!(ra.episodes.len(), 12);
    assert!(
        ra.episodes[0].id.starts_with("gen-s7-h000-objnav-"),
        "{}",
        ra.episodes[0].id
    );
}

#[test]
fn episodes_have_goals_far_starts_and_dense_reference_paths() {
    let dir = tempdir("mix");
    let report = generate(3, 6, &dir).unwrap();
    assert_eq!(report.count("objectnav"), 12);
    assert_eq!(report.count("instruction"), 12);
    let suite = Suite::load(&dir).unwrap();
    assert_eq!(suite.entries.len(), 24);
    let families: std::collections::BTreeSet<&str> =
        suite.entries.iter().map(|e| e.family.as_str()).collect();
    assert_eq!(
        families.into_iter().collect::<Vec<_>>(),
        ["objectnav", "ovon", "r2r", "rxr"]
    );
    let mut r2r_words = Vec::new();
    let mut rxr_words = Vec::new();
    for e in &report.episodes {
        assert!(
            e.geodesic_m > 1.5,
            "{}: start {} m from goal",
            e.id,
            e.geodesic_m
        );
        let doc: Value =
            serde_yaml::from_str(&std::fs::read_to_string(dir.join(&e.file)).unwrap()).unwrap();
        for key in ["name", "description", "world", "agent", "task", "limits"] {
            assert!(doc.get(key).is_some(), "{}: no {key}", e.id);
        }
        let task = &doc["task"];
        if e.task_kind == "instruction" {
            let words = task["instruction"]
                .as_str()
                .unwrap()
                .split_whitespace()
                .count();
            if e.family == "r2r" {
                r2r_words.push(words)
            } else {
                rxr_words.push(words)
            }
            let path = task["reference_path"].as_sequence().unwrap();
            assert!(path.len() >= 3, "{}: reference path too sparse", e.id);
            let pts: Vec<(f64, f64)> = path
                .iter()
                .map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
                .collect();
            for w in pts.windows(2) {
                let d = (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1);
                assert!(d <= 0.8, "{}: waypoints {d} m apart", e.id);
            }
            let goal = &task["goal"];
            let last = pts.last().unwrap();
            assert_eq!(
                (goal[0].as_f64().unwrap(), goal[1].as_f64().unwrap()),
                *last
            );
        } else {
            let target = task["target"].as_str().unwrap();
            let canon: Vec<String> = task
                .get("aliases")
                .and_then(Value::as_sequence)
                .map(|a| a.iter().map(|v| v.as_str().unwrap().to_string()).collect())
                .unwrap_or_else(|| vec![target.to_string()]);
            let objects = doc["world"]["objects"].as_sequence().unwrap();
            assert!(
                objects
                    .iter()
                    .any(|o| canon.iter().any(|c| o["category"].as_str() == Some(c))),
                "{}: no instance of {target}",
                e.id
            );
        }
    }
    let mean = |v: &[usize]| v.iter().sum::<usize>() as f64 / v.len() as f64;
    assert!(
        (18.0..=50.0).contains(&mean(&r2r_words)),
        "R2R-like mean {} words",
        mean(&r2r_words)
    );
    assert!(
        mean(&rxr_words) > mean(&r2r_words) * 1.5,
        "RxR-like not longer: {rxr_words:?} vs {r2r_words:?}"
    );
}

/// Every generated world builds in `python_tools/world.py` and the start does not collide.
#[test]
fn generated_worlds_build_in_the_pybullet_world() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let python = root.join(".venv/bin/python");
    assert!(
        python.exists(),
        "the project venv is missing at {}",
        python.display()
    );
    let dir = tempdir("pybullet");
    generate(5, 3, &dir).unwrap();
    // The venv has no YAML parser, so the files are converted to JSON here.
    let mut docs = Vec::new();
    for e in Suite::load(&dir).unwrap().entries {
        let v: serde_json::Value =
            serde_yaml::from_str(&std::fs::read_to_string(&e.path).unwrap()).unwrap();
        docs.push(v);
    }
    let json_path = dir.join("docs.json");
    std::fs::write(&json_path, serde_json::to_string(&docs).unwrap()).unwrap();
    let check = r#"
import json, sys
sys.path.insert(0, sys.argv[2])
from world import World
docs = json.load(open(sys.argv[1]))
for d in docs:
    w = World(d["world"], d["agent"]["start"], {})
    w.close()
    if d["task"]["kind"] == "instruction":
        # The goal is a free standing spot too: a world started there must not collide.
        w = World(d["world"], {"at": d["task"]["goal"], "yaw": 0}, {})
        w.close()
print(len(docs))
"#;
    let out = std::process::Command::new(&python)
        .arg("-c")
        .arg(check)
        .arg(&json_path)
        .arg(root.join("python_tools"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "world.py rejected a generated scenario:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(String::from_utf8_lossy(&out.stdout).trim(), "12");
}

/// Every generated file passes the scenario loader (deny_unknown_fields, semantic checks),
/// and its ground truth matches what the suite says.
#[test]
fn every_generated_scenario_loads() {
    let dir = tempdir("load");
    let report = generate(9, 5, &dir).unwrap();
    for e in &report.episodes {
        let s = harnessvln::scenario::load(dir.join(&e.file))
            .unwrap_or_else(|err| panic!("{}: {err}", e.file));
        assert_eq!(s.name, e.id);
        assert_eq!(s.task.kind.as_str(), e.task_kind);
        assert!(!s.goal_positions().is_empty(), "{}: no goal", e.id);
        assert_eq!(s.max_steps(), 500);
        let expected = if e.task_kind == "objectnav" { 1.0 } else { 3.0 };
        assert_eq!(s.success_distance_m(), expected);
    }
}

/// The committed validation suite is exactly what `harnessvln generate --seed 0 --houses 25`
/// writes. Regenerate with `HARNESSVLN_UPDATE_SUITES=1 cargo test --test eval_generate`.
#[test]
fn committed_val_suite_is_current() {
    let committed = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/suites/val");
    if std::env::var_os("HARNESSVLN_UPDATE_SUITES").is_some() {
        let _ = std::fs::remove_dir_all(&committed);
        generate(0, 25, &committed).unwrap();
    }
    let fresh = tempdir("val");
    let report = generate(0, 25, &fresh).unwrap();
    assert!(report.count("objectnav") >= 50 && report.count("instruction") >= 50);
    assert_eq!(
        files(&committed),
        files(&fresh),
        "scenarios/suites/val is stale; regenerate it"
    );
}

/// The committed furnished suite is `generate --seed 0 --houses 25 --furniture library
/// --detector nanodet` (regenerated with the same variable as `val/`).
#[test]
fn committed_furnished_val_suite_is_current() {
    use harnessvln::bench::{GenerateOptions, generate_with};
    use harnessvln::scenario::{DetectorKind, Furniture};
    let options = GenerateOptions {
        furniture: Furniture::Library,
        detector: DetectorKind::Nanodet,
        ..Default::default()
    };
    let committed = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/suites/val-furnished");
    if std::env::var_os("HARNESSVLN_UPDATE_SUITES").is_some() {
        let _ = std::fs::remove_dir_all(&committed);
        generate_with(0, 25, &committed, options).unwrap();
    }
    let fresh = tempdir("val-furnished");
    generate_with(0, 25, &fresh, options).unwrap();
    assert_eq!(
        files(&committed),
        files(&fresh),
        "scenarios/suites/val-furnished is stale; regenerate it"
    );
}

/// A furnished suite is the box suite of the same seed, episode for episode: the same
/// houses, starts, goals and objects (category, place, footprint); only the furniture (the
/// URDF table becomes a box of its footprint, drawn by the library), the detector, and
/// the instructions' colour words (a library model has its own colours) differ.
#[test]
fn a_furnished_suite_is_the_box_suite_with_library_furniture_and_its_detector() {
    use harnessvln::bench::{GenerateOptions, generate_with};
    use harnessvln::scenario::{DetectorKind, Furniture};
    let (boxes, furnished) = (tempdir("boxes"), tempdir("furnished"));
    generate(5, 2, &boxes).unwrap();
    let options = GenerateOptions {
        furniture: Furniture::Library,
        detector: DetectorKind::Nanodet,
        ..Default::default()
    };
    let report = generate_with(5, 2, &furnished, options).unwrap();
    assert_eq!(report.episodes.len(), 8);
    // The generator's colour words (catalog.rs), longest first.
    let colours = [
        "light grey ",
        "white ",
        "black ",
        "grey ",
        "beige ",
        "brown ",
        "green ",
        "blue ",
        "red ",
        "yellow ",
        "purple ",
    ];
    let uncoloured = |v: &Value| {
        let mut t = v.as_str().unwrap_or_default().to_string();
        for c in colours {
            t = t.replace(&format!("the {c}"), "the ");
        }
        Value::from(t)
    };
    let mut tables = 0;
    for ((name_a, a), (name_b, b)) in files(&boxes).into_iter().zip(files(&furnished)) {
        assert_eq!(name_a, name_b);
        let (mut a, mut b): (Value, Value) = (
            serde_yaml::from_slice(&a).unwrap(),
            serde_yaml::from_slice(&b).unwrap(),
        );
        if name_a == "suite.yaml" {
            assert_eq!(b["name"], Value::from("gen-s5-furnished"));
            a["name"] = b["name"].clone();
            assert_eq!(a, b);
            continue;
        }
        assert_eq!(b["world"]["furniture"], Value::from("library"), "{name_a}");
        assert_eq!(b["perception"]["detector"], Value::from("nanodet"));
        harnessvln::scenario::load(furnished.join(&name_b)).unwrap();
        let (oa, ob) = (
            a["world"]["objects"].as_sequence().unwrap().clone(),
            b["world"]["objects"].as_sequence().unwrap().clone(),
        );
        assert_eq!(oa.len(), ob.len());
        for (x, y) in oa.iter().zip(&ob) {
            for key in ["category", "at", "yaw"] {
                assert_eq!(x[key], y[key], "{name_a}: {key}");
            }
            if x["mesh"] == "table/table.urdf" {
                tables += 1;
                let s = x["scale"].as_f64().unwrap();
                let size = y["size"].as_sequence().unwrap();
                assert_eq!(y["shape"], Value::from("box"));
                assert!(
                    (size[0].as_f64().unwrap() - 1.5 * s).abs() < 0.01,
                    "{name_a}"
                );
                assert!(
                    (size[1].as_f64().unwrap() - 1.0 * s).abs() < 0.01,
                    "{name_a}"
                );
            } else {
                assert_eq!(x, y, "{name_a}");
            }
        }
        for key in ["instruction"] {
            if !a["task"][key].is_null() {
                assert_eq!(uncoloured(&a["task"][key]), b["task"][key], "{name_a}");
                assert!(
                    !colours.iter().any(|c| b["task"][key]
                        .as_str()
                        .unwrap()
                        .contains(&format!("the {c}"))),
                    "{name_a}: {}",
                    b["task"][key].as_str().unwrap()
                );
            }
        }
        for (k, v) in [
            ("world", "objects"),
            ("world", "furniture"),
            ("task", "instruction"),
        ] {
            a[k][v] = Value::Null;
            b[k][v] = Value::Null;
        }
        for k in ["perception", "description"] {
            a[k] = Value::Null;
            b[k] = Value::Null;
        }
        assert_eq!(a, b, "{name_a}: houses, starts and goals are the same");
    }
    assert!(tables > 0, "the houses have tables to furnish");
}
