//! The LLM boundary against hostile endpoints, through the real binary: a server echoing
//! the API key in every encoding leaves no trace of it in the run folder; a 401 ends the
//! episode at once and a silent server after three bounded calls, both as
//! `planner_unavailable` with the last error in events.jsonl and metrics.json.

use crate::common::episode::{
    RoleScript, harnessvln, metrics, read_jsonl, scenario_with, transcripts,
};
use crate::common::fake_openai::{FakeOpenAi, Scripted, key_encodings, temp_dir};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const SMOKE: &str = "scenarios/smoke/objectnav-in-view.yaml";

/// Every character class an encoding changes: `-`, `_`, `.`, `~`, `/`, `+`, `=`.
const KEY: &str = "sk-SENTINEL_7f3a/9c+2e41=do.not~log";
const KEY_VAR: &str = "HVLN_GUARD_KEY";

/// A planner section with only the endpoint: every limit at its default.
fn default_planner(base_url: &str) -> Value {
    json!({"kind": "llm", "base_url": base_url, "model": "fake-model", "api_key_env": KEY_VAR})
}

/// Runs `cmd`, killing it and failing the test if it outlives `limit` (a hang, not a
/// slow machine: limits are several times the expected time). Returns the wall time.
fn run_bounded(mut cmd: Command, limit: Duration) -> (Output, Duration) {
    let started = Instant::now();
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn harnessvln");
    loop {
        if child.try_wait().expect("wait").is_some() {
            break;
        }
        if started.elapsed() > limit {
            let _ = child.kill();
            let out = child.wait_with_output().expect("output");
            panic!(
                "still running after {limit:?}; stderr:\n{}",
                String::from_utf8_lossy(&out.stderr)
            );
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    let took = started.elapsed();
    let out = child.wait_with_output().expect("output");
    assert!(
        out.status.success(),
        "harnessvln failed ({:?})\nstderr:\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    (out, took)
}

/// `harnessvln run SCENARIO --out OUT --quiet --api-key-env KEY_VAR EXTRA...` with the key set.
fn run_cmd(scenario: &Path, out: &Path, extra: &[&str]) -> Command {
    let mut c = harnessvln();
    c.env(KEY_VAR, KEY)
        .arg("run")
        .arg(scenario)
        .arg("--out")
        .arg(out)
        .args(["--quiet", "--api-key-env", KEY_VAR])
        .args(extra);
    c
}

fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let p = entry.path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p);
            }
        }
    }
    out
}

fn strings_in(v: &Value, out: &mut Vec<String>) {
    match v {
        Value::String(s) => out.push(s.clone()),
        Value::Array(items) => items.iter().for_each(|i| strings_in(i, out)),
        Value::Object(map) => {
            for (k, v) in map {
                out.push(k.clone());
                strings_in(v, out);
            }
        }
        _ => {}
    }
}

/// No file under `dir` holds the key in any encoding, neither in its bytes nor in the
/// strings a JSON reader decodes from it (`\u` escapes in the file itself).
fn assert_no_key_in(dir: &Path, streams: &[&[u8]]) {
    let needles = key_encodings(KEY);
    let files = files_under(dir);
    assert!(files.iter().any(|f| f.ends_with("events.jsonl")));
    for f in &files {
        let bytes = std::fs::read(f).expect("read run file");
        let text = String::from_utf8_lossy(&bytes);
        let mut decoded = Vec::new();
        for line in std::iter::once(text.as_ref()).chain(text.lines()) {
            if let Ok(v) = serde_json::from_str::<Value>(line) {
                strings_in(&v, &mut decoded);
            }
        }
        for n in &needles {
            assert!(!text.contains(n.as_str()), "{} holds `{n}`", f.display());
            assert!(
                !decoded.iter().any(|s| s.contains(n.as_str())),
                "{} decodes to `{n}`",
                f.display()
            );
        }
    }
    for s in streams {
        let text = String::from_utf8_lossy(s);
        for n in &needles {
            assert!(!text.contains(n.as_str()), "printed `{n}`");
        }
    }
}

/// events.jsonl as plain JSON: these tests look into the planner record, which is free-form.
fn events(run: &Path) -> Vec<Value> {
    read_jsonl(&run.join("events.jsonl"))
}

fn terminal_event(ev: &[Value]) -> Value {
    let last = ev.last().expect("decisions recorded").clone();
    assert_eq!(last["terminal"], true, "{last}");
    assert_eq!(last["terminal_reason"], "planner_unavailable", "{last}");
    last["events"]
        .as_array()
        .and_then(|e| e.iter().find(|e| e["kind"] == "planner_unavailable"))
        .cloned()
        .unwrap_or_else(|| panic!("no planner_unavailable event in {last}"))
}

#[test]
fn echoed_key_in_any_encoding_reaches_no_file_of_the_run() {
    // Every reply echoes the key: an error body (retried), an error object in a 200, then
    // completions whose content carries the echo before the scripted JSON.
    let script = RoleScript::objectnav().inject(
        "plan",
        vec![
            Scripted::EchoKey {
                status: 500,
                content: None,
            },
            Scripted::EchoKey {
                status: 200,
                content: None,
            },
        ],
    );
    let server = FakeOpenAi::start_responder(move |req| match script.respond(req) {
        Scripted::Reply {
            status: 200, body, ..
        } => {
            let v: Value = serde_json::from_str(&body).unwrap_or(Value::Null);
            Scripted::EchoKey {
                status: 200,
                content: v["choices"][0]["message"]["content"]
                    .as_str()
                    .map(str::to_string),
            }
        }
        other => other,
    });
    let dir = temp_dir("guard-echo");
    let planner = json!({"kind": "llm", "base_url": server.base_url(), "model": "fake-model",
                         "timeout_s": 2.0, "max_retries": 1});
    let scenario = scenario_with(SMOKE, &dir, planner, 200);
    let out = dir.join("run");
    let (output, _) = run_bounded(run_cmd(&scenario, &out, &[]), Duration::from_secs(120));
    // The viewer is built from the run folder too.
    let report = harnessvln()
        .arg("report")
        .arg(&out)
        .output()
        .expect("report");
    assert!(report.status.success(), "{report:?}");
    assert!(out.join("viewer.html").exists());

    let requests = server.requests();
    assert!(requests.len() >= 5, "{} requests", requests.len());
    assert!(
        requests
            .iter()
            .all(|r| r.header("authorization") == Some(format!("Bearer {KEY}").as_str()))
    );
    // The echoes were recorded, redacted: the 500 and the error object among them.
    let t = transcripts(&out);
    let text = serde_json::to_string(&t).expect("json");
    assert!(text.matches("[redacted]").count() >= 20, "{text}");
    assert!(t.iter().any(|e| e["record"]["outcome"] == "bad_response"));
    let ev = events(&out);
    assert!(ev.iter().any(|e| {
        e["planner"]["reply"]
            .as_str()
            .is_some_and(|r| r.contains("key echo: [redacted]"))
    }));
    // The replies after the echo were still used.
    assert!(ev.iter().any(|e| e["tool"] == "ground_target"));
    assert_no_key_in(&out, &[&output.stdout, &output.stderr, &report.stdout]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn unauthorized_ends_the_episode_at_once_and_replays_the_same() {
    let server = FakeOpenAi::start_responder(|_| Scripted::EchoKey {
        status: 401,
        content: None,
    });
    let dir = temp_dir("guard-401");
    let scenario = scenario_with(SMOKE, &dir, default_planner(&server.base_url()), 500);
    let out = dir.join("run");
    let (output, took) = run_bounded(run_cmd(&scenario, &out, &[]), Duration::from_secs(60));
    eprintln!("401 episode: {:.2} s", took.as_secs_f64());
    assert_eq!(
        server.requests().len(),
        1,
        "a 401 is neither retried nor re-asked"
    );
    let ev = events(&out);
    assert_eq!(ev.len(), 1, "ends in the first decision (the init call)");
    let event = terminal_event(&ev);
    assert_eq!(event["final_failure"], true);
    assert_eq!(event["failed_calls"], 1);
    let detail = event["detail"].as_str().unwrap_or("");
    assert!(
        detail.contains("HTTP 401") && detail.contains("[redacted]"),
        "{detail}"
    );
    assert_eq!(ev[0]["planner"]["outcomes"], json!(["http_error"]));
    let m = metrics(&out);
    assert_eq!(m["failure_category"], "planner_unavailable", "{m}");
    assert_eq!(m["terminal_reason"], "planner_unavailable");
    assert_eq!(m["planner_error"].as_str(), Some(detail));
    assert_eq!(m["steps"], 0);
    assert_no_key_in(&out, &[&output.stdout, &output.stderr]);

    // The replay gives up at the same call, without network.
    drop(server);
    let replayed = dir.join("replay");
    let mut c = harnessvln();
    c.arg("run")
        .arg(out.join("scenario.yaml"))
        .arg("--out")
        .arg(&replayed)
        .args(["--quiet", "--planner", "replay", "--from"])
        .arg(&out);
    run_bounded(c, Duration::from_secs(60));
    let rm = metrics(&replayed);
    assert_eq!(rm["failure_category"], "planner_unavailable", "{rm}");
    assert_eq!(events(&replayed).len(), 1);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The acceptance case, with every limit at its default: three calls of at most 60 s each.
#[test]
fn silent_endpoint_ends_a_500_step_episode_with_default_limits() {
    let server = FakeOpenAi::start_responder(|_| Scripted::Silent);
    let dir = temp_dir("guard-silent");
    let scenario = scenario_with(SMOKE, &dir, default_planner(&server.base_url()), 500);
    let out = dir.join("run");
    let (_, took) = run_bounded(run_cmd(&scenario, &out, &[]), Duration::from_secs(360));
    eprintln!(
        "silent endpoint, default limits: {:.1} s",
        took.as_secs_f64()
    );
    let ev = events(&out);
    let event = terminal_event(&ev);
    assert_eq!(event["failed_calls"], 3);
    assert_eq!(event["final_failure"], false);
    let records: Vec<Value> = transcripts(&out)
        .into_iter()
        .map(|t| t["record"].clone())
        .collect();
    assert_eq!(records.len(), 3, "three calls, then the episode ends");
    for r in &records {
        assert_eq!(r["outcome"], "timeout", "{r}");
        // 4 attempts of 14.125 s plus 3.5 s of waits: within the 60 s call budget.
        assert_eq!(r["attempts"].as_array().map(Vec::len), Some(4), "{r}");
        let ms = r["latency_ms"].as_u64().unwrap_or(u64::MAX);
        assert!((55_000..=61_000).contains(&ms), "call took {ms} ms");
    }
    let m = metrics(&out);
    assert_eq!(m["failure_category"], "planner_unavailable", "{m}");
    assert!(
        m["planner_error"]
            .as_str()
            .is_some_and(|e| e.contains("no reply") && e.contains("within 14.125 s")),
        "{m}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--llm-timeout` and `--llm-max-failures` override the scenario's planner section.
#[test]
fn flags_bound_each_call_and_the_failures_in_a_row() {
    let server = FakeOpenAi::start_responder(|_| Scripted::Silent);
    let dir = temp_dir("guard-flags");
    let mut planner = default_planner(&server.base_url());
    planner["call_timeout_s"] = json!(30.0);
    planner["max_consecutive_failures"] = json!(5);
    let scenario = scenario_with(SMOKE, &dir, planner, 500);
    let out = dir.join("run");
    let cmd = run_cmd(
        &scenario,
        &out,
        &["--llm-timeout", "1.5", "--llm-max-failures", "2"],
    );
    let (_, took) = run_bounded(cmd, Duration::from_secs(60));
    eprintln!(
        "silent endpoint, 1.5 s x 2 calls: {:.1} s",
        took.as_secs_f64()
    );
    let records = transcripts(&out);
    assert_eq!(records.len(), 2);
    for t in &records {
        let ms = t["record"]["latency_ms"].as_u64().unwrap_or(u64::MAX);
        assert!(ms <= 1_700, "call took {ms} ms with a 1.5 s budget");
    }
    assert_eq!(terminal_event(&events(&out))["failed_calls"], 2);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_bad_limit_is_refused_before_the_episode() {
    let dir = temp_dir("guard-bad-flag");
    let scenario = scenario_with(SMOKE, &dir, default_planner("http://127.0.0.1:9/v1"), 10);
    for (flag, value) in [("--llm-timeout", "0"), ("--llm-max-failures", "0")] {
        let out = harnessvln()
            .arg("run")
            .arg(&scenario)
            .arg("--out")
            .arg(dir.join("run"))
            .args([flag, value])
            .output()
            .expect("spawn");
        assert!(!out.status.success());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(flag), "{err}");
    }
    let mut planner = default_planner("http://127.0.0.1:9/v1");
    planner["max_consecutive_failures"] = json!(0);
    let scenario = scenario_with(SMOKE, &dir, planner, 10);
    let out = harnessvln()
        .arg("run")
        .arg(&scenario)
        .arg("--out")
        .arg(dir.join("run"))
        .output()
        .expect("spawn");
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("max_consecutive_failures"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
