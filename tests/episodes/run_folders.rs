//! Run folders are never clobbered: `--out` refuses a folder that is not a run folder (and
//! deletes nothing in it), refuses an existing run unless `--force`, and runs started at the
//! same moment without `--out` get folders of their own.

use std::path::{Path, PathBuf};
use std::process::Stdio;

use crate::common::episode::{PROJECT, assert_ok, harnessvln, read_jsonl, run};
use crate::common::fake_openai::temp_dir;

const SCENARIO: &str = "scenarios/smoke/objectnav-in-view.yaml";

fn scenario() -> PathBuf {
    Path::new(PROJECT).join(SCENARIO)
}

/// Every file under `dir` with its bytes, sorted.
fn snapshot(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut files = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else {
                let bytes = std::fs::read(&path).unwrap();
                files.push((path, bytes));
            }
        }
    }
    files.sort();
    files
}

#[test]
fn out_refuses_a_folder_that_is_not_a_run_folder_and_deletes_nothing() {
    let dir = temp_dir("foreign-out").join("my-project");
    // What the old run deleted or overwrote: frames/, dashboard/, viewer.html, the logs.
    for (rel, text) in [
        ("frames/holiday.jpg", "a photo"),
        ("dashboard/slides.png", "slides"),
        ("viewer.html", "<html>my viewer</html>"),
        ("events.jsonl", "my own log\n"),
        ("transcripts.jsonl", "my notes\n"),
        ("thesis.tex", "\\chapter{One}"),
    ] {
        let path = dir.join(rel);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, text).unwrap();
    }
    let before = snapshot(&dir);
    for extra in [&[][..], &["--force"][..]] {
        let output = run(&scenario(), &dir, extra);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success(), "{extra:?}: {stderr}");
        assert!(stderr.contains("is not a run folder"), "{stderr}");
        assert!(
            stderr.contains(&dir.display().to_string()),
            "the folder is named: {stderr}"
        );
        assert_eq!(snapshot(&dir), before, "{extra:?}: the folder changed");
    }
}

#[test]
fn out_refuses_an_existing_run_unless_forced_which_replaces_it() {
    let out = temp_dir("rerun-out").join("run");
    assert_ok(&run(&scenario(), &out, &["--max-steps", "8"]));
    let first = snapshot(&out);
    let output = run(&scenario(), &out, &["--max-steps", "8"]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success(), "{stderr}");
    assert!(stderr.contains("--force"), "{stderr}");
    assert_eq!(snapshot(&out), first, "the refused run changed the folder");

    // --force clears the old run: nothing of it survives that the new run does not write.
    std::fs::create_dir_all(out.join("dashboard")).unwrap();
    std::fs::write(out.join("dashboard/step-0099.png"), "old").unwrap();
    assert_ok(&run(&scenario(), &out, &["--max-steps", "8", "--force"]));
    assert!(!out.join("dashboard").exists());
    let run_json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(run_json["max_steps"], 8);
    assert!(out.join("metrics.json").is_file());
}

/// A project root whose `runs/` is private to the test: scripts, tools and the venv are the
/// project's (the binary finds all of them under `HARNESSVLN_ROOT`).
fn private_root(dir: &Path) -> PathBuf {
    let root = dir.join("root");
    std::fs::create_dir_all(&root).unwrap();
    for name in ["scripts", "python_tools", ".venv"] {
        std::os::unix::fs::symlink(Path::new(PROJECT).join(name), root.join(name)).unwrap();
    }
    root
}

#[test]
fn runs_started_at_the_same_moment_get_folders_of_their_own() {
    const RUNS: usize = 4;
    let root = private_root(&temp_dir("concurrent-ids"));
    // Started together, well within one second: the old second-resolution id was shared.
    let children: Vec<_> = (0..RUNS)
        .map(|_| {
            harnessvln()
                .env("HARNESSVLN_ROOT", &root)
                .args(["run", SCENARIO, "--quiet", "--max-steps", "8"])
                .stdout(Stdio::null())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap()
        })
        .collect();
    for child in children {
        let output = child.wait_with_output().unwrap();
        assert!(
            output.status.success(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
    }
    let folders: Vec<PathBuf> = std::fs::read_dir(root.join("runs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    assert_eq!(folders.len(), RUNS, "{folders:?}");
    for folder in &folders {
        // One episode per folder: decisions 1, 2, 3... once each, and run.json names it.
        let decisions: Vec<u64> = read_jsonl(&folder.join("events.jsonl"))
            .iter()
            .map(|e| e["decision"].as_u64().unwrap())
            .collect();
        let expected: Vec<u64> = (1..=decisions.len() as u64).collect();
        assert_eq!(decisions, expected, "{}", folder.display());
        let run_json: serde_json::Value =
            serde_json::from_slice(&std::fs::read(folder.join("run.json")).unwrap()).unwrap();
        assert_eq!(
            run_json["run_id"].as_str(),
            folder.file_name().and_then(|n| n.to_str())
        );
    }
}
