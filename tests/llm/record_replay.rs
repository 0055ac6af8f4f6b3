//! Transcripts, replay, the API-key guarantee and the image budget, over loopback HTTP.

use crate::common::fake_openai::{FakeOpenAi, Scripted, refused_port, temp_dir};
use harnessvln::jpeg::jpeg_data_url;
use harnessvln::planner::transcript::read_transcript;
use harnessvln::planner::{
    CallOutcome, CallSource, ChatBackend, ChatRequest, ContentPart, ImageSlot, LlmClient,
    LlmConfig, LlmError, ReplayPlanner, RequestBudget, Role, RoleTable, Transcript, enforce,
    fallback_for, plan_with_reask, select_history,
};
use harnessvln::state::ContextConfig;
use std::collections::BTreeMap;
use std::path::Path;

const PLAN_OK: &str = r#"{"todo_updates": [], "action": "navigate to left", "stop": false}"#;
const VERIFY_OK: &str = r#"{"analysis": "a sofa", "decision": "STOP", "target_view": "forward", "bbox_2d": [100, 200, 300, 400]}"#;
const SENTINEL_VAR: &str = "HARNESSVLN_TEST_SENTINEL_KEY";

fn config(base_url: String) -> LlmConfig {
    LlmConfig {
        base_url,
        model: "fake-model".into(),
        api_key_env: None,
        timeout_s: 0.2,
        max_retries: 1,
        backoff_base_ms: 2,
        backoff_max_ms: 20,
        reask_limit: 1,
        native_tools: false,
        roles: RoleTable::default(),
        ..LlmConfig::default()
    }
}

fn frame(shade: u8) -> String {
    let rgb: Vec<u8> = (0..16 * 12 * 3)
        .map(|i| shade.wrapping_add((i % 7) as u8))
        .collect();
    jpeg_data_url(&rgb, 16, 12, 0).expect("jpeg")
}

fn request(role: Role, text: &str, shade: u8) -> ChatRequest {
    ChatRequest::new(
        role,
        RoleTable::default().get(role),
        "system prompt",
        vec![
            ContentPart::Text { text: text.into() },
            ContentPart::Image {
                data_url: frame(shade),
                caption: Some("[forward]".into()),
                slot: ImageSlot::Current,
            },
        ],
    )
}

/// A small recorded "episode": plan (malformed then fixed), verify, then a failed call.
fn record_run(dir: &Path, key_var: Option<&str>) -> Vec<Option<serde_json::Value>> {
    let server = FakeOpenAi::start(vec![
        Scripted::ok("let me think... no json"),
        Scripted::ok(PLAN_OK),
        Scripted::EchoAuth500,
        Scripted::ok(VERIFY_OK),
    ]);
    let mut cfg = config(server.base_url());
    cfg.api_key_env = key_var.map(str::to_string);
    let mut client = LlmClient::new(cfg).expect("client");
    let mut transcript = Transcript::in_run_dir(dir).expect("transcript");
    let mut values = Vec::new();
    for req in [
        request(Role::Plan, "step 1", 10),
        request(Role::Verify, "target: sofa", 20),
    ] {
        let out = plan_with_reask(
            &mut client,
            &req,
            1,
            Some(fallback_for(req.role)),
            Some(&mut transcript),
        );
        assert!(out.transcript_error.is_none());
        values.push(out.value);
    }
    drop(server);
    // The server is gone: this call fails and the failure is recorded too.
    let mut gone =
        LlmClient::new(config(format!("http://127.0.0.1:{}/v1", refused_port()))).expect("client");
    let out = plan_with_reask(
        &mut gone,
        &request(Role::Plan, "step 2", 30),
        1,
        Some(fallback_for(Role::Plan)),
        Some(&mut transcript),
    );
    assert!(out.fallback_used);
    values.push(out.value);
    values
}

#[test]
fn transcript_has_one_line_per_call_including_failures() {
    let dir = temp_dir("transcript");
    let values = record_run(&dir, None);
    assert_eq!(
        values[0].as_ref().map(|v| v["action"].clone()),
        Some("navigate to left".into())
    );
    assert_eq!(
        values[1].as_ref().map(|v| v["decision"].clone()),
        Some("STOP".into())
    );
    let entries = read_transcript(&dir.join("transcripts.jsonl")).expect("read");
    assert_eq!(
        entries.len(),
        4,
        "bad plan, re-asked plan, verify (after a 500), refused plan"
    );
    assert_eq!(
        entries.iter().map(|e| e.call).collect::<Vec<_>>(),
        vec![0, 1, 2, 3]
    );
    assert_eq!(entries[0].request.image_count, 1);
    assert_eq!(entries[0].request.image_hashes.len(), 1);
    assert!(
        entries[0]
            .request
            .text_parts
            .contains(&"step 1".to_string())
    );
    assert_eq!(
        entries[1].request.message_count, 4,
        "the re-ask carries the bad reply and the error"
    );
    assert_eq!(entries[2].record.attempts.len(), 2, "500 then 200");
    assert_eq!(entries[3].record.outcome, CallOutcome::ConnectError);
    assert_eq!(entries[3].record.attempts.len(), 2);
    // Reopening continues the numbering.
    let t = Transcript::in_run_dir(&dir).expect("reopen");
    assert_eq!(t.calls_written(), 4);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn replay_answers_identically_by_hash_then_by_order() {
    let dir = temp_dir("replay");
    let live = record_run(&dir, None);
    let mut replay = ReplayPlanner::from_run_dir(&dir).expect("load");
    assert_eq!(replay.len(), 4);
    assert_eq!(replay.model(), "fake-model");
    let mut replayed = Vec::new();
    for req in [
        request(Role::Plan, "step 1", 10),
        request(Role::Verify, "target: sofa", 20),
        request(Role::Plan, "step 2", 30),
    ] {
        let out = plan_with_reask(&mut replay, &req, 1, Some(fallback_for(req.role)), None);
        replayed.push(out.value);
    }
    assert_eq!(replayed, live, "identical decisions without network");
    assert_eq!(replay.report().by_hash, 4);
    assert_eq!(replay.report().by_order, 0);

    // A changed prompt no longer matches by hash; call order answers and says so.
    let mut replay = ReplayPlanner::from_run_dir(&dir).expect("load");
    let out = plan_with_reask(
        &mut replay,
        &request(Role::Verify, "target: SOFA (edited prompt)", 20),
        1,
        None,
        None,
    );
    assert_eq!(
        out.value.as_ref().map(|v| v["decision"].clone()),
        Some("STOP".into())
    );
    assert_eq!(out.records[0].source, CallSource::ReplayOrder);
    // A call the run never made is an error, not a panic.
    let fail = replay
        .complete(&request(Role::Verify, "again", 1))
        .expect_err("no second verify");
    assert!(matches!(fail.error, LlmError::Replay(_)));
    assert!(
        fail.error.to_string().contains("no recorded verify call"),
        "{}",
        fail.error
    );
    assert_eq!(replay.report().missing, 1);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn replay_of_a_missing_or_corrupt_transcript_is_an_error() {
    let dir = temp_dir("replay-missing");
    assert!(ReplayPlanner::from_run_dir(&dir).is_err());
    std::fs::write(dir.join("transcripts.jsonl"), "{not json}\n").expect("write");
    let err = ReplayPlanner::from_run_dir(&dir).expect_err("corrupt");
    assert!(err.to_string().contains("line 1"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The key guarantee needs a process environment holding the sentinel. Setting variables
/// in-process is `unsafe` (forbidden here), so the parent re-runs this test binary with
/// the variable set and the child does the work.
#[test]
fn api_key_reaches_the_server_but_no_record() {
    let exe = std::env::current_exe().expect("test binary path");
    let sentinel = format!(
        "sk-sentinel-{}-{}",
        std::process::id(),
        std::time::UNIX_EPOCH
            .elapsed()
            .map(|d| d.as_nanos())
            .unwrap_or(0)
    );
    let out = std::process::Command::new(exe)
        .args([
            "--ignored",
            "--exact",
            "record_replay::api_key_child",
            "--nocapture",
            "--test-threads=1",
        ])
        .env(SENTINEL_VAR, &sentinel)
        .output()
        .expect("run child");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "child failed:\n{stdout}\n{stderr}");
    assert!(
        stdout.contains("1 passed"),
        "child ran the check:\n{stdout}"
    );
    assert!(
        !stdout.contains(&sentinel) && !stderr.contains(&sentinel),
        "key printed by the child"
    );
}

#[test]
#[ignore = "run by api_key_reaches_the_server_but_no_record with the sentinel set"]
fn api_key_child() {
    let sentinel =
        std::env::var(SENTINEL_VAR).expect("run via api_key_reaches_the_server_but_no_record");
    assert!(sentinel.starts_with("sk-sentinel-"));
    let dir = temp_dir("key");
    // The run includes a server that echoes the Authorization header into a 500 body.
    let server = FakeOpenAi::start(vec![Scripted::EchoAuth500, Scripted::ok(PLAN_OK)]);
    let mut cfg = config(server.base_url());
    cfg.api_key_env = Some(SENTINEL_VAR.into());
    let mut client = LlmClient::new(cfg.clone()).expect("client");
    let mut transcript = Transcript::in_run_dir(&dir).expect("transcript");
    let out = plan_with_reask(
        &mut client,
        &request(Role::Plan, "go", 1),
        1,
        None,
        Some(&mut transcript),
    );
    assert!(out.value.is_some(), "{:?}", out.error);
    let auth: Vec<String> = server
        .requests()
        .iter()
        .map(|r| r.header("authorization").unwrap_or("").to_string())
        .collect();
    assert_eq!(
        auth,
        vec![format!("Bearer {sentinel}"); 2],
        "the key is sent on every attempt"
    );
    assert!(
        out.records[0].attempts[0]
            .error
            .as_deref()
            .unwrap_or("")
            .contains("[redacted]")
    );
    // A full recorded run with failures (echoing server, refused connection).
    record_run(&dir, Some(SENTINEL_VAR));
    let on_disk = std::fs::read_to_string(dir.join("transcripts.jsonl")).expect("read");
    assert!(on_disk.lines().count() >= 5);
    assert!(!on_disk.contains(&sentinel), "key in transcripts.jsonl");
    for text in [
        serde_json::to_string(&out).expect("outcome json"),
        format!("{out:?}"),
        format!("{client:?}"),
        format!("{cfg:?}"),
        serde_json::to_string(&cfg).expect("config json"),
    ] {
        assert!(!text.contains(&sentinel), "key leaked into: {text}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn budget_keeps_requests_at_most_50_images_over_the_wire() {
    let ctx = ContextConfig::default();
    let budget = RequestBudget::from(&ctx);
    // A long episode: a forward frame at every step 0..400, 4 current views.
    let frames: BTreeMap<u32, String> = (0..400u32).map(|s| (s, frame((s % 200) as u8))).collect();
    let current = 4;
    let cap = harnessvln::planner::budget::history_cap(&budget, current);
    let history = select_history(&frames, 400, ctx.history_interval_steps, cap);
    assert_eq!(history.len(), 46);
    assert!(history.iter().all(|(s, _)| s % 2 == 0));
    // A prompt flow that ignores the cap (adds 100 history frames) is trimmed before sending.
    let mut parts = vec![ContentPart::Text {
        text: "instruction".into(),
    }];
    for (s, url) in select_history(&frames, 400, 2, 100) {
        parts.push(ContentPart::Image {
            data_url: url,
            caption: Some(format!("[step {s}]")),
            slot: ImageSlot::History(s),
        });
    }
    for k in 0..current {
        parts.push(ContentPart::Image {
            data_url: frame(k as u8),
            caption: None,
            slot: ImageSlot::Current,
        });
    }
    let mut req = ChatRequest::new(Role::Plan, RoleTable::default().plan, "sys", parts);
    let report = enforce(&budget, &mut req, "fake-model").expect("fits");
    assert_eq!((report.images_before, report.images_after), (104, 50));
    assert_eq!(report.dropped_history_steps.len(), 54);
    assert_eq!(report.dropped_history_steps[0], 0, "oldest dropped first");
    let server = FakeOpenAi::start(vec![Scripted::ok(PLAN_OK)]);
    let client = LlmClient::new(config(server.base_url())).expect("client");
    let rec = client.complete(&req).expect("reply");
    assert_eq!(rec.image_count, 50);
    assert_eq!(server.requests()[0].image_count(), 50);
    assert!(rec.request_bytes <= ctx.max_request_bytes);
}
