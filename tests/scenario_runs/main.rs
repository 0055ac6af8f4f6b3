//! Every scenario file under `scenarios/` is a test case, found by walking the folder (no
//! hand-kept list): each episode scenario is run for real (pybullet world, embedded Python,
//! Rhai loop, offline planner) and checked against its own `expect:` block; a `bad-*` file
//! must be refused at load with `file:line:col`; the benchmark suites' episodes (run at
//! scale by `harnessvln eval`) must load and validate.

#[path = "../common/mod.rs"]
mod common;

use std::path::Path;

use common::scenario_run::{assert_expectations, root};

/// The path below `scenarios/` (datatest gives it relative to the crate root).
fn rel(path: &Path) -> String {
    let absolute = root().join(path);
    absolute
        .strip_prefix(root().join("scenarios"))
        .unwrap_or(path)
        .display()
        .to_string()
}

fn runs_and_meets_its_expectations(path: &Path) -> datatest_stable::Result<()> {
    let rel = rel(path);
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
    if name.starts_with("bad-") {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_harnessvln"))
            .arg("run")
            .arg(path)
            .arg("--quiet")
            .output()?;
        let stderr = String::from_utf8_lossy(&out.stderr);
        let located = format!("{name}:");
        if out.status.success() || !stderr.contains(&located) {
            return Err(
                format!("{rel} should be refused at load with its location:\n{stderr}").into(),
            );
        }
        return Ok(());
    }
    let run = common::scenario_run::run_scenario(&rel, &[]);
    assert_expectations(&rel, &run);
    Ok(())
}

fn loads_and_validates(path: &Path) -> datatest_stable::Result<()> {
    harnessvln::scenario::load(path).map_err(|e| e.to_string())?;
    Ok(())
}

datatest_stable::harness! {
    { test = runs_and_meets_its_expectations, root = "scenarios", pattern = r"^(?!suites/).*\.yaml$" },
    { test = loads_and_validates, root = "scenarios/suites", pattern = r"^.*/(?!suite\.yaml$)[^/]*\.yaml$" },
}
