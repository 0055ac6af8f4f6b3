//! Whole episodes through the real binary against a loopback OpenAI-compatible server:
//! success, a malformed reply re-asked, 429 absorbed by a retry, a timeout, a refused
//! connection and a cut body. None may panic or fail the process; each outcome is in
//! events.jsonl.

use crate::common::episode::{
    RoleScript, actions, assert_ok, events, llm_planner, metrics, planner, planner_outcomes, run,
    scenario_with, transcripts,
};
use crate::common::fake_openai::{FakeOpenAi, Scripted, refused_port, temp_dir};
use harnessvln::record::DecisionLine;
use serde_json::Value;

const SMOKE: &str = "scenarios/smoke/objectnav-in-view.yaml";

/// Runs objectnav-in-view with the LLM planner against `script`; returns (run dir, events).
fn episode(
    tag: &str,
    script: RoleScript,
    timeout_s: f64,
    max_retries: u32,
    max_steps: u32,
) -> (std::path::PathBuf, Vec<DecisionLine>, FakeOpenAi) {
    let server = FakeOpenAi::start_responder(move |req| script.respond(req));
    let dir = temp_dir(tag);
    let scenario = scenario_with(
        SMOKE,
        &dir,
        llm_planner(&server.base_url(), timeout_s, max_retries),
        max_steps,
    );
    let out = dir.join("run");
    let output = run(&scenario, &out, &[]);
    assert_ok(&output);
    let ev = events(&out);
    assert!(!ev.is_empty(), "no decisions recorded in {}", out.display());
    (out, ev, server)
}

#[test]
fn full_objectnav_episode_succeeds_with_scripted_llm() {
    let (out, ev, server) = episode("llm-full", RoleScript::objectnav(), 2.0, 1, 200);
    let m = metrics(&out);
    assert_eq!(m["success"], 1, "metrics: {m}");
    assert_eq!(m["failure_category"], "success");
    let tools: Vec<String> = actions(&ev)
        .iter()
        .map(|(t, _)| t.as_str().unwrap_or("").to_string())
        .collect();
    assert_eq!(
        tools,
        [
            "ground_target",
            "navigate_to",
            "ground_target",
            "request_stop"
        ],
        "tools: {tools:?}"
    );
    for e in &ev {
        assert_eq!(planner(e)["kind"], "llm");
        assert_eq!(
            planner(e)["fallback_used"],
            false,
            "decision {}: {}",
            e.decision,
            planner(e)
        );
        assert!(planner(e)["error"].is_null());
    }
    // The last decision was verified: its planner record is the verify call.
    assert_eq!(
        ev.last().map(|e| planner(e)["role"].clone()),
        Some("verify".into())
    );
    // init + 4 plans + 1 verify, each recorded in the transcript and seen by the server.
    assert_eq!(server.requests().len(), 6);
    assert_eq!(transcripts(&out).len(), 6);
    assert!(
        server
            .requests()
            .iter()
            .all(|r| r.path == "/v1/chat/completions")
    );
}

#[test]
fn malformed_reply_is_reasked_then_recovers() {
    let script = RoleScript::objectnav().inject(
        "plan",
        vec![Scripted::ok(
            "I think I should look for the chair {not json",
        )],
    );
    let (out, ev, _server) = episode("llm-malformed", script, 2.0, 1, 200);
    let first = &planner(&ev[0]);
    assert_eq!(first["reasks"], 1, "first decision: {first}");
    assert_eq!(first["outcomes"], serde_json::json!(["ok", "ok"]));
    assert_eq!(first["fallback_used"], false);
    assert_eq!(
        ev[0].tool.as_deref(),
        Some("ground_target"),
        "the re-asked reply was used"
    );
    assert_eq!(metrics(&out)["success"], 1);
    // The re-ask carries the bad reply and the parse error back to the model.
    let t = transcripts(&out);
    let reask = t
        .iter()
        .find(|e| e["request"]["message_count"].as_u64() == Some(4))
        .expect("a re-ask in the transcript");
    assert_eq!(reask["role"], "plan");
}

#[test]
fn rate_limit_then_success_is_retried() {
    let script = RoleScript::objectnav().inject(
        "plan",
        vec![Scripted::status(429, r#"{"error": "slow down"}"#).with_header("Retry-After", "0")],
    );
    let (out, ev, server) = episode("llm-429", script, 2.0, 2, 200);
    let first = &planner(&ev[0]);
    assert_eq!(
        first["outcomes"],
        serde_json::json!(["ok"]),
        "first decision: {first}"
    );
    let attempts = first["attempts"][0].as_array().expect("attempts recorded");
    let statuses: Vec<Value> = attempts.iter().map(|a| a["status"].clone()).collect();
    assert_eq!(statuses, [Value::from(429), Value::from(200)]);
    assert_eq!(ev[0].tool.as_deref(), Some("ground_target"));
    assert_eq!(metrics(&out)["success"], 1);
    assert_eq!(
        server.requests().len(),
        7,
        "one extra request for the retry"
    );
}

#[test]
fn timeout_falls_back_to_a_safe_action() {
    let slow = Scripted::Sleep {
        ms: 1500,
        then: Box::new(Scripted::ok(&crate::common::episode::plan_reply(
            "ground_target",
            false,
        ))),
    };
    let script = RoleScript::objectnav().inject("plan", vec![slow]);
    let (out, ev, _server) = episode("llm-timeout", script, 0.3, 0, 200);
    let first = &planner(&ev[0]);
    assert_eq!(
        first["outcomes"],
        serde_json::json!(["timeout"]),
        "first decision: {first}"
    );
    assert_eq!(first["fallback_used"], true);
    assert!(first["error"].as_str().is_some_and(|e| !e.is_empty()));
    assert_eq!(
        ev[0].tool.as_deref(),
        Some("observe"),
        "the plan fallback is a fresh observation"
    );
    // The episode goes on with the scripted replies after the fallback.
    assert!(
        ev.iter()
            .skip(1)
            .any(|e| e.tool.as_deref() == Some("ground_target"))
    );
    assert!(metrics(&out)["failure_category"].is_string());
}

#[test]
fn refused_connection_ends_as_planner_unavailable_after_three_calls() {
    let dir = temp_dir("llm-refused");
    let url = format!("http://127.0.0.1:{}/v1", refused_port());
    let scenario = scenario_with(SMOKE, &dir, llm_planner(&url, 0.5, 0), 36);
    let out = dir.join("run");
    assert_ok(&run(&scenario, &out, &[]));
    let ev = events(&out);
    // init and two plans fail, then the episode ends (events.jsonl keeps one planner
    // record per decision: the init call shares decision 1 with the first plan).
    let calls: Vec<Value> = transcripts(&out)
        .iter()
        .map(|t| t["record"]["outcome"].clone())
        .collect();
    assert_eq!(calls, vec![Value::from("connect_error"); 3]);
    let outcomes = planner_outcomes(&ev);
    assert!(
        outcomes.iter().all(|o| o == "connect_error"),
        "outcomes: {outcomes:?}"
    );
    assert!(ev.iter().all(|e| planner(e)["fallback_used"] == true));
    let last = ev.last().expect("decisions");
    assert_eq!(last.terminal_reason.as_deref(), Some("planner_unavailable"));
    assert_eq!(planner(last)["failed_in_a_row"], 3);
    let m = metrics(&out);
    assert_eq!(m["success"], 0);
    assert_eq!(m["failure_category"], "planner_unavailable", "metrics: {m}");
    assert!(
        m["planner_error"]
            .as_str()
            .is_some_and(|e| e.contains("cannot connect")),
        "metrics: {m}"
    );
}

#[test]
fn truncated_body_is_a_body_error_then_fallback() {
    let cut = Scripted::Truncated {
        declared_len: 4000,
        body: r#"{"choices": [{"message": {"content": "{\"todo_upd"#.into(),
    };
    let script = RoleScript::objectnav().inject("plan", vec![cut]);
    let (out, ev, _server) = episode("llm-truncated", script, 1.0, 0, 200);
    let first = &planner(&ev[0]);
    assert_eq!(
        first["outcomes"],
        serde_json::json!(["body_error"]),
        "first decision: {first}"
    );
    assert_eq!(first["fallback_used"], true);
    assert_eq!(ev[0].tool.as_deref(), Some("observe"));
    assert!(metrics(&out)["failure_category"].is_string());
}

/// Every file under `dir`, recursively.
fn files_under(dir: &std::path::Path) -> Vec<std::path::PathBuf> {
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

#[test]
fn api_key_reaches_the_server_but_no_file_of_the_run() {
    const SENTINEL: &str = "sk-SENTINEL-7f3a9c2e41-do-not-log";
    let script = RoleScript::objectnav();
    let server = FakeOpenAi::start_responder(move |req| script.respond(req));
    let dir = temp_dir("llm-key");
    let mut planner = llm_planner(&server.base_url(), 2.0, 1);
    planner.as_object_mut().map(|p| p.remove("api_key_env"));
    let scenario = scenario_with(SMOKE, &dir, planner, 200);
    let out = dir.join("run");
    let output = crate::common::episode::harnessvln()
        .env("HVLN_SENTINEL_KEY", SENTINEL)
        .arg("run")
        .arg(&scenario)
        .arg("--out")
        .arg(&out)
        .args(["--quiet", "--api-key-env", "HVLN_SENTINEL_KEY"])
        .output()
        .expect("spawn harnessvln");
    assert_ok(&output);
    let requests = server.requests();
    assert!(!requests.is_empty());
    for r in &requests {
        assert_eq!(
            r.header("authorization"),
            Some(format!("Bearer {SENTINEL}").as_str())
        );
    }
    let files = files_under(&out);
    assert!(
        files.iter().any(|f| f.ends_with("transcripts.jsonl"))
            && files.iter().any(|f| f.ends_with("run.json"))
    );
    for f in &files {
        let bytes = std::fs::read(f).expect("read run file");
        assert!(
            !bytes
                .windows(SENTINEL.len())
                .any(|w| w == SENTINEL.as_bytes()),
            "{} contains the API key",
            f.display()
        );
    }
    for stream in [&output.stdout, &output.stderr] {
        assert!(
            !String::from_utf8_lossy(stream).contains(SENTINEL),
            "the key was printed"
        );
    }
    // The run records the variable's name, which is not a secret.
    let run_json = std::fs::read_to_string(out.join("scenario.yaml")).unwrap_or_default();
    assert!(!run_json.contains(SENTINEL));
}

/// Metrics without wall-clock fields.
/// Metrics without what a replay changes by design: timing, and usage (a replay makes no
/// calls; it counts them as replayed).
fn untimed(mut m: Value) -> Value {
    if let Some(o) = m.as_object_mut() {
        o.remove("timing");
        o.remove("usage");
    }
    m
}

#[test]
fn replay_of_a_loopback_run_repeats_actions_and_metrics_without_network() {
    // A recorded run with a re-ask and a retry in it, so replay covers more than the happy path.
    let script = RoleScript::objectnav().inject(
        "plan",
        vec![
            Scripted::ok("no json here"),
            Scripted::status(503, "busy").with_header("Retry-After", "0"),
        ],
    );
    let (recorded, ev, server) = episode("llm-record", script, 2.0, 2, 200);
    drop(server);
    let dir = temp_dir("llm-replay");
    let out = dir.join("run");
    let output = run(
        &recorded.join("scenario.yaml"),
        &out,
        &[
            "--planner",
            "replay",
            "--from",
            recorded.to_str().expect("utf-8 path"),
        ],
    );
    assert_ok(&output);
    let replayed = events(&out);
    assert_eq!(
        actions(&replayed),
        actions(&ev),
        "replayed tool/args sequence differs"
    );
    assert_eq!(untimed(metrics(&out)), untimed(metrics(&recorded)));
    assert_eq!(
        metrics(&out)["usage"]["replayed_calls"],
        metrics(&recorded)["usage"]["calls"],
        "every recorded call is replayed"
    );
    assert_eq!(metrics(&out)["usage"]["calls"], 0, "a replay sends nothing");
    assert!(
        replayed
            .iter()
            .all(|e| planner(e)["kind"] == "llm" || planner(e)["kind"] == "replay")
    );
    let run_json: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("run.json")).expect("run.json"))
            .expect("json");
    assert_eq!(run_json["planner"]["kind"], "replay");
}

/// The verify prompt's text as the loopback server received it.
fn verify_prompt(server: &FakeOpenAi) -> String {
    server
        .requests()
        .iter()
        .flat_map(|r| {
            let body = r.json();
            body["messages"]
                .as_array()
                .cloned()
                .unwrap_or_default()
                .into_iter()
                .map(|m| crate::common::episode::message_text(&m))
                .collect::<Vec<_>>()
        })
        .find(|t| t.contains("Localization:"))
        .unwrap_or_default()
}

#[test]
fn the_verify_prompt_asks_for_boxes_in_the_scale_the_harness_reads() {
    for (scale, want, not) in [
        (None, "normalized [0,1000] scale", "in pixels"),
        (Some("pixels"), "in pixels of the image", "[0,1000]"),
    ] {
        let script = RoleScript::objectnav();
        let server = FakeOpenAi::start_responder(move |req| script.respond(req));
        let dir = temp_dir("llm-bbox-scale");
        let mut spec = llm_planner(&server.base_url(), 2.0, 1);
        if let Some(s) = scale {
            spec["roles"] = serde_json::json!({"verify": {"bbox_scale": s}});
        }
        let scenario = scenario_with(SMOKE, &dir, spec, 200);
        let out = dir.join("run");
        assert_ok(&run(&scenario, &out, &[]));
        let text = verify_prompt(&server);
        assert!(text.contains(want), "{scale:?}: want `{want}` in\n{text}");
        assert!(!text.contains(not), "{scale:?}: `{not}` in\n{text}");
    }
}

#[test]
fn a_replay_runs_under_the_recorded_step_cap_unless_a_flag_says_otherwise() {
    // Recorded under a step cap given as a flag only (the scenario says 200): it binds.
    let script = RoleScript::objectnav();
    let server = FakeOpenAi::start_responder(move |req| script.respond(req));
    let dir = temp_dir("llm-replay-cap");
    let scenario = scenario_with(SMOKE, &dir, llm_planner(&server.base_url(), 2.0, 1), 200);
    let recorded = dir.join("run");
    assert_ok(&run(&scenario, &recorded, &["--max-steps", "12"]));
    drop(server);
    let recorded_events = events(&recorded);
    let from = recorded.to_str().expect("utf-8 path");

    // Without the flag the replay takes the recorded cap: the same decisions and metrics.
    let same = dir.join("same");
    let output = run(&scenario, &same, &["--planner", "replay", "--from", from]);
    assert_ok(&output);
    assert_eq!(actions(&events(&same)), actions(&recorded_events));
    assert_eq!(untimed(metrics(&same)), untimed(metrics(&recorded)));
    let run_json: Value =
        serde_json::from_str(&std::fs::read_to_string(same.join("run.json")).expect("run.json"))
            .expect("json");
    assert_eq!(run_json["max_steps"], 12);
    assert!(
        !String::from_utf8_lossy(&output.stderr).contains("decisions may part"),
        "no notice without a differing flag"
    );
    let compared = crate::common::episode::harnessvln()
        .arg("compare")
        .arg(&recorded)
        .arg(&same)
        .output()
        .expect("compare");
    let said = String::from_utf8_lossy(&compared.stdout);
    assert!(said.contains("same decisions"), "{said}");

    // A flag that differs is applied, and said.
    let other = dir.join("other");
    let output = run(
        &scenario,
        &other,
        &["--planner", "replay", "--from", from, "--max-steps", "200"],
    );
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("replaying with --max-steps 200; recorded 12: decisions may part"),
        "{stderr}"
    );
    let run_json: Value =
        serde_json::from_str(&std::fs::read_to_string(other.join("run.json")).expect("run.json"))
            .expect("json");
    assert_eq!(run_json["max_steps"], 200);
}
