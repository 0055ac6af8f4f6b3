//! `harnessvln run --watch`: a changed script is reloaded between decisions; a script that
//! does not compile is reported with file:line:col and the last good one keeps running.

use crate::common::episode::{harnessvln, read_jsonl};
use crate::common::fake_openai::temp_dir;
use crate::common::worlds::closed_room_scenario;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::Stdio;
use std::time::{Duration, Instant};

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("mkdir");
    for entry in std::fs::read_dir(from).expect("read scripts dir") {
        let entry = entry.expect("entry");
        let target = to.join(entry.file_name());
        if entry.path().is_dir() {
            copy_dir(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), &target).expect("copy script");
        }
    }
}

/// Polls until `cond` holds or `timeout` passes.
fn wait_for(what: &str, timeout: Duration, mut cond: impl FnMut() -> bool) {
    let start = Instant::now();
    while !cond() {
        assert!(start.elapsed() < timeout, "timed out waiting for {what}");
        std::thread::sleep(Duration::from_millis(100));
    }
}

fn logged(events_path: &Path, text: &str) -> Vec<u64> {
    read_jsonl(events_path)
        .iter()
        .filter(|e| {
            e["events"].as_array().is_some_and(|ev| {
                ev.iter()
                    .any(|x| x["kind"] == "script_log" && x["detail"] == text)
            })
        })
        .filter_map(|e| e["decision"].as_u64())
        .collect()
}

/// Writes `text` and makes sure the mtime moves even on a coarse-grained filesystem.
fn rewrite(path: &PathBuf, text: &str) {
    let before = std::fs::metadata(path).and_then(|m| m.modified()).ok();
    loop {
        std::fs::write(path, text).expect("rewrite script");
        if std::fs::metadata(path).and_then(|m| m.modified()).ok() != before {
            return;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

#[test]
fn watch_reloads_good_scripts_and_keeps_the_last_good_one() {
    let dir = temp_dir("hot-reload");
    let scripts = dir.join("scripts");
    copy_dir(
        &Path::new(crate::common::episode::PROJECT).join("scripts"),
        &scripts,
    );
    let scenario = closed_room_scenario(&dir, "hot-reload", "{kind: heuristic}", 400);
    let out = dir.join("run");
    let stderr_path = dir.join("stderr.txt");
    let stderr = std::fs::File::create(&stderr_path).expect("stderr file");
    let mut child = harnessvln()
        .arg("run")
        .arg(&scenario)
        .arg("--out")
        .arg(&out)
        .arg("--watch")
        .arg("--quiet")
        .arg("--scripts")
        .arg(&scripts)
        .stdout(Stdio::null())
        .stderr(Stdio::from(stderr))
        .spawn()
        .expect("spawn harnessvln");
    let events_path = out.join("events.jsonl");
    let loop_path = scripts.join("loop.rhai");
    let original = std::fs::read_to_string(&loop_path).expect("read loop.rhai");
    assert!(
        original.contains("    h.update(feedback);"),
        "loop.rhai changed shape; update this test"
    );

    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        wait_for("the first decision", Duration::from_secs(120), || {
            !read_jsonl(&events_path).is_empty()
        });
        assert!(logged(&events_path, "v2").is_empty());

        // A good edit: every later decision logs "v2".
        let v2 = original.replace(
            "    h.update(feedback);",
            "    h.log(\"v2\");\n    h.update(feedback);",
        );
        rewrite(&loop_path, &v2);
        wait_for(
            "a decision by the reloaded loop",
            Duration::from_secs(120),
            || !logged(&events_path, "v2").is_empty(),
        );

        // A broken edit: reported with file:line:col, the v2 loop keeps deciding.
        let broken = v2.replace(
            "    let checked = h.validate(proposal);",
            "    let checked = h.validate(proposal;",
        );
        assert_ne!(broken, v2);
        let broken_line = broken
            .lines()
            .position(|l| l.contains("h.validate(proposal;"))
            .map(|i| i + 1)
            .expect("line");
        rewrite(&loop_path, &broken);
        let mut err = String::new();
        wait_for(
            "the compile error on stderr",
            Duration::from_secs(120),
            || {
                err.clear();
                let _ =
                    std::fs::File::open(&stderr_path).and_then(|mut f| f.read_to_string(&mut err));
                err.contains("keeping the last good one")
            },
        );
        let loc = format!("loop.rhai:{broken_line}:");
        let line = err
            .lines()
            .find(|l| l.contains("keeping the last good one"))
            .unwrap_or("");
        assert!(
            line.contains(&loc),
            "stderr must locate the error at {loc}<col>: {line}"
        );
        let col = line
            .split(&loc)
            .nth(1)
            .and_then(|rest| rest.split(':').next())
            .unwrap_or("");
        assert!(col.parse::<u32>().is_ok(), "column missing in: {line}");
        let seen = logged(&events_path, "v2").len();
        wait_for(
            "decisions after the broken save",
            Duration::from_secs(120),
            || logged(&events_path, "v2").len() >= seen + 2,
        );
        // No decision failed because of the broken file.
        let script_errors = read_jsonl(&events_path)
            .iter()
            .filter(|e| {
                e["events"]
                    .as_array()
                    .is_some_and(|ev| ev.iter().any(|x| x["kind"] == "script_error"))
            })
            .count();
        assert_eq!(script_errors, 0);
    }));
    let _ = child.kill();
    let _ = child.wait();
    if let Err(panic) = result {
        std::panic::resume_unwind(panic);
    }
}
