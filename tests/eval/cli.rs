//! What the real binary prints: each error once, JSON alone on stdout, no pybullet banner,
//! names escaped for the terminal and bounded in file names, `eval` failing when an episode
//! ended in error, `merge` refusing an incomplete shard set.

use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use harnessvln::eval::{EvalOptions, RunOverrides, RunnerCommand, Shard, run_eval};
use serde_json::Value;

use crate::common::scenario_run::{root, temp_dir};

const BIN: &str = env!("CARGO_BIN_EXE_harnessvln");

fn harnessvln(args: &[&str], cwd: &Path) -> Output {
    Command::new(BIN)
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("spawn harnessvln")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// A part of a message (between `: ` separators, at least 8 characters) said twice.
fn repeated_sentence(stderr: &str) -> Option<String> {
    let mut seen = HashSet::new();
    for line in stderr.lines() {
        let body = line.strip_prefix("harnessvln: error: ").unwrap_or(line);
        for part in body.split(": ").map(str::trim) {
            if part.len() >= 8 && !seen.insert(part.to_string()) {
                return Some(part.to_string());
            }
        }
    }
    None
}

/// The smoke scenario with `edit` applied to its text, written to `dir/name`.
fn smoke_variant(dir: &Path, name: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let base =
        std::fs::read_to_string(root().join("scenarios/smoke/objectnav-in-view.yaml")).unwrap();
    let path = dir.join(name);
    let edited = edit(base.clone());
    assert_ne!(edited, base, "the edit changed nothing");
    std::fs::write(&path, edited).unwrap();
    path
}

#[test]
fn every_error_is_printed_once() {
    let tmp = temp_dir("cli-errors");
    let bad_start = smoke_variant(&tmp, "bad-start.yaml", |t| {
        t.replace("start: {at: [1.0, 2.5]", "start: {at: [3.5, 2.5]")
    });
    // Inside the room but against its wall: only the world can tell, after the run began.
    let wall_start = smoke_variant(&tmp, "wall-start.yaml", |t| {
        t.replace("start: {at: [1.0, 2.5]", "start: {at: [0.12, 2.5]")
    });
    let wall_start = wall_start.to_str().unwrap();
    std::fs::write(tmp.join("broken.yaml"), "name: [unclosed\n").unwrap();
    std::fs::write(tmp.join("a-file"), "").unwrap();
    std::fs::write(tmp.join("bad.json"), "[{").unwrap();
    let misspelled = root().join("scenarios/smoke/bad-misspelled-field.yaml");
    let misspelled = misspelled.to_str().unwrap();
    let bad_start = bad_start.to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (
            &["run", "missing.yaml", "--quiet"],
            "cannot read scenario missing.yaml: ",
        ),
        (
            &["run", bad_start, "--out", "r", "--quiet"],
            "agent.start.at: the agent (radius 0.1 m) at [3.5, 2.5] overlaps world.objects[0]",
        ),
        (
            &["run", wall_start, "--out", "w", "--quiet"],
            "agent.start: [0.12, 2.5] collides with a wall",
        ),
        (
            &["run", misspelled, "--quiet"],
            "task.targte: unknown field",
        ),
        (&["run", "broken.yaml", "--quiet"], "broken.yaml:"),
        (&["tools", "missing.yaml"], "cannot read scenario"),
        (&["eval", "no-suite", "--quiet"], "read suite"),
        (&["eval", "no-suite", "--shard", "5/2"], "bad shard '5/2'"),
        (&["merge", "no-shard", "--out", "m"], "cannot read"),
        (&["metrics", "missing.json"], "cannot read metrics input"),
        (&["metrics", "bad.json"], "bad.json:"),
        (&["report", "no-run"], "cannot read"),
        (
            &["generate", "--houses", "1", "--out", "a-file/x"],
            "create directory",
        ),
        (&["rescore", "no-run", "--max-steps", "3"], "list episodes"),
    ];
    for (args, expected) in cases {
        let out = harnessvln(args, &tmp);
        let stderr = text(&out.stderr);
        assert!(!out.status.success(), "{args:?} succeeded");
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
        assert_eq!(
            stderr.matches("harnessvln: error:").count(),
            1,
            "{args:?}: {stderr}"
        );
        if let Some(s) = repeated_sentence(&stderr) {
            panic!("{args:?}: `{s}` appears twice in:\n{stderr}");
        }
    }
    // The episode that failed after it began is recorded with its reason, not only its exit.
    let recorded: Value =
        serde_json::from_slice(&std::fs::read(tmp.join("w/metrics.json")).unwrap()).unwrap();
    assert_eq!(recorded["failure_category"], "error");
    assert!(
        recorded["error"]
            .as_str()
            .is_some_and(|e| e.contains("collides with a wall")),
        "{recorded}"
    );
    // The missing file: what failed, then why, once.
    let out = harnessvln(&["run", "missing.yaml", "--quiet"], &tmp);
    assert_eq!(
        text(&out.stderr).trim(),
        "harnessvln: error: cannot read scenario missing.yaml: No such file or directory (os error 2)"
    );
}

#[test]
fn run_json_is_the_only_thing_on_stdout_and_pybullet_stays_quiet() {
    let tmp = temp_dir("cli-json");
    let scenario = root().join("scenarios/smoke/objectnav-in-view.yaml");
    let scenario = scenario.to_str().unwrap();
    let out = harnessvln(&["run", scenario, "--out", "a", "--json"], &tmp);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "stdout is not one JSON document ({e}):\n{}",
            text(&out.stdout)
        )
    });
    assert_eq!(doc["episode_id"], "objectnav-in-view");
    assert_eq!(doc["run_dir"], "a");
    for stream in [text(&out.stdout), text(&out.stderr)] {
        assert!(
            !stream.contains("pybullet build time"),
            "banner printed:\n{stream}"
        );
    }
    // Without --json the summary is still alone on stdout; the run folder is named on stderr.
    let out = harnessvln(&["run", scenario, "--out", "b", "--quiet"], &tmp);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "stdout mixes text into the JSON ({e}):\n{}",
            text(&out.stdout)
        )
    });
    assert!(doc.get("run_dir").is_none());
    assert!(
        text(&out.stderr).contains("run folder: b"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn control_characters_in_a_name_are_refused_without_reaching_the_terminal() {
    let tmp = temp_dir("cli-ctl");
    let scenario = smoke_variant(&tmp, "ctl.yaml", |t| {
        t.replace(
            "name: objectnav-in-view",
            r#"name: "in-view\e]0;owned\a\e[2J\u009b31m""#,
        )
    });
    let out = harnessvln(&["run", scenario.to_str().unwrap(), "--out", "r"], &tmp);
    assert!(!out.status.success());
    for (what, stream) in [("stdout", text(&out.stdout)), ("stderr", text(&out.stderr))] {
        let raw: Vec<char> = stream
            .chars()
            .filter(|c| c.is_control() && *c != '\n')
            .collect();
        assert!(
            raw.is_empty(),
            "{what} carries raw control characters {raw:?}"
        );
    }
    assert!(
        text(&out.stderr).contains("ctl.yaml:4:7: name: must not contain control characters"),
        "{}",
        text(&out.stderr)
    );
    assert!(
        !tmp.join("r").exists(),
        "a refused scenario left a run folder"
    );
}

/// A project root for `run` without `--out`: the real scripts, Python tools and venv, and a
/// runs/ folder of its own.
fn scratch_project(tmp: &Path) -> PathBuf {
    let project = tmp.join("project");
    std::fs::create_dir_all(&project).unwrap();
    for item in ["scripts", "python_tools", ".venv"] {
        std::os::unix::fs::symlink(root().join(item), project.join(item)).unwrap();
    }
    project
}

#[test]
fn the_longest_allowed_name_gets_a_bounded_run_folder_and_a_longer_one_is_refused() {
    let tmp = temp_dir("cli-long");
    let too_long = "n".repeat(300);
    let scenario = smoke_variant(&tmp, "too-long.yaml", |t| {
        t.replace("name: objectnav-in-view", &format!("name: {too_long}"))
    });
    let out = harnessvln(&["run", scenario.to_str().unwrap(), "--quiet"], &tmp);
    assert!(!out.status.success());
    assert!(
        text(&out.stderr).contains("too-long.yaml:4:7: name: is 300 characters long; at most 128"),
        "{}",
        text(&out.stderr)
    );
    let long = "n".repeat(128);
    let scenario = smoke_variant(&tmp, "long.yaml", |t| {
        t.replace("name: objectnav-in-view", &format!("name: {long}"))
    });
    let project = scratch_project(&tmp);
    let out = Command::new(BIN)
        .args(["run", scenario.to_str().unwrap(), "--quiet", "--json"])
        .env("HARNESSVLN_ROOT", &project)
        .current_dir(&tmp)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["episode_id"].as_str(), Some(long.as_str()));
    let run_dir = PathBuf::from(doc["run_dir"].as_str().unwrap());
    assert_eq!(run_dir.parent(), Some(project.join("runs").as_path()));
    let name = run_dir.file_name().unwrap().to_str().unwrap().to_string();
    assert!(name.len() <= 128, "{} bytes: {name}", name.len());
    assert!(run_dir.join("metrics.json").is_file());
}

/// A suite whose only episode cannot start (its agent stands inside the chair).
fn failing_suite(tmp: &Path) -> PathBuf {
    let suite = tmp.join("suite");
    std::fs::create_dir_all(&suite).unwrap();
    smoke_variant(&suite, "bad-start.yaml", |t| {
        t.replace("start: {at: [1.0, 2.5]", "start: {at: [3.5, 2.5]")
    });
    suite
}

#[test]
fn eval_fails_when_every_episode_ended_in_error() {
    let tmp = temp_dir("cli-eval-error");
    let suite = failing_suite(&tmp);
    let out = harnessvln(
        &["eval", suite.to_str().unwrap(), "--out", "out", "--quiet"],
        &tmp,
    );
    let (stdout, stderr) = (text(&out.stdout), text(&out.stderr));
    assert_eq!(out.status.code(), Some(1), "{stdout}\n{stderr}");
    assert!(
        stderr.contains("1 episode(s) ended in error: objectnav-in-view"),
        "{stderr}"
    );
    // The outputs are still written; the table has no rotation line of minus zeros.
    let table = std::fs::read_to_string(tmp.join("out/table.md")).unwrap();
    assert_eq!(stdout.trim_end().lines().next(), table.lines().next());
    assert!(!table.contains("-0") && !table.contains("(-%)"), "{table}");
    assert!(
        table.contains("Observation rotations: no steps recorded."),
        "{table}"
    );
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(tmp.join("out/summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["rotation"]["steps"], 0.0);
    assert!(!summary["rotation"]["steps"].to_string().starts_with('-'));
}

#[test]
fn eval_json_is_one_document_on_stdout() {
    let tmp = temp_dir("cli-eval-json");
    let suite = failing_suite(&tmp);
    let out = harnessvln(
        &["eval", suite.to_str().unwrap(), "--out", "out", "--json"],
        &tmp,
    );
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    let doc: Value = serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("not one JSON document ({e}):\n{}", text(&out.stdout)));
    assert_eq!(doc["errored"], serde_json::json!(["objectnav-in-view"]));
    assert_eq!(doc["episodes"], 1);
    assert_eq!(doc["summary"]["failures"]["error"], 1);
    // The human table went to stderr.
    assert!(
        text(&out.stderr).contains("| Family |"),
        "{}",
        text(&out.stderr)
    );
}

/// `/bin/sh` standing in for `harnessvln run`: writes a finished episode's metrics.json.
fn sh_runner() -> RunnerCommand {
    const SCRIPT: &str = r#"
scen="$1"; out="$3"
mkdir -p "$out"
id=$(grep '^name:' "$scen" | sed 's/name: //')
printf '{"episode_id":"%s","task_kind":"objectnav","success":1,"oracle_success":1,"spl":1.0,"ne":0.2,"oracle_ne":0.2,"path_length":2.0,"steps":5,"stopped":true,"rotation_steps":1,"trajectory":[[0,0,0]],"timing":{"total_s":0.1}}' "$id" > "$out/metrics.json"
"#;
    RunnerCommand {
        program: "/bin/sh".into(),
        args: vec!["-c".into(), SCRIPT.into(), "runner".into()],
    }
}

fn sh_suite(dir: &Path, ids: &[&str]) -> PathBuf {
    let s = dir.join("suite");
    std::fs::create_dir_all(&s).unwrap();
    for (i, id) in ids.iter().enumerate() {
        std::fs::write(
            s.join(format!("ep{i}.yaml")),
            format!("name: {id}\nworld: {{rooms: []}}\ntask: {{kind: objectnav, target: chair}}\n"),
        )
        .unwrap();
    }
    s
}

fn sh_eval(suite: &Path, out: &Path, shard: Option<Shard>) {
    run_eval(&EvalOptions {
        suite: suite.to_path_buf(),
        out: out.to_path_buf(),
        jobs: 1,
        shard,
        resume: false,
        overrides: RunOverrides::default(),
        runner: sh_runner(),
        progress: false,
        episode_timeout: harnessvln::eval::DEFAULT_EPISODE_TIMEOUT,
        prices: None,
    })
    .unwrap();
}

#[test]
fn merge_of_an_incomplete_shard_set_fails_and_lists_what_is_missing() {
    let tmp = temp_dir("cli-merge-partial");
    let suite = sh_suite(&tmp, &["ep-a", "ep-b", "ep-c", "ep-d", "ep-e"]);
    for i in 0..3 {
        sh_eval(
            &suite,
            &tmp.join(format!("shard-{i}")),
            Some(Shard { index: i, count: 3 }),
        );
    }
    // Shard 1 of 3 (ep-b, ep-e) is not given.
    let out = harnessvln(&["merge", "shard-0", "shard-2", "--out", "m"], &tmp);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("2 of the suite's 5 episodes are in no input: ep-b, ep-e"),
        "{stderr}"
    );
    assert!(!tmp.join("m/results.jsonl").exists(), "nothing written");

    let out = harnessvln(
        &[
            "merge",
            "shard-0",
            "shard-2",
            "--out",
            "m",
            "--allow-partial",
        ],
        &tmp,
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(
        text(&out.stderr).contains("missing: ep-b, ep-e"),
        "{}",
        text(&out.stderr)
    );

    let out = harnessvln(
        &["merge", "shard-0", "shard-1", "shard-2", "--out", "all"],
        &tmp,
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(text(&out.stdout).contains("merged 5 episodes"));
}

#[test]
fn merged_summary_carries_the_shards_provenance() {
    let tmp = temp_dir("cli-merge-provenance");
    let suite = sh_suite(&tmp, &["ep-a", "ep-b", "ep-c"]);
    for i in 0..2 {
        sh_eval(
            &suite,
            &tmp.join(format!("shard-{i}")),
            Some(Shard { index: i, count: 2 }),
        );
    }
    let out = harnessvln(&["merge", "shard-0", "shard-1", "--out", "m"], &tmp);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let read = |p: &str| -> Value {
        serde_json::from_str(&std::fs::read_to_string(tmp.join(p)).unwrap()).unwrap()
    };
    let shard = read("shard-0/summary.json")["provenance"].clone();
    let merged = read("m/summary.json")["provenance"].clone();
    if root().join(".git").exists() {
        assert!(shard["git_rev"].is_string(), "{shard}");
    }
    assert_eq!(merged["git_rev"], shard["git_rev"]);
    assert_eq!(merged["suite"], shard["suite"]);
    assert_eq!(
        merged["suite_episodes"],
        serde_json::json!(["ep-a", "ep-b", "ep-c"])
    );
    assert_eq!(
        merged["merged_from"],
        serde_json::json!(["shard-0", "shard-1"])
    );
}

#[test]
fn an_episode_id_too_long_for_a_file_name_still_gets_its_folder() {
    let tmp = temp_dir("cli-long-id");
    let long = format!("ep-{}", "x".repeat(300));
    let suite = sh_suite(&tmp, &[&long, "ep-short"]);
    sh_eval(&suite, &tmp.join("out"), None);
    let records = harnessvln::eval::read_results(&tmp.join("out")).unwrap();
    let ids: Vec<&str> = records.iter().map(|r| r.episode_id.as_str()).collect();
    assert_eq!(ids, ["ep-short", long.as_str()], "sorted by id");
    let dir = harnessvln::eval::episode_dir(&tmp.join("out"), &long);
    assert!(dir.join("metrics.json").is_file());
    assert!(dir.file_name().unwrap().len() <= 96);
    assert!(tmp.join("out/episodes/ep-short/metrics.json").is_file());
}

/// `bench detector` on a one-house furnished suite: NanoDet and the sensor model on the same
/// views, the measured-vs-modelled table on stdout, progress on stderr, the JSON beside it.
/// Needs the furniture library and the detector (`make furniture detector`).
#[test]
fn bench_detector_prints_the_measured_vs_modelled_table() {
    let root = root();
    if !root.join(".cache/furniture/.complete").exists() || !root.join(".cache/detector").exists() {
        eprintln!(
            "skipped: the furniture library or the detector is not set up (make furniture detector)"
        );
        return;
    }
    let tmp = temp_dir("bench-detector");
    let suite = tmp.join("suite");
    let suite_s = suite.to_str().expect("utf-8 path");
    let out = harnessvln(
        &[
            "generate",
            "--seed",
            "3",
            "--houses",
            "1",
            "--furniture",
            "library",
            "--out",
            suite_s,
        ],
        &root,
    );
    assert!(out.status.success(), "generate: {}", text(&out.stderr));
    let json = tmp.join("bench.json");
    let started = std::time::Instant::now();
    let out = harnessvln(
        &[
            "bench",
            "detector",
            suite_s,
            "--frames-per-object",
            "1",
            "--json",
            json.to_str().expect("utf-8 path"),
        ],
        &root,
    );
    let (stdout, stderr) = (text(&out.stdout), text(&out.stderr));
    assert!(out.status.success(), "bench detector: {stderr}");
    assert!(
        started.elapsed().as_secs() < 60,
        "took {:?}",
        started.elapsed()
    );
    assert!(stdout.contains("== measured vs modelled:"), "{stdout}");
    for header in [
        "class",
        "detector",
        "recall by bin",
        "precision",
        "look-alike",
        "structure FP",
        "hit score q10/50/90",
    ] {
        assert!(stdout.contains(header), "no column {header}: {stdout}");
    }
    // One row per detector for the pooled classes: NanoDet, noisy and calibrated.
    for det in ["measured", "noisy", "calibrated"] {
        assert!(
            stdout
                .lines()
                .any(|l| l.starts_with("(all)") && l.split_whitespace().nth(1) == Some(det)),
            "no (all) row for {det}: {stdout}"
        );
    }
    assert!(
        stderr.contains("frames in"),
        "no progress on stderr: {stderr}"
    );
    assert!(!stdout.contains("pybullet build time"), "{stdout}");
    let doc: Value =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("JSON");
    assert!(doc["frames"].as_u64().unwrap_or(0) >= 4, "{doc}");
    assert!(
        doc["stats"]["measured"]["all"]["fp_per_frame"].is_number(),
        "{doc}"
    );
    let _ = std::fs::remove_dir_all(&tmp);
}
