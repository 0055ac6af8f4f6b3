//! Orchestration mechanics of `eval` against a small real runner program (`/bin/sh` writing a
//! metrics.json the way `harnessvln run` does): worker processes, atomic episode folders,
//! results.jsonl, shards, merge conflicts, runner failures, and kill-then-resume. The same
//! mechanics against the real `harnessvln run` are in eval_e2e.rs.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use harnessvln::eval::{
    Completeness, DEFAULT_EPISODE_TIMEOUT, EpisodeRecord, EvalError, EvalOptions, RunOverrides,
    RunnerCommand, Shard, Suite, merge, read_results, run_eval,
};

/// Reads `# metrics: success ne steps stopped` from the scenario and writes metrics.json.
/// `$1` scenario, `$3` out dir (after `--out`), then forwarded flags.
const RUNNER: &str = r#"
scen="$1"; out="$3"
line=$(grep '^# metrics:' "$scen")
set -- $line
mkdir -p "$out"
sleep "${EVAL_TEST_DELAY:-0}"
id=$(grep '^name:' "$scen" | sed 's/name: //')
printf '{"episode_id":"%s","task_kind":"objectnav","success":%s,"oracle_success":%s,"spl":0.5,"ne":%s,"oracle_ne":0.1,"path_length":4.0,"steps":%s,"ndtw":null,"sdtw":null,"stopped":%s,"rotation_steps":8,"trajectory":[[0,0,0]],"timing":{"render_s":0.1,"python_s":0.1,"planner_s":0.1,"harness_s":0.01,"total_s":0.5}}' \
  "$id" "$3" "$3" "$4" "$5" "$6" > "$out/metrics.tmp"
mv "$out/metrics.tmp" "$out/metrics.json"
"#;

fn runner() -> RunnerCommand {
    RunnerCommand {
        program: "/bin/sh".into(),
        args: vec!["-c".into(), RUNNER.into(), "runner".into()],
    }
}

fn tempdir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("harnessvln-evalrun-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A suite folder of `n` tiny scenarios; episode i succeeds when i is even.
fn suite(dir: &Path, n: usize) -> PathBuf {
    let s = dir.join("suite");
    std::fs::create_dir_all(&s).unwrap();
    for i in 0..n {
        let (success, stopped) = if i % 2 == 0 {
            ("true", "true")
        } else {
            ("false", "false")
        };
        let text = format!(
            "# metrics: {success} {ne} {steps} {stopped}\nname: ep-{i:02}\nworld: {{rooms: [{{name: a, type: hallway, min: [0, 0], max: [3, 3]}}]}}\nagent: {{start: {{at: [1, 1], yaw: 0}}}}\ntask: {{kind: objectnav, target: chair}}\n",
            ne = 0.5 + i as f64,
            steps = 10 * (i + 1),
        );
        std::fs::write(s.join(format!("ep-{i:02}.yaml")), text).unwrap();
    }
    s
}

fn options(suite: &Path, out: &Path, jobs: usize) -> EvalOptions {
    EvalOptions {
        suite: suite.to_path_buf(),
        out: out.to_path_buf(),
        jobs,
        shard: None,
        resume: false,
        overrides: RunOverrides::default(),
        runner: runner(),
        progress: false,
        episode_timeout: DEFAULT_EPISODE_TIMEOUT,
        prices: None,
    }
}

fn comparable(records: &[EpisodeRecord]) -> Vec<serde_json::Value> {
    records.iter().map(EpisodeRecord::comparable).collect()
}

#[test]
fn jobs_run_every_episode_once_with_atomic_folders() {
    let tmp = tempdir("jobs");
    let s = suite(&tmp, 6);
    let outcome = run_eval(&options(&s, &tmp.join("out"), 3)).unwrap();
    assert_eq!(outcome.records.len(), 6);
    assert_eq!(outcome.ran, 6);
    let ids: Vec<&str> = outcome
        .records
        .iter()
        .map(|r| r.episode_id.as_str())
        .collect();
    assert_eq!(ids, ["ep-00", "ep-01", "ep-02", "ep-03", "ep-04", "ep-05"]);
    assert_eq!(read_results(&tmp.join("out")).unwrap().len(), 6);
    let lines = std::fs::read_to_string(tmp.join("out/results.jsonl")).unwrap();
    assert_eq!(lines.lines().count(), 6);
    assert_eq!(outcome.summary.summary.num_episodes, 6);
    assert!((outcome.summary.summary.mean.success - 0.5).abs() < 1e-12);
    // Odd episodes did not stop and did not use up the budget.
    assert_eq!(outcome.summary.failures.get("never_stopped"), Some(&3));
    let leftovers: Vec<_> = std::fs::read_dir(tmp.join("out/episodes"))
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().starts_with('.'))
        .collect();
    assert!(leftovers.is_empty(), "partial folders left behind");
    for f in ["summary.json", "table.md", "table.csv"] {
        assert!(tmp.join("out").join(f).is_file(), "{f}");
    }
    // A second eval into the same folder without --resume is refused.
    assert!(matches!(
        run_eval(&options(&s, &tmp.join("out"), 1)),
        Err(EvalError::Invalid(_))
    ));
}

#[test]
fn shards_partition_the_suite_and_merge_back() {
    let tmp = tempdir("shards");
    let s = suite(&tmp, 7);
    let all = Suite::load(&s).unwrap();
    let mut seen: Vec<String> = Vec::new();
    for i in 0..3 {
        let slice = all.shard(Some(Shard { index: i, count: 3 }));
        for e in &slice {
            assert!(!seen.contains(&e.id), "{} in two shards", e.id);
            seen.push(e.id.clone());
        }
    }
    seen.sort();
    let mut ids: Vec<String> = all.entries.iter().map(|e| e.id.clone()).collect();
    ids.sort();
    assert_eq!(seen, ids);

    let whole = run_eval(&options(&s, &tmp.join("whole"), 2)).unwrap();
    let mut dirs = Vec::new();
    for i in 0..2 {
        let mut o = options(&s, &tmp.join(format!("shard{i}")), 1);
        o.shard = Some(Shard { index: i, count: 2 });
        run_eval(&o).unwrap();
        dirs.push(tmp.join(format!("shard{i}")));
    }
    // Overlapping inputs with identical results are fine (counted as duplicates).
    dirs.push(tmp.join("shard0"));
    let merged = merge(&dirs, &tmp.join("merged"), Completeness::Required).unwrap();
    assert_eq!(merged.duplicates, 4);
    assert_eq!(comparable(&merged.records), comparable(&whole.records));
    assert_eq!(
        std::fs::read_to_string(tmp.join("merged/table.md")).unwrap(),
        std::fs::read_to_string(tmp.join("whole/table.md")).unwrap()
    );
    assert!(tmp.join("merged/episodes/ep-03/metrics.json").is_file());
}

#[test]
fn merge_refuses_conflicting_duplicates() {
    let tmp = tempdir("conflict");
    let s = suite(&tmp, 2);
    run_eval(&options(&s, &tmp.join("a"), 1)).unwrap();
    // Same episode ids, different outcome for ep-01.
    let text = std::fs::read_to_string(s.join("ep-01.yaml")).unwrap();
    std::fs::write(
        s.join("ep-01.yaml"),
        text.replace("# metrics: false", "# metrics: true"),
    )
    .unwrap();
    run_eval(&options(&s, &tmp.join("b"), 1)).unwrap();
    let err = merge(
        &[tmp.join("a"), tmp.join("b")],
        &tmp.join("m"),
        Completeness::Required,
    )
    .unwrap_err();
    match err {
        EvalError::MergeConflict { episode, .. } => assert_eq!(episode, "ep-01"),
        other => panic!("expected a conflict, got {other}"),
    }
}

#[test]
fn a_runner_that_cannot_run_is_an_error_episode() {
    let tmp = tempdir("error");
    let s = suite(&tmp, 2);
    let mut o = options(&s, &tmp.join("out"), 2);
    o.runner = RunnerCommand {
        program: "/bin/sh".into(),
        args: vec![
            "-c".into(),
            "echo 'Python not found: libpython3.11' >&2; exit 3".into(),
            "runner".into(),
        ],
    };
    let outcome = run_eval(&o).unwrap();
    assert_eq!(outcome.records.len(), 2);
    for r in &outcome.records {
        assert_eq!(r.failure_category, "error");
        let e = r.error.as_deref().unwrap_or_default();
        assert!(
            e.contains("exit status 3") && e.contains("Python not found"),
            "{e}"
        );
    }
    assert_eq!(outcome.summary.failures.get("error"), Some(&2));
    // Errors are retried on resume; a fixed runner then succeeds.
    let mut fixed = options(&s, &tmp.join("out"), 1);
    fixed.resume = true;
    let outcome = run_eval(&fixed).unwrap();
    assert_eq!(outcome.ran, 2);
    assert!(
        outcome
            .records
            .iter()
            .all(|r| r.failure_category != "error")
    );
}

#[test]
fn a_hung_episode_is_killed_at_the_time_limit_and_recorded_as_an_error() {
    let tmp = tempdir("timeout");
    let s = suite(&tmp, 2);
    let mut o = options(&s, &tmp.join("out"), 2);
    o.runner = RunnerCommand {
        program: "/bin/sh".into(),
        args: vec![
            "-c".into(),
            "echo 'rendering...' >&2; sleep 30".into(),
            "runner".into(),
        ],
    };
    o.episode_timeout = Duration::from_secs(1);
    let started = Instant::now();
    let outcome = run_eval(&o).unwrap();
    assert!(
        started.elapsed() < Duration::from_secs(20),
        "the hung runners were waited for"
    );
    assert_eq!(outcome.records.len(), 2);
    for r in &outcome.records {
        assert_eq!(r.failure_category, "error");
        let e = r.error.as_deref().unwrap_or_default();
        assert!(
            e.contains("time limit of 1 s") && e.contains("rendering..."),
            "{e}"
        );
    }
    let litter: Vec<_> = std::fs::read_dir(tmp.join("out").join("episodes"))
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().to_string())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(litter.is_empty(), "{litter:?}");
}

#[cfg(target_os = "linux")]
#[test]
fn killing_the_eval_kills_its_running_workers() {
    let tmp = tempdir("orphans");
    let s = suite(&tmp, 2);
    let out = tmp.join("out");
    let pids = tmp.join("pids");
    std::fs::create_dir_all(&pids).unwrap();
    // Each runner records its pid, then becomes a real `harnessvln run` that lasts about a
    // minute: its LLM endpoint is dead, so it falls back and walks a 3000-step budget.
    let scenario =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/smoke/objectnav-in-view.yaml");
    let script = format!(
        "echo $$ > {}/$$; exec {} run {} --planner llm --base-url http://127.0.0.1:1/v1 --max-steps 3000 --out \"$3\" --quiet",
        pids.display(),
        env!("CARGO_BIN_EXE_harnessvln"),
        scenario.display()
    );
    let mut child = spawn_child_eval(&s, &out, ("EVAL_CHILD_RUNNER", &script));
    let t0 = Instant::now();
    let started = || std::fs::read_dir(&pids).map(|d| d.count()).unwrap_or(0);
    while started() < 2 {
        assert!(
            t0.elapsed() < Duration::from_secs(30),
            "runners never started"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    // Let them get past interpreter start-up into the episode.
    std::thread::sleep(Duration::from_secs(2));
    child.kill().unwrap();
    child.wait().unwrap();
    let alive = |pid: &str| {
        // A dead child of a dead parent is reaped by init; /proc/<pid> then disappears.
        std::fs::read_to_string(format!("/proc/{pid}/stat"))
            .is_ok_and(|stat| !stat.contains(") Z "))
    };
    let ids: Vec<String> = std::fs::read_dir(&pids)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    let t1 = Instant::now();
    while ids.iter().any(|p| alive(p)) {
        assert!(
            t1.elapsed() < Duration::from_secs(10),
            "workers outlived the killed eval: {ids:?}"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
}

#[test]
fn a_missing_runner_program_is_reported() {
    let tmp = tempdir("spawn");
    let s = suite(&tmp, 1);
    let mut o = options(&s, &tmp.join("out"), 1);
    o.runner = RunnerCommand {
        program: tmp.join("no-such-runner"),
        args: vec![],
    };
    assert!(matches!(run_eval(&o), Err(EvalError::Spawn { .. })));
}

/// The eval process of the kill test, run when the parent re-executes this test binary.
#[test]
#[ignore = "helper process of kill_midway_then_resume_*; needs EVAL_CHILD_SUITE/EVAL_CHILD_OUT"]
fn child_eval_process() {
    let suite = std::env::var("EVAL_CHILD_SUITE").expect("EVAL_CHILD_SUITE");
    let out = std::env::var("EVAL_CHILD_OUT").expect("EVAL_CHILD_OUT");
    let mut o = options(Path::new(&suite), Path::new(&out), 2);
    o.resume = std::env::var("EVAL_CHILD_RESUME").is_ok();
    if let Ok(script) = std::env::var("EVAL_CHILD_RUNNER") {
        o.runner = RunnerCommand {
            program: "/bin/sh".into(),
            args: vec!["-c".into(), script, "runner".into()],
        };
    }
    run_eval(&o).unwrap();
}

/// This test binary re-run as `child_eval_process`: an eval in its own process, to be killed.
fn spawn_child_eval(suite: &Path, out: &Path, env: (&str, &str)) -> std::process::Child {
    Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "runner::child_eval_process",
            "--ignored",
            "--nocapture",
            "--test-threads",
            "1",
        ])
        .env("EVAL_CHILD_SUITE", suite)
        .env("EVAL_CHILD_OUT", out)
        .env(env.0, env.1)
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap()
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

#[test]
fn kill_midway_then_resume_gives_every_episode_once_with_the_same_result() {
    let tmp = tempdir("kill");
    let s = suite(&tmp, 8);
    let reference = run_eval(&options(&s, &tmp.join("reference"), 2)).unwrap();

    let out = tmp.join("killed");
    let mut child = spawn_child_eval(&s, &out, ("EVAL_TEST_DELAY", "0.4"));
    let t0 = Instant::now();
    while finished(&out) < 2 {
        assert!(
            t0.elapsed() < Duration::from_secs(60),
            "child eval made no progress"
        );
        assert!(
            child.try_wait().unwrap().is_none(),
            "child eval ended before it was killed"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let done_at_kill = finished(&out);
    assert!(done_at_kill < 8, "the kill came too late to test anything");

    let mut o = options(&s, &out, 2);
    o.resume = true;
    let resumed = run_eval(&o).unwrap();
    assert_eq!(
        resumed.skipped, done_at_kill,
        "finished episodes must not be redone"
    );
    assert_eq!(resumed.records.len(), 8);
    let lines = std::fs::read_to_string(out.join("results.jsonl")).unwrap();
    let mut ids: Vec<String> = lines
        .lines()
        .map(|l| {
            serde_json::from_str::<serde_json::Value>(l).unwrap()["episode_id"]
                .as_str()
                .unwrap()
                .to_string()
        })
        .collect();
    assert_eq!(ids.len(), 8);
    ids.dedup();
    assert_eq!(ids.len(), 8, "an episode appears twice in results.jsonl");
    assert_eq!(comparable(&resumed.records), comparable(&reference.records));
}
