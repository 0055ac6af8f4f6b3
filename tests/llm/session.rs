//! The host-facing session: budget, re-ask, fallback and transcript in one call; a
//! recorded session replayed through the same path gives the same decisions.

use crate::common::fake_openai::{FakeOpenAi, Scripted, temp_dir};
use harnessvln::planner::{
    CallOutcome, ChatRequest, ContentPart, ImageSlot, LlmConfig, PlannerSession, Role, RoleTable,
    fallback_for,
};
use harnessvln::state::ContextConfig;

const PLAN_OK: &str = r#"{"todo_updates": [], "action": "observe_panorama", "stop": false}"#;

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

fn request(text: &str, images: usize) -> ChatRequest {
    let mut parts = vec![ContentPart::Text { text: text.into() }];
    for _ in 0..images {
        parts.push(ContentPart::Image {
            data_url: "data:image/jpeg;base64,AAAA".into(),
            caption: None,
            slot: ImageSlot::Current,
        });
    }
    ChatRequest::new(Role::Plan, RoleTable::default().plan, "sys", parts)
}

#[test]
fn over_budget_request_is_not_sent_and_falls_back() {
    let server = FakeOpenAi::start(vec![Scripted::ok(PLAN_OK)]);
    let dir = temp_dir("session-budget");
    let mut s = PlannerSession::llm(
        config(server.base_url()),
        &ContextConfig::default(),
        Some(&dir),
    )
    .expect("session");
    let d = s.decide(request("too many views", 51));
    assert!(d.outcome.fallback_used);
    assert_eq!(d.outcome.value, Some(fallback_for(Role::Plan)));
    assert!(
        d.budget_error
            .as_deref()
            .unwrap_or("")
            .contains("51 current observation images")
    );
    assert_eq!(d.outcome.records[0].outcome, CallOutcome::NotSent);
    assert!(server.requests().is_empty());
    let lines = std::fs::read_to_string(dir.join("transcripts.jsonl"))
        .expect("transcript")
        .lines()
        .count();
    assert_eq!(lines, 1, "the refusal is recorded");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn recorded_session_replays_identically() {
    let server = FakeOpenAi::start(vec![
        Scripted::ok("```json\nnot valid```"),
        Scripted::ok(PLAN_OK),
        Scripted::ok(PLAN_OK),
    ]);
    let (run, rerun) = (temp_dir("session-run"), temp_dir("session-rerun"));
    let ctx = ContextConfig::default();
    let mut live =
        PlannerSession::llm(config(server.base_url()), &ctx, Some(&run)).expect("session");
    assert!(live.replay_report().is_none());
    let reqs = [request("step 1", 2), request("step 2", 4)];
    let live_values: Vec<_> = reqs
        .iter()
        .map(|r| live.decide(r.clone()).outcome.value)
        .collect();
    drop(server);
    let mut replay =
        PlannerSession::replay(&run, &ctx, 1, RoleTable::default(), Some(&rerun)).expect("replay");
    assert!(replay.is_replay());
    assert_eq!(replay.model(), "fake-model");
    let replay_values: Vec<_> = reqs
        .iter()
        .map(|r| replay.decide(r.clone()).outcome.value)
        .collect();
    assert_eq!(replay_values, live_values);
    let report = replay.replay_report().expect("report");
    assert_eq!((report.by_hash, report.by_order, report.missing), (3, 0, 0));
    // The replayed run recorded its calls too, so it can itself be replayed.
    let lines = std::fs::read_to_string(rerun.join("transcripts.jsonl"))
        .expect("transcript")
        .lines()
        .count();
    assert_eq!(lines, 3);
    let _ = std::fs::remove_dir_all(&run);
    let _ = std::fs::remove_dir_all(&rerun);
}
