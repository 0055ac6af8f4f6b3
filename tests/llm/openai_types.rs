//! Captured requests are valid chat-completions requests by the official OpenAI definition:
//! the Python SDK's `CompletionCreateParamsNonStreaming` (openai 3.51.0, pinned in
//! python_tools/requirements-test.txt, installed by `make test-deps`), checked with
//! pydantic's TypeAdapter by tests/llm/openai_request_check.py, which also refuses keys the
//! definition does not name (see its doc). Bodies: the plan (with its history and current
//! views), verify and init requests of an episode with strict `json_schema` replies, and,
//! sent by the client, a plan request with the built-in tools' definitions (native tool
//! calling, which only the library turns on) and ground and recover requests.

use crate::common::episode::{PROJECT, role_of};
use crate::common::fake_openai::{Captured, FakeOpenAi, Scripted, temp_dir, tool_call_completion};
use crate::schema_order::strict_schema_episode;
use harnessvln::jpeg::jpeg_data_url;
use harnessvln::planner::{
    ChatRequest, ContentPart, ImageSlot, LlmClient, LlmConfig, RequestOptions, ResponseFormat,
    Role, RoleTable,
};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;

fn frame(shade: u8) -> String {
    let rgb: Vec<u8> = (0..32 * 24 * 3)
        .map(|i| shade.wrapping_add((i % 251) as u8))
        .collect();
    jpeg_data_url(&rgb, 32, 24, 0).expect("jpeg")
}

/// A plan request as the host builds it (history and current views, labelled) with the
/// built-in tools' definitions, sent with native tool calling on; the reply is a tool call.
fn tool_calling_requests() -> Vec<Captured> {
    let args = serde_json::json!({"direction": "left"});
    let server = FakeOpenAi::start(vec![Scripted::Reply {
        status: 200,
        headers: vec![],
        body: tool_call_completion("navigate_to", &args),
    }]);
    let client = LlmClient::new(LlmConfig {
        base_url: server.base_url(),
        model: "fake-model".into(),
        api_key_env: None,
        native_tools: true,
        ..LlmConfig::default()
    })
    .expect("client");
    let mut parts = vec![ContentPart::Text {
        text: "Task: find a chair.".into(),
    }];
    for k in 0..3u8 {
        parts.push(ContentPart::Image {
            data_url: frame(10 * k),
            caption: Some(format!("History step {} [ob-00000{k}]", 2 * k)),
            slot: ImageSlot::History(2 * u32::from(k)),
        });
    }
    parts.push(ContentPart::Text {
        text: "Step 6 of 500.".into(),
    });
    parts.push(ContentPart::Image {
        data_url: frame(99),
        caption: Some("Current FORWARD view [ob-000004]".into()),
        slot: ImageSlot::Current,
    });
    let mut plan = ChatRequest::new(
        Role::Plan,
        RoleTable::default().plan,
        "You are the planner of an embodied navigation agent.",
        parts,
    );
    plan.tools = harnessvln::tools::builtin_registry()
        .openai_tools()
        .as_array()
        .cloned();
    client.complete(&plan).expect("a tool call");
    server.requests()
}

/// Ground and recover requests, strict schemas on, through the real client.
fn client_requests() -> Vec<Captured> {
    let server = FakeOpenAi::start(vec![
        Scripted::ok(r#"{"target_view": "forward", "bbox_2d": [10, 20, 30, 40]}"#),
        Scripted::ok(r#"{"reason": "blocked ahead", "action": "observe"}"#),
    ]);
    let strict = RequestOptions {
        response_format: Some(ResponseFormat::JsonSchema),
        ..RequestOptions::default()
    };
    let client = LlmClient::new(LlmConfig {
        base_url: server.base_url(),
        model: "fake-model".into(),
        api_key_env: None,
        role_options: BTreeMap::from([(Role::Ground, strict), (Role::Recover, strict)]),
        ..LlmConfig::default()
    })
    .expect("client");
    let ground = ChatRequest::new(
        Role::Ground,
        RoleTable::default().ground,
        "You ground navigation subgoals in images.",
        vec![
            ContentPart::Text {
                text: "Subgoal: the door".into(),
            },
            ContentPart::Image {
                data_url: frame(0),
                caption: Some("Current FORWARD view [ob-000001]".into()),
                slot: ImageSlot::Current,
            },
        ],
    );
    let mut recover = ChatRequest::new(
        Role::Recover,
        RoleTable::default().recover,
        "You help an embodied navigation agent recover.",
        vec![ContentPart::Text {
            text: "Recent failures: collision".into(),
        }],
    );
    recover.action_ids = Some(vec!["observe".into(), "navigate to left".into()]);
    for req in [&ground, &recover] {
        client.complete(req).expect("a reply");
    }
    server.requests()
}

/// Runs the checker on `bodies`; returns its exit status and output.
fn check(dir: &Path, bodies: &[(String, Vec<u8>)]) -> (bool, String) {
    let mut paths: Vec<PathBuf> = Vec::new();
    for (name, body) in bodies {
        let path = dir.join(format!("{name}.json"));
        std::fs::write(&path, body).expect("write body");
        paths.push(path);
    }
    let python = Path::new(PROJECT).join(".venv/bin/python");
    let out = Command::new(&python)
        .arg(Path::new(PROJECT).join("tests/llm/openai_request_check.py"))
        .args(&paths)
        .output()
        .unwrap_or_else(|e| panic!("{}: {e}", python.display()));
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        !text.contains("No module named"),
        "the OpenAI SDK is not installed in the project venv (make test-deps):\n{text}"
    );
    (out.status.success(), text)
}

#[test]
fn captured_requests_validate_against_the_openai_sdk_definition() {
    let dir = temp_dir("openai-types");
    let mut bodies: Vec<(String, Vec<u8>)> = Vec::new();
    let mut roles = BTreeSet::new();
    for (mode, requests) in [
        ("strict", strict_schema_episode("openai-strict")),
        ("tools", tool_calling_requests()),
        ("client", client_requests()),
    ] {
        for (i, r) in requests.iter().enumerate() {
            let v = r.json();
            let role = role_of(r);
            match mode {
                "strict" => assert_eq!(v["response_format"]["json_schema"]["strict"], true),
                "tools" => assert!(
                    v["tools"].as_array().is_some_and(|t| !t.is_empty()),
                    "{role}"
                ),
                _ => assert_eq!(v["response_format"]["type"], "json_schema"),
            }
            roles.insert(format!("{mode} {role}"));
            bodies.push((format!("{mode}-{i:02}-{role}"), r.body.clone()));
        }
    }
    for want in [
        "strict plan",
        "strict verify",
        "strict init",
        "tools plan",
        "client ground",
    ] {
        assert!(roles.contains(want), "no {want} request: {roles:?}");
    }
    assert!(
        bodies.iter().any(|(n, b)| n.contains("plan")
            && String::from_utf8_lossy(b).contains("History step")),
        "no plan request with history images"
    );
    let (ok, text) = check(&dir, &bodies);
    assert!(ok, "{text}");
    assert_eq!(
        text.lines().filter(|l| l.starts_with("ok ")).count(),
        bodies.len(),
        "{text}"
    );
    assert!(text.starts_with("openai 3.51.0"), "{text}");

    // The check refuses what the definition does not allow: an unknown key, a part type
    // it does not know, a string where a number goes.
    let (_, good) = &bodies[0];
    let mut v: serde_json::Value = serde_json::from_slice(good).expect("json");
    let mut bad = Vec::new();
    let mut unknown_key = v.clone();
    unknown_key["top_k"] = 40.into();
    bad.push(unknown_key);
    let mut bad_part = v.clone();
    bad_part["messages"][1]["content"][0]["type"] = "txt".into();
    bad.push(bad_part);
    v["max_tokens"] = "100".into();
    bad.push(v);
    let bad: Vec<(String, Vec<u8>)> = bad
        .into_iter()
        .enumerate()
        .map(|(i, b)| (format!("bad-{i}"), b.to_string().into_bytes()))
        .collect();
    let (ok, text) = check(&dir, &bad);
    assert!(!ok, "{text}");
    assert_eq!(
        text.lines().filter(|l| l.starts_with("refused ")).count(),
        3,
        "{text}"
    );
    assert!(text.contains("top_k is not in the definition"), "{text}");
}
