//! The MLLM client against a real loopback HTTP server with scripted replies.

use crate::common::fake_openai::{
    FakeOpenAi, Scripted, completion, refused_port, tool_call_completion,
};
use harnessvln::planner::{
    CallOutcome, ChatBackend, ChatRequest, ContentPart, ImageSlot, LlmClient, LlmConfig, LlmError,
    Role, RoleTable, fallback_for, plan_with_reask,
};
use serde_json::json;
use std::time::Instant;

const PLAN_OK: &str = r#"{"todo_updates": [{"todo_id": "todo-1", "status": "active"}], "action": "observe", "stop": false}"#;

fn config(base_url: String) -> LlmConfig {
    LlmConfig {
        base_url,
        model: "fake-model".into(),
        api_key_env: None,
        timeout_s: 0.2,
        max_retries: 3,
        backoff_base_ms: 5,
        backoff_max_ms: 50,
        reask_limit: 2,
        native_tools: false,
        roles: RoleTable::default(),
        ..LlmConfig::default()
    }
}

/// The text of a wire message whose content is a string or an array of parts.
fn text_of(msg: &serde_json::Value) -> String {
    match &msg["content"] {
        serde_json::Value::String(s) => s.clone(),
        serde_json::Value::Array(parts) => parts
            .iter()
            .filter_map(|p| p["text"].as_str())
            .collect::<Vec<_>>()
            .join(""),
        _ => String::new(),
    }
}

fn tiny_jpeg() -> String {
    let rgb = vec![128u8; 8 * 6 * 3];
    harnessvln::jpeg::jpeg_data_url(&rgb, 8, 6, 0).expect("jpeg")
}

fn plan_request() -> ChatRequest {
    ChatRequest::new(
        Role::Plan,
        RoleTable::default().plan,
        "You are the navigation planner.",
        vec![
            ContentPart::Text {
                text: "Instruction: walk to the kitchen.".into(),
            },
            ContentPart::Image {
                data_url: tiny_jpeg(),
                caption: Some("[forward]".into()),
                slot: ImageSlot::Current,
            },
        ],
    )
}

#[test]
fn normal_reply_is_parsed_with_usage_and_bytes() {
    let server = FakeOpenAi::start(vec![Scripted::ok(PLAN_OK)]);
    let client = LlmClient::new(config(server.base_url())).expect("client");
    let rec = client.complete(&plan_request()).expect("reply");
    assert_eq!(rec.outcome, CallOutcome::Ok);
    assert_eq!(rec.reply_text.as_deref(), Some(PLAN_OK));
    assert_eq!(rec.attempts.len(), 1);
    assert_eq!(rec.attempts[0].status, Some(200));
    assert_eq!(rec.prompt_tokens, Some(100 + PLAN_OK.len() as u64));
    assert_eq!(rec.completion_tokens, Some(7));
    assert_eq!(rec.response_bytes, completion(PLAN_OK).len());
    assert_eq!(rec.image_count, 1);
    assert_eq!(rec.request_hash.len(), 64);

    let reqs = server.requests();
    assert_eq!(reqs.len(), 1);
    assert_eq!(
        (reqs[0].method.as_str(), reqs[0].path.as_str()),
        ("POST", "/v1/chat/completions")
    );
    assert_eq!(rec.request_bytes, reqs[0].body.len());
    let body = reqs[0].json();
    assert_eq!(body["model"], "fake-model");
    assert_eq!(body["temperature"], 0.7);
    assert_eq!(body["max_tokens"], 8192);
    assert_eq!(body["messages"][0]["role"], "system");
    let url = body["messages"][1]["content"][2]["image_url"]["url"]
        .as_str()
        .expect("image part");
    assert!(url.starts_with("data:image/jpeg;base64,"));
    assert!(
        reqs[0].header("authorization").is_none(),
        "no key configured, no header"
    );
}

#[test]
fn base_url_without_v1_reaches_the_same_endpoint() {
    let server = FakeOpenAi::start(vec![Scripted::ok(PLAN_OK)]);
    let client = LlmClient::new(config(format!("http://{}", server.addr))).expect("client");
    client.complete(&plan_request()).expect("reply");
    assert_eq!(server.requests()[0].path, "/v1/chat/completions");
}

#[test]
fn malformed_reply_then_recovery_via_reask() {
    let server = FakeOpenAi::start(vec![
        Scripted::ok("I think we should look around, but here is no JSON."),
        Scripted::ok(&format!("```json\n{PLAN_OK}\n```")),
    ]);
    let mut client = LlmClient::new(config(server.base_url())).expect("client");
    let out = plan_with_reask(
        &mut client,
        &plan_request(),
        2,
        Some(fallback_for(Role::Plan)),
        None,
    );
    assert!(!out.fallback_used);
    assert_eq!(out.reasks, 1);
    assert_eq!(out.records.len(), 2);
    assert_eq!(
        out.value.expect("value")["todo_updates"][0]["status"],
        "active"
    );
    let second = server.requests()[1].json();
    let msgs = second["messages"].as_array().expect("messages");
    assert_eq!(
        msgs.len(),
        4,
        "system, user, assistant (bad reply), user (re-ask)"
    );
    assert_eq!(msgs[2]["role"], "assistant");
    assert!(
        msgs[2]["content"]
            .as_str()
            .unwrap_or("")
            .contains("no JSON")
    );
    let reask = text_of(&msgs[3]);
    assert!(
        reask.contains("no JSON object") && reask.contains("todo_updates"),
        "re-ask says what is wrong: {reask}"
    );
}

#[test]
fn schema_error_reask_then_fallback() {
    let bad = r#"{"todo_updates": [], "action": "observe", "stop": "maybe"}"#;
    let server = FakeOpenAi::start(vec![
        Scripted::ok(bad),
        Scripted::ok(bad),
        Scripted::ok(bad),
    ]);
    let mut client = LlmClient::new(config(server.base_url())).expect("client");
    let out = plan_with_reask(
        &mut client,
        &plan_request(),
        2,
        Some(fallback_for(Role::Plan)),
        None,
    );
    assert!(out.fallback_used);
    assert_eq!(out.records.len(), 3);
    assert_eq!(out.value, Some(fallback_for(Role::Plan)));
    assert!(
        out.error.as_deref().unwrap_or("").contains("field `stop`"),
        "{:?}",
        out.error
    );
    let last = server.requests()[2].json();
    assert!(text_of(&last["messages"][5]).contains("field `stop`: expected boolean"));
}

#[test]
fn rate_limited_then_success_honours_retry_after_capped() {
    let server = FakeOpenAi::start(vec![
        Scripted::status(429, r#"{"error": "slow down"}"#).with_header("Retry-After", "1"),
        Scripted::ok(PLAN_OK),
    ]);
    let mut cfg = config(server.base_url());
    cfg.backoff_base_ms = 1;
    cfg.backoff_max_ms = 120;
    let client = LlmClient::new(cfg).expect("client");
    let t0 = Instant::now();
    let rec = client.complete(&plan_request()).expect("reply after retry");
    assert!(
        t0.elapsed().as_millis() >= 110,
        "waited for Retry-After (capped)"
    );
    assert_eq!(rec.attempts.len(), 2);
    assert_eq!(rec.attempts[0].status, Some(429));
    assert_eq!(
        rec.attempts[0].retry_wait_ms,
        Some(120),
        "Retry-After 1 s capped at 120 ms, not the 1 ms backoff"
    );
    assert_eq!(rec.attempts[1].status, Some(200));
    assert_eq!(rec.outcome, CallOutcome::Ok);
}

#[test]
fn server_error_then_success() {
    let server = FakeOpenAi::start(vec![
        Scripted::status(500, "oops"),
        Scripted::status(503, "busy"),
        Scripted::ok(PLAN_OK),
    ]);
    let client = LlmClient::new(config(server.base_url())).expect("client");
    let rec = client.complete(&plan_request()).expect("reply");
    let statuses: Vec<_> = rec.attempts.iter().map(|a| a.status).collect();
    assert_eq!(statuses, vec![Some(500), Some(503), Some(200)]);
    assert_eq!(rec.attempts[0].retry_wait_ms, Some(5));
    assert_eq!(
        rec.attempts[1].retry_wait_ms,
        Some(10),
        "exponential backoff"
    );
}

#[test]
fn client_error_is_not_retried() {
    let server = FakeOpenAi::start(vec![
        Scripted::status(400, r#"{"error": "bad model"}"#),
        Scripted::ok(PLAN_OK),
    ]);
    let client = LlmClient::new(config(server.base_url())).expect("client");
    let fail = client.complete(&plan_request()).expect_err("400");
    assert!(
        matches!(
            fail.error,
            LlmError::Http {
                status: 400,
                attempts: 1,
                ..
            }
        ),
        "{:?}",
        fail.error
    );
    assert_eq!(fail.record.attempts.len(), 1);
    assert_eq!(fail.record.outcome, CallOutcome::HttpError);
    assert_eq!(server.requests().len(), 1);
}

#[test]
fn unauthorized_forbidden_and_not_found_are_final_without_retries() {
    for status in [401u16, 403, 404] {
        let server = FakeOpenAi::start(vec![
            Scripted::status(status, r#"{"error": "no"}"#),
            Scripted::ok(PLAN_OK),
        ]);
        let client = LlmClient::new(config(server.base_url())).expect("client");
        let fail = client.complete(&plan_request()).expect_err("refused");
        assert!(fail.error.is_final(), "{status}: {:?}", fail.error);
        assert!(fail.record.final_failure, "{status}");
        assert_eq!(fail.record.attempts.len(), 1, "{status}");
        assert_eq!(server.requests().len(), 1, "{status} not retried");
    }
    // Other failures may pass; they are not final.
    let server = FakeOpenAi::start(vec![Scripted::status(400, "bad")]);
    let client = LlmClient::new(config(server.base_url())).expect("client");
    let fail = client.complete(&plan_request()).expect_err("400");
    assert!(!fail.record.final_failure);
}

#[test]
fn call_budget_bounds_every_attempt_against_a_silent_server() {
    let server = FakeOpenAi::start(vec![Scripted::Silent; 8]);
    let mut cfg = config(server.base_url());
    cfg.timeout_s = 60.0;
    cfg.call_timeout_s = 1.0;
    cfg.max_retries = 3;
    let client = LlmClient::new(cfg.clone()).expect("client");
    // (1 s - 5 - 10 - 20 ms of waits) / 4 attempts.
    assert!((cfg.attempt_timeout_s() - 0.24125).abs() < 1e-9);
    let fail = client.complete(&plan_request()).expect_err("silent");
    assert_eq!(fail.record.outcome, CallOutcome::Timeout);
    assert_eq!(fail.record.attempts.len(), 4);
    assert!(!fail.record.final_failure);
    assert!(
        fail.record.latency_ms >= 900 && fail.record.latency_ms <= 1_500,
        "call took {} ms with a 1 s budget",
        fail.record.latency_ms
    );
    assert_eq!(server.requests().len(), 4);
}

#[test]
fn a_retry_after_past_the_budget_ends_the_call() {
    let server = FakeOpenAi::start(vec![
        Scripted::status(503, "busy").with_header("Retry-After", "30"),
        Scripted::ok(PLAN_OK),
    ]);
    let mut cfg = config(server.base_url());
    cfg.call_timeout_s = 1.0;
    cfg.backoff_max_ms = 60_000;
    let client = LlmClient::new(cfg).expect("client");
    let t0 = Instant::now();
    let fail = client
        .complete(&plan_request())
        .expect_err("no time to wait");
    assert!(t0.elapsed().as_millis() < 1_000, "did not sleep 30 s");
    assert_eq!(fail.record.attempts.len(), 1);
    assert_eq!(fail.record.attempts[0].retry_wait_ms, None);
    assert_eq!(server.requests().len(), 1);
}

#[test]
fn retries_exhausted_on_persistent_5xx() {
    let server = FakeOpenAi::start(vec![Scripted::status(502, "gw"); 4]);
    let mut cfg = config(server.base_url());
    cfg.max_retries = 2;
    let client = LlmClient::new(cfg).expect("client");
    let fail = client.complete(&plan_request()).expect_err("502s");
    assert!(matches!(
        fail.error,
        LlmError::Http {
            status: 502,
            attempts: 3,
            ..
        }
    ));
    assert_eq!(fail.record.attempts.len(), 3);
    assert_eq!(fail.record.attempts[2].retry_wait_ms, None);
    assert_eq!(server.requests().len(), 3);
}

#[test]
fn timeout_errors_after_retries_and_is_recorded() {
    let slow = || Scripted::Sleep {
        ms: 800,
        then: Box::new(Scripted::ok(PLAN_OK)),
    };
    let server = FakeOpenAi::start(vec![slow(), slow(), slow()]);
    let mut cfg = config(server.base_url());
    cfg.max_retries = 2;
    let mut client = LlmClient::new(cfg).expect("client");
    let t0 = Instant::now();
    let out = plan_with_reask(
        &mut client,
        &plan_request(),
        2,
        Some(fallback_for(Role::Plan)),
        None,
    );
    assert!(
        t0.elapsed().as_millis() < 2000,
        "three 200 ms attempts, not the server's 800 ms"
    );
    assert!(out.fallback_used);
    assert_eq!(out.records.len(), 1, "a transport failure is not re-asked");
    let rec = &out.records[0];
    assert_eq!(rec.outcome, CallOutcome::Timeout);
    assert_eq!(rec.attempts.len(), 3);
    assert!(
        rec.attempts
            .iter()
            .all(|a| a.status.is_none() && a.error.is_some())
    );
    assert!(
        out.error.as_deref().unwrap_or("").contains("within 0.2 s"),
        "{:?}",
        out.error
    );
}

#[test]
fn refused_connection_is_a_connect_error_with_retries() {
    let port = refused_port();
    let mut cfg = config(format!("http://127.0.0.1:{port}/v1"));
    cfg.max_retries = 2;
    let client = LlmClient::new(cfg).expect("client");
    let fail = client.complete(&plan_request()).expect_err("refused");
    assert!(
        matches!(fail.error, LlmError::Connect { attempts: 3, .. }),
        "{:?}",
        fail.error
    );
    assert_eq!(fail.record.outcome, CallOutcome::ConnectError);
    assert_eq!(fail.record.attempts.len(), 3);
    assert!(
        fail.record
            .error
            .as_deref()
            .unwrap_or("")
            .contains("cannot connect")
    );
}

#[test]
fn truncated_body_is_an_error_recorded() {
    let cut = || Scripted::Truncated {
        declared_len: 5000,
        body: completion(PLAN_OK)[..40].to_string(),
    };
    let server = FakeOpenAi::start(vec![cut(), cut()]);
    let mut cfg = config(server.base_url());
    cfg.max_retries = 1;
    let client = LlmClient::new(cfg).expect("client");
    let fail = client.complete(&plan_request()).expect_err("truncated");
    assert!(
        matches!(fail.error, LlmError::Body { attempts: 2, .. }),
        "{:?}",
        fail.error
    );
    assert_eq!(fail.record.outcome, CallOutcome::BodyError);
    assert_eq!(fail.record.attempts.len(), 2);
}

#[test]
fn truncated_then_success_recovers() {
    let server = FakeOpenAi::start(vec![
        Scripted::Truncated {
            declared_len: 999,
            body: "{\"choices\": [".into(),
        },
        Scripted::ok(PLAN_OK),
    ]);
    let client = LlmClient::new(config(server.base_url())).expect("client");
    let rec = client.complete(&plan_request()).expect("second attempt");
    assert_eq!(rec.attempts.len(), 2);
    assert!(rec.attempts[0].error.is_some());
}

#[test]
fn non_completion_200_is_bad_response() {
    let server = FakeOpenAi::start(vec![Scripted::status(200, "<html>proxy login</html>")]);
    let client = LlmClient::new(config(server.base_url())).expect("client");
    let fail = client.complete(&plan_request()).expect_err("html");
    assert!(matches!(fail.error, LlmError::BadResponse { .. }));
    assert_eq!(fail.record.outcome, CallOutcome::BadResponse);
}

#[test]
fn missing_key_variable_is_an_error_before_sending() {
    let server = FakeOpenAi::start(vec![Scripted::ok(PLAN_OK)]);
    let mut cfg = config(server.base_url());
    cfg.api_key_env = Some("HARNESSVLN_TEST_SURELY_UNSET_VAR".into());
    let client = LlmClient::new(cfg).expect("client");
    let fail = client.complete(&plan_request()).expect_err("no key");
    assert_eq!(
        fail.error,
        LlmError::MissingKey {
            var: "HARNESSVLN_TEST_SURELY_UNSET_VAR".into()
        }
    );
    assert_eq!(fail.record.outcome, CallOutcome::NotSent);
    assert!(server.requests().is_empty());
}

#[test]
fn native_tool_calls_send_tools_and_read_arguments() {
    let args = json!({"place_id": "pl-0003", "todo_updates": [{"todo_id": "todo-1", "status": "completed",
                      "result": "door seen", "evidence_ids": ["ob-000004"]}]});
    let server = FakeOpenAi::start(vec![Scripted::Reply {
        status: 200,
        headers: vec![],
        body: tool_call_completion("navigate_to", &args),
    }]);
    let mut cfg = config(server.base_url());
    cfg.native_tools = true;
    let mut client = LlmClient::new(cfg).expect("client");
    let mut req = plan_request();
    req.tools = Some(vec![
        json!({"type": "function", "function": {"name": "navigate_to",
        "parameters": {"type": "object", "properties": {"place_id": {"type": "string"}}}}}),
    ]);
    let out = plan_with_reask(&mut client, &req, 2, None, None);
    let v = out.value.expect("tool call accepted");
    assert_eq!(
        v["action"],
        json!({"tool": "navigate_to", "args": {"place_id": "pl-0003"}})
    );
    assert_eq!(v["todo_updates"][0]["status"], "completed");
    assert_eq!(out.records[0].tool_name.as_deref(), Some("navigate_to"));
    assert_eq!(
        server.requests()[0].json()["tools"][0]["function"]["name"],
        "navigate_to"
    );
}

#[test]
fn tools_are_not_sent_unless_native_tools_is_on() {
    let server = FakeOpenAi::start(vec![Scripted::ok(PLAN_OK)]);
    let client = LlmClient::new(config(server.base_url())).expect("client");
    let mut req = plan_request();
    req.tools = Some(vec![
        json!({"type": "function", "function": {"name": "observe"}}),
    ]);
    client.complete(&req).expect("reply");
    assert!(server.requests()[0].json().get("tools").is_none());
}

#[test]
fn client_works_through_the_backend_trait_for_every_role() {
    let replies = [
        (
            Role::Init,
            r#"{"todos": [{"text": "exit the bedroom", "kind": "room"}]}"#,
        ),
        (
            Role::Ground,
            r#"{"target_view": "left", "bbox_2d": [10, 20, 300, 400]}"#,
        ),
        (
            Role::Verify,
            r#"{"analysis": "a chair", "decision": "STOP", "target_view": "forward", "bbox_2d": [350, 200, 600, 800]}"#,
        ),
        (
            Role::Recover,
            r#"{"action": "backtrack", "reason": "blocked corridor"}"#,
        ),
    ];
    let server = FakeOpenAi::start(replies.iter().map(|(_, r)| Scripted::ok(r)).collect());
    let mut client = LlmClient::new(config(server.base_url())).expect("client");
    let table = RoleTable::default();
    for (role, _) in replies {
        let req = ChatRequest::new(
            role,
            table.get(role),
            "sys",
            vec![ContentPart::Text { text: "ctx".into() }],
        );
        let out = plan_with_reask(&mut client as &mut dyn ChatBackend, &req, 0, None, None);
        assert!(out.value.is_some(), "{role}: {:?}", out.error);
    }
    let temps: Vec<_> = server
        .requests()
        .iter()
        .map(|r| {
            (
                r.json()["temperature"].clone(),
                r.json()["max_tokens"].clone(),
            )
        })
        .collect();
    assert_eq!(
        temps,
        vec![
            (json!(0.7), json!(4096)),
            (json!(0.0), json!(10240)),
            (json!(0.7), json!(8192)),
            (json!(0.7), json!(2048))
        ]
    );
}
