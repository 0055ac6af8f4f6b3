//! `generate --storeys 2`: two-storey houses whose every file the scenario loader accepts,
//! with episodes of every family crossing floors and not; `--storeys 1` is today's output.

use std::path::{Path, PathBuf};
use std::process::Command;

use harnessvln::bench::{GenerateOptions, Storeys, generate_with};
use serde_yaml::Value;

fn tempdir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("harnessvln-2f-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn two_storeys() -> GenerateOptions {
    GenerateOptions {
        storeys: Storeys::Two,
        ..Default::default()
    }
}

#[test]
fn two_storey_episodes_load_and_every_family_crosses_floors_and_stays() {
    let dir = tempdir("mix");
    let report = generate_with(4, 6, &dir, two_storeys()).unwrap();
    assert_eq!(report.episodes.len(), 24);
    let mut seen: Vec<(String, bool)> = Vec::new();
    for e in &report.episodes {
        let s = harnessvln::scenario::load(dir.join(&e.file))
            .unwrap_or_else(|err| panic!("{}: {err}", e.file));
        assert_eq!(s.world.storeys.len(), 2);
        assert_eq!(s.world.stairs.len(), 1);
        assert_eq!(s.world.storey_z(1), Some(2.8));
        let [from, to] = e.floors.expect("two-storey episodes name their floors");
        assert_eq!(s.world.storey_at(s.agent.start.z), Some(from), "{}", e.id);
        let doc: Value =
            serde_yaml::from_str(&std::fs::read_to_string(dir.join(&e.file)).unwrap()).unwrap();
        let description = doc["description"].as_str().unwrap();
        assert!(description.contains("floor 0") || description.contains("floor 1"));
        let cross = from != to;
        // Starts and goals stand on floor: not on a step below, not over the stairwell above.
        let blocks = s.world.stairs[0].blocks(2.8);
        let on_stair = |p: [f64; 2]| {
            blocks.iter().any(|b| {
                p[0] > b.min[0] - 0.1
                    && p[0] < b.max[0] + 0.1
                    && p[1] > b.min[1] - 0.1
                    && p[1] < b.max[1] + 0.1
            })
        };
        assert!(!on_stair(s.agent.start.at), "{}: start on the stairs", e.id);
        if let Some(goal) = s.task.goal {
            assert!(!on_stair(goal), "{}: goal on the stairs", e.id);
        }
        if e.task_kind == "instruction" {
            assert_eq!(
                s.task.goal_z.and_then(|z| s.world.storey_at(z)),
                Some(to),
                "{}",
                e.id
            );
            let text = s.task.instruction.clone().unwrap();
            assert_eq!(
                text.contains("stairs") || text.contains("staircase"),
                cross,
                "{}: {text}",
                e.id
            );
            if cross {
                // A cross-floor route is longer than the stairs' own 3-D length (>= 4.8 m).
                assert!(e.geodesic_m > 4.8, "{}: {}", e.id, e.geodesic_m);
            }
        } else {
            let canon = s
                .task
                .aliases
                .first()
                .cloned()
                .unwrap_or_else(|| s.task.target.clone().unwrap());
            let on = |k: usize| {
                s.world
                    .objects
                    .iter()
                    .any(|o| o.storey == k && o.category == canon)
            };
            if cross {
                assert!(
                    !on(from) && on(to),
                    "{}: `{canon}` must be only on floor {to}",
                    e.id
                );
            } else {
                assert!(on(from), "{}", e.id);
            }
        }
        seen.push((e.family.clone(), cross));
    }
    for family in ["objectnav", "ovon", "r2r", "rxr"] {
        for cross in [true, false] {
            assert!(
                seen.contains(&(family.to_string(), cross)),
                "{family}: no episode with crosses_floors = {cross}"
            );
        }
    }
    let suite: Value =
        serde_yaml::from_str(&std::fs::read_to_string(&report.suite_file).unwrap()).unwrap();
    assert_eq!(suite["storeys"], Value::from(2));
    assert_eq!(suite["name"], Value::from("gen-s4-2f"));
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

/// `--storeys 1` writes exactly the committed one-storey suite (generated before the
/// option existed); `--storeys 3` is refused.
#[test]
fn one_storey_output_is_todays_and_other_counts_are_refused() {
    let bin = env!("CARGO_BIN_EXE_harnessvln");
    let dir = tempdir("one");
    let out = Command::new(bin)
        .args([
            "generate",
            "--seed",
            "0",
            "--houses",
            "25",
            "--storeys",
            "1",
            "--out",
        ])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let committed = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/suites/val");
    assert!(
        files(&committed) == files(&dir),
        "--storeys 1 differs from scenarios/suites/val"
    );
    let out = Command::new(bin)
        .args(["generate", "--storeys", "3", "--out"])
        .arg(tempdir("three"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--storeys must be 1 or 2, got 3"));
}

/// The committed two-storey suite is what scenarios/suites/README.md's command writes
/// (`generate --seed 0 --houses 12 --storeys 2`).
#[test]
fn committed_storeys_suite_is_current() {
    let committed = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/suites/storeys");
    if std::env::var_os("HARNESSVLN_UPDATE_SUITES").is_some() {
        let _ = std::fs::remove_dir_all(&committed);
        generate_with(0, 12, &committed, two_storeys()).unwrap();
    }
    let fresh = tempdir("suite");
    let report = generate_with(0, 12, &fresh, two_storeys()).unwrap();
    assert!(report.episodes.len() >= 40);
    let crossing = report
        .episodes
        .iter()
        .filter(|e| e.floors.is_some_and(|[a, b]| a != b))
        .count();
    assert!(
        (18..=30).contains(&crossing),
        "{crossing} of {} cross floors",
        report.episodes.len()
    );
    assert!(
        files(&committed) == files(&fresh),
        "scenarios/suites/storeys is stale; regenerate it"
    );
}
