//! Helpers shared by the scenario tests: run the real binary on a scenario and read back
//! the run folder it wrote.

use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::Value;

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

pub struct RunResult {
    pub dir: PathBuf,
    pub metrics: Value,
    pub events: Vec<harnessvln::record::DecisionLine>,
    pub stderr: String,
}

pub fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("harnessvln-test-{}-{}", name, std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// `harnessvln run SCENARIO --out DIR --quiet EXTRA...`, asserting it exits 0.
pub fn run_scenario(rel: &str, extra: &[&str]) -> RunResult {
    let name = Path::new(rel)
        .file_stem()
        .unwrap()
        .to_string_lossy()
        .to_string();
    let dir = temp_dir(&name).join("run");
    let out = Command::new(env!("CARGO_BIN_EXE_harnessvln"))
        .arg("run")
        .arg(root().join("scenarios").join(rel))
        .arg("--out")
        .arg(&dir)
        .arg("--quiet")
        .args(extra)
        .output()
        .expect("spawn harnessvln");
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(
        out.status.success(),
        "harnessvln run {rel} failed:\n{stderr}\n{}",
        String::from_utf8_lossy(&out.stdout)
    );
    let metrics: Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("metrics.json")).expect("metrics.json"),
    )
    .expect("metrics json");
    let events = harnessvln::score::read_events(&dir.join("events.jsonl")).expect("events.jsonl");
    RunResult {
        dir,
        metrics,
        events,
        stderr,
    }
}

/// Check the scenario's own `expect:` block against the run.
pub fn assert_expectations(rel: &str, run: &RunResult) {
    let scenario =
        harnessvln::scenario::load(root().join("scenarios").join(rel)).expect("scenario loads");
    let failures =
        harnessvln::score::check_expectations(&scenario.expect, &run.metrics, &run.events);
    assert!(
        failures.is_empty(),
        "{rel}: {}\nrun folder: {}\nmetrics: {}",
        failures.join("; "),
        run.dir.display(),
        serde_json::to_string_pretty(&run.metrics["failure_category"]).unwrap_or_default()
    );
}

/// Copy a folder tree (e.g. scripts/, to run an episode with an edited loop).
pub fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let target = to.join(entry.file_name());
        if entry.file_type().unwrap().is_dir() {
            copy_dir(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), target).unwrap();
        }
    }
}
