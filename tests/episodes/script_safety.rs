//! Rhai limits: a planner script that loops forever, recurses without end or builds a huge
//! string ends its decision with a located error; the episode is recorded as failed
//! (failure_category "error", with the error), and `run` exits 1 printing it.

use crate::common::episode::{assert_episode_error, events, metrics, run, scenario_with};
use crate::common::fake_openai::temp_dir;
use serde_json::Value;

/// A planner whose `init` answers normally and whose `plan` runs `body`.
fn planner_script(body: &str) -> String {
    format!(
        "// test planner\nfn plan(role, ctx) {{\n    if role == \"init\" {{ return #{{ todos: [] }}; }}\n{body}\n}}\n\nfn deep(n) {{ deep(n + 1) }}\n"
    )
}

/// Runs objectnav-in-view with `script` as its planner; returns the script path, the
/// script_error detail and the metrics.
fn run_with_planner(tag: &str, body: &str) -> (String, String, Value) {
    let (path, detail, m, _) = run_with_planner_timed(tag, body, 120);
    (path, detail, m)
}

/// As `run_with_planner`, within `limit_s` seconds; also returns the run's stderr.
fn run_with_planner_timed(tag: &str, body: &str, limit_s: u64) -> (String, String, Value, String) {
    let dir = temp_dir(tag);
    let script = dir.join("runaway.rhai");
    std::fs::write(&script, planner_script(body)).expect("write planner");
    let planner = serde_json::json!({"kind": "heuristic", "script": script.display().to_string()});
    let scenario = scenario_with("scenarios/smoke/objectnav-in-view.yaml", &dir, planner, 200);
    let out = dir.join("run");
    let started = std::time::Instant::now();
    let output = run(&scenario, &out, &[]);
    let recorded = assert_episode_error(&output, &out);
    assert!(
        started.elapsed().as_secs() < limit_s,
        "the limit must end the decision promptly (took {:?})",
        started.elapsed()
    );
    let ev = events(&out);
    let detail = ev
        .iter()
        .flat_map(|e| e.events.clone())
        .find(|x| x.kind == "script_error")
        .and_then(|x| x.detail)
        .unwrap_or_else(|| panic!("no script_error event in {}", out.display()));
    assert_eq!(
        recorded, detail,
        "metrics.json error is the script_error event's"
    );
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    (script.display().to_string(), detail, metrics(&out), stderr)
}

#[test]
fn infinite_loop_hits_the_operation_limit_with_file_and_line() {
    let (path, detail, m) = run_with_planner("rhai-loop", "    let i = 0;\n    loop { i += 1; }");
    assert_eq!(m["failure_category"], "error", "metrics: {m}");
    assert_eq!(m["success"], 0);
    // The loop statement is on line 5 of the planner file.
    assert!(
        detail.contains(&format!("{path}:5:")),
        "detail must name {path}:5: {detail}"
    );
    assert!(
        detail.to_lowercase().contains("too many operations"),
        "{detail}"
    );
}

#[test]
fn deep_recursion_hits_the_call_depth_limit() {
    let (path, detail, m) = run_with_planner("rhai-recursion", "    deep(0)");
    assert_eq!(m["failure_category"], "error", "metrics: {m}");
    assert!(
        detail.contains(&path),
        "detail must name the planner file: {detail}"
    );
    assert!(detail.to_lowercase().contains("stack overflow"), "{detail}");
}

#[test]
fn huge_string_hits_the_size_limit() {
    let (path, detail, m) = run_with_planner(
        "rhai-string",
        "    let s = \"xxxxxxxx\";\n    loop { s += s; }",
    );
    assert_eq!(m["failure_category"], "error", "metrics: {m}");
    assert!(
        detail.contains(&format!("{path}:5:")),
        "detail must name {path}:5: {detail}"
    );
    assert!(detail.to_lowercase().contains("too large"), "{detail}");
}

/// Bodies the operation limit let run until `--timeout` (each operation copies or prints a
/// large value): they end within the per-call time limit, as a located script_error.
#[test]
fn slow_loops_end_at_the_script_time_limit() {
    let cases = [
        (
            "rhai-push",
            "    let a = [];\n    loop { a.push(a.len()); }",
        ),
        ("rhai-nest", "    let a = [];\n    loop { a = [a]; }"),
        (
            "rhai-debug",
            "    let s = \"x\";\n    while s.len() < 524288 { s += s; }\n    loop { debug(s); }",
        ),
    ];
    for (tag, body) in cases {
        let (path, detail, m, stderr) = run_with_planner_timed(tag, body, 60);
        assert_eq!(m["failure_category"], "error", "{tag}: metrics: {m}");
        assert!(detail.contains(&path), "{tag}: names the planner: {detail}");
        assert!(
            detail.contains("script ran past its 10 s time limit"),
            "{tag}: {detail}"
        );
        // print/debug output is bounded (64 KiB per run, plus the run's own lines).
        assert!(
            stderr.len() < 256 * 1024,
            "{tag}: {} bytes of stderr",
            stderr.len()
        );
    }
}

/// `run` exited 0 when the episode ended in `script_error` and never printed the error: it
/// now exits 1, with the error (as metrics.json records it) on stderr.
#[test]
fn a_script_error_makes_run_exit_1_and_print_the_error() {
    let (_, detail, m, stderr) =
        run_with_planner_timed("rhai-throw", "    throw \"no plan today\";", 120);
    assert_eq!(m["error"], detail.as_str(), "{m}");
    assert!(detail.contains("no plan today"), "{detail}");
    assert!(stderr.contains("no plan today"), "{stderr}");
}
