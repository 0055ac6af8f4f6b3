//! Per-role request options and provider-error repairs, through the real client against a
//! loopback OpenAI-compatible server: what reaches the wire, what a refusal changes, what
//! the call record keeps.

use crate::common::fake_openai::{FakeOpenAi, Scripted};
use harnessvln::planner::{
    BboxScale, CallOutcome, ChatRequest, ContentPart, ImageSlot, LlmClient, LlmConfig,
    MaxTokensField, ReasoningEffort, Repair, RequestOptions, ResponseFormat, Role, RoleTable,
    USER_AGENT, fallback_for, plan_with_reask,
};
use serde_json::{Value, json};

const PLAN_OK: &str = r#"{"todo_updates": [], "action": "observe", "stop": false}"#;

fn config(base_url: String) -> LlmConfig {
    LlmConfig {
        base_url,
        model: "fake-model".into(),
        api_key_env: None,
        timeout_s: 2.0,
        max_retries: 1,
        backoff_base_ms: 5,
        backoff_max_ms: 50,
        ..LlmConfig::default()
    }
}

/// A `w` x `h` JPEG data URL of one grey level.
fn jpeg(w: u32, h: u32, shade: u8) -> String {
    let rgb = vec![shade; (w * h * 3) as usize];
    harnessvln::jpeg::jpeg_data_url(&rgb, w, h, 0).expect("jpeg")
}

/// A plan request with `history` forward-view history images (steps 2, 4, ...) and four
/// current views, each labelled.
fn request_with_history(role: Role, history: u32) -> ChatRequest {
    let mut parts = vec![ContentPart::Text {
        text: "Task: find a chair.".into(),
    }];
    for k in 1..=history {
        parts.push(ContentPart::Image {
            data_url: jpeg(16, 12, k as u8),
            caption: Some(format!("History step {} [ob-{:06}]", 2 * k, k)),
            slot: ImageSlot::History(2 * k),
        });
    }
    for (i, view) in ["FORWARD", "LEFT", "BEHIND", "RIGHT"].iter().enumerate() {
        parts.push(ContentPart::Image {
            data_url: jpeg(16, 12, 200 + i as u8),
            caption: Some(format!("Current {view} view [ob-{:06}]", 100 + i)),
            slot: ImageSlot::Current,
        });
    }
    ChatRequest::new(role, RoleTable::default().get(role), "You plan.", parts)
}

/// The image labels of a captured request body, in order.
fn labels(body: &Value) -> Vec<String> {
    let parts = body["messages"][1]["content"]
        .as_array()
        .expect("user parts");
    let mut out = Vec::new();
    for (i, p) in parts.iter().enumerate() {
        if p["type"] == "image_url"
            && let Some(label) = parts[i - 1]["text"].as_str()
        {
            out.push(label.to_string());
        }
    }
    out
}

fn error_body(message: &str, param: Option<&str>) -> String {
    json!({"error": {"message": message, "type": "invalid_request_error", "param": param,
                     "code": param.map(|_| "unsupported_parameter")}})
    .to_string()
}

#[test]
fn role_options_and_models_reach_the_wire_with_a_user_agent() {
    let server = FakeOpenAi::start(vec![Scripted::ok(PLAN_OK), Scripted::ok(PLAN_OK)]);
    let mut cfg = config(server.base_url());
    cfg.role_options.insert(
        Role::Plan,
        RequestOptions {
            response_format: Some(ResponseFormat::JsonSchema),
            reasoning_effort: Some(ReasoningEffort::Low),
            enable_thinking: Some(false),
            max_tokens_field: Some(MaxTokensField::MaxCompletionTokens),
            bbox_scale: Some(BboxScale::Normalized1000),
        },
    );
    cfg.role_models.insert(Role::Recover, "small-model".into());
    let client = LlmClient::new(cfg).expect("client");
    let plan = client
        .complete(&request_with_history(Role::Plan, 0))
        .expect("plan");
    let recover_req = ChatRequest::new(
        Role::Recover,
        RoleTable::default().recover,
        "You help.",
        vec![ContentPart::Text {
            text: "blocked".into(),
        }],
    );
    let recover = client.complete(&recover_req).expect("recover");
    let reqs = server.requests();
    assert_eq!(reqs.len(), 2);
    for r in &reqs {
        assert_eq!(r.header("user-agent"), Some(USER_AGENT));
    }
    assert!(USER_AGENT.starts_with("harnessvln/"));

    let b = reqs[0].json();
    assert_eq!(b["model"], "fake-model");
    assert_eq!(b["max_completion_tokens"], 8192);
    assert!(b.get("max_tokens").is_none());
    assert_eq!(b["reasoning_effort"], "low");
    assert_eq!(b["enable_thinking"], false);
    assert_eq!(b["chat_template_kwargs"]["enable_thinking"], false);
    let format = &b["response_format"];
    assert_eq!(format["type"], "json_schema");
    assert_eq!(format["json_schema"]["strict"], true);
    let schema = &format["json_schema"]["schema"];
    assert_eq!(schema["additionalProperties"], false);
    assert!(
        schema["required"]
            .as_array()
            .expect("required")
            .contains(&json!("todo_updates"))
    );
    assert_eq!(plan.model, "fake-model");

    // The other role: its own model, no options.
    let b = reqs[1].json();
    assert_eq!(b["model"], "small-model");
    assert_eq!(b["max_tokens"], 2048);
    for absent in ["response_format", "reasoning_effort", "enable_thinking"] {
        assert!(b.get(absent).is_none(), "{absent} in {b}");
    }
    assert_eq!(recover.model, "small-model");
}

#[test]
fn an_unknown_parameter_is_dropped_once_and_not_sent_again() {
    let server = FakeOpenAi::start(vec![
        Scripted::status(
            400,
            &error_body(
                "Unrecognized request argument supplied: reasoning_effort",
                None,
            ),
        ),
        Scripted::ok(PLAN_OK),
        Scripted::ok(PLAN_OK),
    ]);
    let mut cfg = config(server.base_url());
    cfg.role_options.insert(
        Role::Plan,
        RequestOptions {
            reasoning_effort: Some(ReasoningEffort::High),
            response_format: Some(ResponseFormat::JsonObject),
            ..RequestOptions::default()
        },
    );
    let client = LlmClient::new(cfg).expect("client");
    let first = client
        .complete(&request_with_history(Role::Plan, 0))
        .expect("repaired");
    assert_eq!(first.outcome, CallOutcome::Ok);
    assert_eq!(
        first.repairs,
        vec![Repair::UnknownParameter {
            param: "reasoning_effort".into(),
            replaced_by: None
        }]
    );
    assert_eq!(
        first.attempts.iter().map(|a| a.status).collect::<Vec<_>>(),
        vec![Some(400), Some(200)]
    );
    let second = client
        .complete(&request_with_history(Role::Plan, 0))
        .expect("second call");
    assert!(second.repairs.is_empty(), "remembered, not refused again");
    assert_eq!(second.attempts.len(), 1);

    let reqs = server.requests();
    assert_eq!(reqs.len(), 3);
    assert_eq!(reqs[0].json()["reasoning_effort"], "high");
    for r in &reqs[1..] {
        let b = r.json();
        assert!(b.get("reasoning_effort").is_none(), "{b}");
        // Only the refused parameter goes.
        assert_eq!(b["response_format"]["type"], "json_object");
    }
}

#[test]
fn a_refused_max_tokens_is_sent_as_max_completion_tokens() {
    let refusal = error_body(
        "Unsupported parameter: 'max_tokens' is not supported with this model. Use 'max_completion_tokens' instead.",
        Some("max_tokens"),
    );
    let server = FakeOpenAi::start(vec![Scripted::status(400, &refusal), Scripted::ok(PLAN_OK)]);
    let client = LlmClient::new(config(server.base_url())).expect("client");
    let rec = client
        .complete(&request_with_history(Role::Plan, 0))
        .expect("repaired");
    assert_eq!(
        rec.repairs,
        vec![Repair::UnknownParameter {
            param: "max_tokens".into(),
            replaced_by: Some("max_completion_tokens".into())
        }]
    );
    let reqs = server.requests();
    assert_eq!(reqs[0].json()["max_tokens"], 8192);
    let b = reqs[1].json();
    assert!(b.get("max_tokens").is_none());
    assert_eq!(b["max_completion_tokens"], 8192);
}

#[test]
fn a_400_naming_a_parameter_we_did_not_send_is_not_repaired() {
    let server = FakeOpenAi::start(vec![Scripted::status(
        400,
        &error_body(
            "Unknown parameter: 'reasoning_effort'",
            Some("reasoning_effort"),
        ),
    )]);
    let client = LlmClient::new(config(server.base_url())).expect("client");
    let failure = client
        .complete(&request_with_history(Role::Plan, 0))
        .expect_err("nothing to drop");
    assert_eq!(failure.record.outcome, CallOutcome::HttpError);
    assert!(failure.record.repairs.is_empty());
    assert_eq!(server.requests().len(), 1);
}

#[test]
fn an_image_limit_drops_the_oldest_history_keeps_the_current_views_and_is_learned() {
    let server = FakeOpenAi::start(vec![
        Scripted::status(
            400,
            r#"{"object":"error","message":"At most 6 image(s) may be provided in one request.","type":"BadRequestError","code":400}"#,
        ),
        Scripted::ok(PLAN_OK),
        Scripted::ok(PLAN_OK),
    ]);
    let client = LlmClient::new(config(server.base_url())).expect("client");
    let rec = client
        .complete(&request_with_history(Role::Plan, 5))
        .expect("repaired");
    assert_eq!(rec.outcome, CallOutcome::Ok);
    assert_eq!(
        rec.repairs,
        vec![Repair::ImageLimit {
            images_before: 9,
            images_after: 6,
            dropped_history_steps: vec![2, 4, 6],
            limit: Some(6),
            learned: false,
        }]
    );
    assert_eq!(rec.image_count, 6, "the record says what was sent");
    let reqs = server.requests();
    assert_eq!(reqs.len(), 2);
    let (before, after) = (labels(&reqs[0].json()), labels(&reqs[1].json()));
    assert_eq!((before.len(), after.len()), (9, 6));
    assert_eq!(reqs[1].image_count(), 6);
    let current: Vec<&String> = before.iter().filter(|l| l.starts_with("Current")).collect();
    assert_eq!(current.len(), 4);
    for c in &current {
        assert!(after.contains(c), "current view {c} was dropped: {after:?}");
    }
    assert_eq!(
        after
            .iter()
            .filter(|l| l.starts_with("History"))
            .collect::<Vec<_>>(),
        ["History step 8 [ob-000004]", "History step 10 [ob-000005]"],
        "the oldest went first"
    );

    // The next call of the run starts under the limit, and says so.
    let next = client
        .complete(&request_with_history(Role::Plan, 4))
        .expect("next");
    assert_eq!(next.attempts.len(), 1, "no second refusal");
    assert!(matches!(
        next.repairs.as_slice(),
        [Repair::ImageLimit {
            images_after: 6,
            learned: true,
            ..
        }]
    ));
    assert_eq!(server.requests()[2].image_count(), 6);
}

#[test]
fn an_image_limit_with_only_current_views_left_is_final_for_the_call() {
    let limit = r#"{"error":{"message":"Too many images in the request (image limit 2)"}}"#;
    let server = FakeOpenAi::start(vec![
        Scripted::status(400, limit),
        Scripted::status(400, limit),
    ]);
    let client = LlmClient::new(config(server.base_url())).expect("client");
    let failure = client
        .complete(&request_with_history(Role::Plan, 1))
        .expect_err("current views cannot go");
    assert_eq!(failure.record.outcome, CallOutcome::HttpError);
    assert_eq!(failure.record.repairs.len(), 1, "history dropped once");
    let reqs = server.requests();
    assert_eq!(reqs.len(), 2);
    assert_eq!(
        reqs[1].image_count(),
        4,
        "all four current views still sent"
    );
}

#[test]
fn a_content_policy_refusal_is_final_recorded_and_falls_back() {
    let azure = r#"{"error":{"code":"content_filter","message":"The response was filtered due to the prompt triggering Azure OpenAI's content management policy."}}"#;
    let filtered =
        json!({"choices": [{"index": 0, "message": {"role": "assistant", "content": null},
                                      "finish_reason": "content_filter"}],
                          "usage": {"prompt_tokens": 900, "completion_tokens": 0}})
        .to_string();
    for (step, what) in [
        (Scripted::status(400, azure), "content management policy"),
        (
            Scripted::Reply {
                status: 200,
                headers: vec![],
                body: filtered.clone(),
            },
            "content_filter",
        ),
    ] {
        let server = FakeOpenAi::start(vec![step, Scripted::ok(PLAN_OK)]);
        let mut client = LlmClient::new(config(server.base_url())).expect("client");
        let out = plan_with_reask(
            &mut client,
            &request_with_history(Role::Plan, 0),
            2,
            Some(fallback_for(Role::Plan)),
            None,
        );
        assert!(out.fallback_used, "{what}");
        assert_eq!(out.value, Some(fallback_for(Role::Plan)));
        assert_eq!(out.records.len(), 1, "no re-ask of a refusal ({what})");
        let rec = &out.records[0];
        assert_eq!(rec.outcome, CallOutcome::Refused);
        assert!(!rec.final_failure, "the episode goes on");
        assert_eq!(rec.attempts.len(), 1, "no retry of a refusal ({what})");
        let error = rec.error.as_deref().unwrap_or("");
        assert!(
            error.contains("content policy") && error.contains(what),
            "{error}"
        );
        assert_eq!(server.requests().len(), 1);
    }
}

#[test]
fn pixel_boxes_are_scaled_to_1000_before_the_reply_is_checked() {
    // The current views are 16 x 12 pixels: (4, 3)-(12, 9) is the middle half.
    let reply = r#"{"target_view": "forward", "bbox_2d": [4, 3, 12, 9]}"#;
    let outside = r#"{"target_view": "forward", "bbox_2d": [4, 3, 20, 9]}"#;
    let server = FakeOpenAi::start(vec![
        Scripted::ok(reply),
        Scripted::ok(outside),
        Scripted::ok(reply),
    ]);
    let mut cfg = config(server.base_url());
    cfg.role_options.insert(
        Role::Ground,
        RequestOptions {
            bbox_scale: Some(BboxScale::Pixels),
            ..RequestOptions::default()
        },
    );
    let mut client = LlmClient::new(cfg).expect("client");
    let req = request_with_history(Role::Ground, 0);
    let out = plan_with_reask(&mut client, &req, 1, Some(fallback_for(Role::Ground)), None);
    assert!(!out.fallback_used);
    assert_eq!(
        out.value.expect("value")["bbox_2d"],
        json!([250.0, 250.0, 750.0, 750.0])
    );
    assert_eq!(out.records[0].bbox_image_px, Some([16, 12]));
    // A box past the image's right edge is refused after scaling, and re-asked.
    let out = plan_with_reask(&mut client, &req, 1, Some(fallback_for(Role::Ground)), None);
    assert_eq!(out.reasks, 1);
    assert!(!out.fallback_used);
    let reask = crate::common::episode::message_text(&server.requests()[2].json()["messages"][3]);
    assert!(reask.contains("bbox_2d[2]"), "{reask}");
}

#[test]
fn cached_prompt_tokens_are_read_from_the_usage() {
    let body = json!({"choices": [{"index": 0, "message": {"role": "assistant", "content": PLAN_OK}, "finish_reason": "stop"}],
                      "usage": {"prompt_tokens": 1000, "completion_tokens": 20,
                                "prompt_tokens_details": {"cached_tokens": 768}}})
    .to_string();
    let server = FakeOpenAi::start(vec![
        Scripted::Reply {
            status: 200,
            headers: vec![],
            body,
        },
        Scripted::ok(PLAN_OK),
    ]);
    let client = LlmClient::new(config(server.base_url())).expect("client");
    let req = request_with_history(Role::Plan, 0);
    let rec = client.complete(&req).expect("reply");
    assert_eq!(
        (rec.prompt_tokens, rec.cached_tokens),
        (Some(1000), Some(768))
    );
    let plain = client.complete(&req).expect("reply");
    assert_eq!(plain.cached_tokens, None, "not reported, not invented");
    let usage = harnessvln::planner::UsageReport::from_records([&rec, &plain].into_iter());
    assert_eq!(usage.total.cached_tokens, 768);
    let prompt = 1000 + 100 + PLAN_OK.len() as u64;
    assert_eq!(usage.total.prompt_tokens, prompt);
    let share = (768.0 / prompt as f64 * 1e4).round() / 1e4;
    assert_eq!(usage.total.cached_share, share);
    assert_eq!(usage.by_role["plan"].cached_tokens, 768);
}
