//! End-to-end evaluation against the real episode runner (`harnessvln run`) and the real
//! `harnessvln eval` CLI (about two minutes in a debug build).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use harnessvln::bench::generate;
use harnessvln::eval::{EpisodeRecord, EvalOptions, RunOverrides, RunnerCommand, run_eval};

const BIN: &str = env!("CARGO_BIN_EXE_harnessvln");

fn tempdir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("harnessvln-e2e-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Up to `n` runnable smoke scenarios (not the deliberately broken `bad-*` ones, which end
/// in `error` and so make `eval` exit 1) copied into a fresh suite folder.
fn smoke_suite(dir: &Path, n: usize) -> PathBuf {
    let smoke = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/smoke");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&smoke)
        .unwrap_or_else(|e| {
            panic!("scenarios/smoke is missing ({e}); the lead's smoke scenarios are needed")
        })
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .filter(|p| {
            !p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with("bad-"))
        })
        .collect();
    files.sort();
    assert!(
        !files.is_empty(),
        "no smoke scenarios in {}",
        smoke.display()
    );
    let suite = dir.join("suite");
    std::fs::create_dir_all(&suite).unwrap();
    for f in files.iter().take(n) {
        std::fs::copy(f, suite.join(f.file_name().unwrap())).unwrap();
    }
    suite
}

fn comparable(records: &[EpisodeRecord]) -> Vec<serde_json::Value> {
    records.iter().map(EpisodeRecord::comparable).collect()
}

fn finished(out: &Path) -> usize {
    std::fs::read_dir(out.join("episodes"))
        .map(|d| {
            d.filter_map(|e| e.ok())
                .filter(|e| !e.file_name().to_string_lossy().starts_with('.'))
                .count()
        })
        .unwrap_or(0)
}

fn real_runner() -> RunnerCommand {
    RunnerCommand {
        program: BIN.into(),
        args: vec!["run".into()],
    }
}

#[test]
fn generated_episodes_run_for_real() {
    let tmp = tempdir("generated");
    generate(11, 1, &tmp.join("gen")).unwrap();
    let outcome = run_eval(&EvalOptions {
        suite: tmp.join("gen"),
        out: tmp.join("out"),
        jobs: 2,
        shard: None,
        resume: false,
        overrides: RunOverrides {
            max_steps: Some(120),
            ..RunOverrides::default()
        },
        runner: real_runner(),
        progress: false,
        episode_timeout: harnessvln::eval::DEFAULT_EPISODE_TIMEOUT,
        prices: None,
    })
    .unwrap();
    assert_eq!(outcome.records.len(), 4);
    for r in &outcome.records {
        assert_ne!(
            r.failure_category, "error",
            "{}: {:?}",
            r.episode_id, r.error
        );
        assert!(r.metrics.get("steps").is_some());
    }
}

#[test]
fn cli_eval_killed_midway_resumes_without_redoing_or_losing_episodes() {
    let tmp = tempdir("kill");
    let suite = smoke_suite(&tmp, 4);
    let reference = tmp.join("reference");
    let status = Command::new(BIN)
        .arg("eval")
        .arg(&suite)
        .arg("--out")
        .arg(&reference)
        .args(["--jobs", "2", "--quiet"])
        .stdout(Stdio::null())
        .status()
        .unwrap();
    assert!(status.success());
    let total = finished(&reference);

    let out = tmp.join("killed");
    let mut child = Command::new(BIN)
        .arg("eval")
        .arg(&suite)
        .arg("--out")
        .arg(&out)
        .args(["--jobs", "1", "--quiet"])
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    while finished(&out) < 1 {
        assert!(
            t0.elapsed() < Duration::from_secs(600),
            "eval made no progress"
        );
        assert!(
            child.try_wait().unwrap().is_none(),
            "eval ended before it was killed"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let done_at_kill = finished(&out);
    assert!(
        done_at_kill < total,
        "the kill came too late to test anything"
    );

    let status = Command::new(BIN)
        .arg("eval")
        .arg(&suite)
        .arg("--out")
        .arg(&out)
        .args(["--jobs", "2", "--resume", "--quiet"])
        .stdout(Stdio::null())
        .status()
        .unwrap();
    assert!(status.success());
    let a = harnessvln::eval::read_results(&reference).unwrap();
    let b = harnessvln::eval::read_results(&out).unwrap();
    let lines = std::fs::read_to_string(out.join("results.jsonl")).unwrap();
    assert_eq!(
        lines.lines().count(),
        total,
        "every episode exactly once in results.jsonl"
    );
    assert_eq!(comparable(&a), comparable(&b));
}

/// `run` exits 1 when its episode ends in a script error; `eval` decides by the worker's
/// metrics.json, so the episode is still a recorded failure (category `error`, with the
/// script's message) beside the episode that ran normally, and nothing is lost.
#[test]
fn an_episode_ending_in_a_script_error_is_a_recorded_failure_of_the_eval() {
    let tmp = tempdir("script-error");
    let suite = tmp.join("suite");
    std::fs::create_dir_all(&suite).unwrap();
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/smoke/objectnav-in-view.yaml");
    let text = std::fs::read_to_string(&base).unwrap();
    let script = tmp.join("throws.rhai");
    std::fs::write(
        &script,
        "fn plan(role, ctx) {\n    if role == \"init\" { return #{ todos: [] }; }\n    throw \"no plan today\";\n}\n",
    )
    .unwrap();
    let erroring = text
        .replace("name: objectnav-in-view", "name: throws")
        .replace(
            "planner: {kind: heuristic}",
            &format!("planner: {{kind: heuristic, script: {}}}", script.display()),
        );
    assert_ne!(erroring, text);
    std::fs::write(suite.join("throws.yaml"), erroring).unwrap();
    std::fs::write(suite.join("fine.yaml"), text).unwrap();
    let out = tmp.join("out");
    let status = Command::new(BIN)
        .arg("eval")
        .arg(&suite)
        .arg("--out")
        .arg(&out)
        .args(["--quiet", "--max-steps", "24"])
        .stdout(Stdio::null())
        .status()
        .unwrap();
    assert_eq!(
        status.code(),
        Some(1),
        "an eval with an errored episode exits 1"
    );
    let results = std::fs::read_to_string(out.join("results.jsonl")).unwrap();
    let records: Vec<serde_json::Value> = results
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(records.len(), 2, "{results}");
    let throws = records
        .iter()
        .find(|r| r["episode_id"] == "throws")
        .unwrap_or_else(|| panic!("{results}"));
    assert_eq!(throws["failure_category"], "error", "{throws}");
    assert!(
        throws["error"]
            .as_str()
            .is_some_and(|e| e.contains("no plan today")),
        "{throws}"
    );
    // Its own record, not the supervisor's crash record.
    let folder = out.join("episodes/throws");
    assert!(folder.join("events.jsonl").is_file());
    assert!(!folder.join("eval-runner-stderr.txt").exists());
    let fine = records
        .iter()
        .find(|r| r["episode_id"] == "objectnav-in-view")
        .unwrap_or_else(|| panic!("{results}"));
    assert_ne!(fine["failure_category"], "error", "{fine}");
    let _ = std::fs::remove_dir_all(&tmp);
}
