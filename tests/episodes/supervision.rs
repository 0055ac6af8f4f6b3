//! `harnessvln run` supervises its episode: a user tool that hangs gets `tool_timeout` and the
//! episode goes on; one that ends the process (`os._exit`, a segfault) or a run past
//! `--timeout` still leaves metrics.json (failure_category `error`, the reason, the last
//! decision) and a one-line message, with a non-zero exit.

use std::time::{Duration, Instant};

use serde_json::Value;

use super::hostile::{Call, scenario};
use crate::common::episode::{assert_ok, events, failure_detail, metrics, run};
use crate::common::fake_openai::temp_dir;
use harnessvln::record::DecisionLine;

fn failure_type(line: &DecisionLine) -> &str {
    line.failure_type().unwrap_or("")
}

#[test]
fn a_hung_tool_gets_tool_timeout_and_the_episode_goes_on() {
    let dir = temp_dir("hung-tool");
    let calls: [Call; 4] = [
        ("hostile", "spin"),
        ("hostile", "sleep"),
        ("hostile", "swallow"),
        ("spin", "-"),
    ];
    let scenario = scenario(&dir, 1.0, &calls, 36);
    let out = dir.join("run");
    let started = Instant::now();
    let output = run(&scenario, &out, &[]);
    assert_ok(&output);
    // Three Python calls of 1 s each and a Rhai one of 1 ms, plus the episode itself.
    assert!(
        started.elapsed() < Duration::from_secs(90),
        "{:?}",
        started.elapsed()
    );
    let ev = events(&out);
    for (line, (tool, how)) in ev.iter().zip(calls) {
        assert_eq!(line.tool.as_deref(), Some(tool), "{line}");
        assert_eq!(failure_type(line), "tool_timeout", "{how}: {line}");
        let detail = failure_detail(line);
        assert!(detail.contains("time limit"), "{detail}");
    }
    assert!(failure_detail(&ev[0]).contains("limit of 1 s"));
    // The episode went on to its step budget.
    let last = ev.last().unwrap();
    assert!(ev.len() > calls.len(), "{} decisions", ev.len());
    assert_eq!(
        last.terminal_reason.as_deref(),
        Some("step_budget"),
        "{last}"
    );
    assert_ne!(metrics(&out)["failure_category"], "error");
}

/// Runs the episode whose second decision calls `hostile` with `how`; returns the exit
/// code, stderr and metrics.json.
fn crashing_run(tag: &str, how: &'static str, extra: &[&str]) -> (Option<i32>, String, Value) {
    let dir = temp_dir(tag);
    let scenario = scenario(&dir, 600.0, &[("hostile", "ok"), ("hostile", how)], 36);
    let out = dir.join("run");
    let output = run(&scenario, &out, extra);
    let stderr = String::from_utf8_lossy(&output.stderr).to_string();
    let m = metrics(&out);
    assert_eq!(m["failure_category"], "error", "{m}\n{stderr}");
    assert_eq!(m["episode_id"], "hostile-tools", "{m}");
    assert_eq!(m["success"], false, "{m}");
    // The message says what happened and where it is recorded, on one line.
    let line = stderr
        .lines()
        .find(|l| l.contains("episode worker"))
        .unwrap_or_else(|| panic!("no message in {stderr}"));
    assert!(
        line.contains(&out.join("metrics.json").display().to_string()),
        "{line}"
    );
    (output.status.code(), line.to_string(), m)
}

#[test]
fn a_tool_calling_os_exit_leaves_an_error_record_and_a_message() {
    let (code, line, m) = crashing_run("os-exit-tool", "exit", &[]);
    assert_eq!(code, Some(3));
    assert_eq!(m["reason"], "exit status 3", "{m}");
    // Decision 1 (the harmless call) was recorded; the process died in decision 2.
    assert_eq!(m["last_decision"], 1, "{m}");
    assert!(line.contains("exit status 3 after decision 1"), "{line}");
}

#[test]
fn a_segfaulting_tool_leaves_an_error_record_and_a_message() {
    let (code, line, m) = crashing_run("segfault-tool", "segfault", &[]);
    assert_eq!(code, Some(128 + 11));
    assert_eq!(m["reason"], "killed by signal SIGSEGV", "{m}");
    assert_eq!(m["last_decision"], 1, "{m}");
    assert!(line.contains("SIGSEGV"), "{line}");
}

#[test]
fn the_run_time_limit_kills_the_episode_and_records_why() {
    let started = Instant::now();
    // The tool may sleep for 600 s; the run may take 20 (start-up and the first decision
    // fit in that even on a loaded machine).
    let (code, line, m) = crashing_run("run-timeout", "sleep", &["--timeout", "20"]);
    assert!(
        started.elapsed() < Duration::from_secs(80),
        "{:?}",
        started.elapsed()
    );
    assert_eq!(code, Some(124));
    assert_eq!(
        m["reason"], "exceeded the time limit of 20 s and was killed",
        "{m}"
    );
    assert_eq!(m["last_decision"], 1, "{m}");
    assert!(line.contains("time limit of 20 s"), "{line}");
}
