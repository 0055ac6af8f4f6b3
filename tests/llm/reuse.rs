//! `--reuse`: after a one-line edit of the plan prompt flow that changes decision 3, a run
//! reusing the recorded episode sends nothing before decision 3 (the loopback server
//! counts), repeats the decisions before it, pays from there, records which calls were
//! reused and what they saved; `compare` names decision 3 as where the requests part. The
//! prefix rule on the library, bad `--reuse` folders, and `eval --reuse` on two episodes.

use std::path::{Path, PathBuf};

use serde_json::{Value, json};

use crate::common::episode::{
    PROJECT, actions, assert_ok, events, harnessvln, init_reply, llm_planner, message_text,
    metrics, role_of, run, scenario_with, transcripts, verify_stop,
};
use crate::common::fake_openai::{Captured, FakeOpenAi, Scripted, refused_port, temp_dir};
use crate::eval_llm::{llm_flags, plan_for, read_json};
use harnessvln::planner::transcript::read_transcript;
use harnessvln::planner::{
    CallSource, ChatRequest, ContentPart, LlmClient, LlmConfig, ReusePlanner, Role, RoleTable,
    Transcript, fallback_for, plan_with_reask,
};

const SMOKE: &str = "scenarios/smoke/objectnav-in-view.yaml";
const PROMPT_TOKENS: u64 = 100_000;
const COMPLETION_TOKENS: u64 = 2_000;
/// The line the edit adds to plan prompts from decision 3 on.
const EDIT: &str = "Look twice before you stop.";

/// Replies from the request alone (never from call order, which reuse changes), with usage.
fn answer(req: &Captured) -> Scripted {
    let content = match role_of(req) {
        "init" => init_reply(),
        "verify" => verify_stop(),
        _ => plan_for(&message_text(&req.json()["messages"][1])),
    };
    let body = json!({
        "id": "chatcmpl-reuse", "object": "chat.completion", "model": "fake",
        "choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": "stop"}],
        "usage": {"prompt_tokens": PROMPT_TOKENS, "completion_tokens": COMPLETION_TOKENS,
                  "total_tokens": PROMPT_TOKENS + COMPLETION_TOKENS}
    });
    Scripted::Reply {
        status: 200,
        headers: vec![],
        body: body.to_string(),
    }
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// A copy of scripts/ whose plan prompt says EDIT from decision 3 on (one line added).
fn edited_scripts(dir: &Path) -> PathBuf {
    let scripts = dir.join("scripts");
    crate::common::scenario_run::copy_dir(&Path::new(PROJECT).join("scripts"), &scripts);
    let plan = scripts.join("prompts/plan.rhai");
    let text = std::fs::read_to_string(&plan).expect("read plan.rhai");
    let anchor = "    let tail = \"Step \" + s.steps + \" of \" + h.max_steps() + \".\\n\";\n";
    let edited = text.replacen(
        anchor,
        &format!("{anchor}    if h.decision() + 1 >= 3 {{ tail += \"{EDIT}\\n\"; }}\n"),
        1,
    );
    assert_ne!(edited, text, "the edit applies to plan.rhai");
    std::fs::write(&plan, edited).expect("write plan.rhai");
    scripts
}

/// What must be the same in a decision the recording answered: what was chosen, what it
/// did, where the agent ended, and the reply it came from.
fn decision_view(e: &harnessvln::record::DecisionLine) -> Value {
    json!({
        "decision": e.decision, "step": e.step, "pose": e.pose, "tool": e.tool, "args": e.args,
        "feedback": e.feedback.as_ref().map(|f| json!(f.status)),
        "reply": e.planner.as_ref().map(|p| p["reply"].clone()),
    })
}

#[test]
fn an_edit_at_decision_3_reuses_the_calls_before_it_and_pays_from_there() {
    let server = FakeOpenAi::start_responder(answer);
    let dir = temp_dir("reuse-episode");
    let scenario = scenario_with(SMOKE, &dir, llm_planner(&server.base_url(), 2.0, 1), 200);
    let recorded = dir.join("recorded");
    assert_ok(&run(&scenario, &recorded, &[]));
    let rec_calls = transcripts(&recorded);
    assert_eq!(server.requests().len(), rec_calls.len());
    let rec_events = events(&recorded);
    assert!(rec_events.len() >= 3, "the episode has a decision 3");
    // Hand count: decision 1 is init + plan, decision 2 one plan.
    let decision = |c: &Value| {
        c["decision"]
            .as_u64()
            .expect("every call names its decision")
    };
    let before_3 = rec_calls.iter().filter(|c| decision(c) < 3);
    assert_eq!(before_3.count(), 3, "{rec_calls:?}");

    let scripts = edited_scripts(&dir);
    let sent_before = server.requests().len();
    let out = dir.join("reused");
    let output = run(
        &scenario,
        &out,
        &[
            "--scripts",
            s(&scripts),
            "--reuse",
            s(&recorded),
            "--price-in",
            "2.5",
            "--price-out",
            "10",
            "--json",
        ],
    );
    assert_ok(&output);
    let new_requests: Vec<Captured> = server.requests().split_off(sent_before);
    let calls = transcripts(&out);

    // Nothing before decision 3 reached the server; everything from it on did.
    for c in &calls {
        let reused = c["record"]["source"] == "reused";
        assert_eq!(reused, decision(c) < 3, "{c}");
    }
    let reused: Vec<&Value> = calls
        .iter()
        .filter(|c| c["record"]["source"] == "reused")
        .collect();
    assert_eq!(reused.len(), 3);
    assert_eq!(new_requests.len(), calls.len() - 3, "the server's count");
    let first_sent = message_text(&new_requests[0].json()["messages"][1]);
    assert!(
        first_sent.contains(EDIT),
        "decision 3's plan request: {first_sent}"
    );
    // Each reused call names the recorded call it stands for, with its reply.
    for (i, c) in reused.iter().enumerate() {
        assert_eq!(c["record"]["reused_from"]["run"], s(&recorded));
        assert_eq!(c["record"]["reused_from"]["call"], i);
        assert_eq!(c["request_hash"], rec_calls[i]["request_hash"]);
        assert_eq!(c["reply_text"], rec_calls[i]["reply_text"]);
    }

    // The decisions before 3 are the recording's.
    let ev = events(&out);
    let view = |e: &[harnessvln::record::DecisionLine]| -> Vec<Value> {
        e.iter().take(2).map(decision_view).collect()
    };
    assert_eq!(view(&ev), view(&rec_events));
    assert_eq!(
        actions(&ev),
        actions(&rec_events),
        "the edit changes no reply"
    );

    // The run says what it reused and what that saved: 3 calls of 100k in + 2k out at
    // $2.50/M and $10/M are 3 x ($0.25 + $0.02) = $0.81.
    let m = metrics(&out);
    assert_eq!(m["usage"]["reused_calls"], 3, "{}", m["usage"]);
    assert_eq!(m["usage"]["calls"], new_requests.len());
    assert_eq!(m["reuse"]["parted_at_decision"], 3, "{}", m["reuse"]);
    assert_eq!(m["reuse"]["parted_at_call"], 3);
    let summary: Value = serde_json::from_slice(&output.stdout).expect("summary JSON");
    let r = &summary["reuse"];
    assert_eq!(r["saved"]["calls"], 3, "{r}");
    assert_eq!(r["saved"]["prompt_tokens"], 3 * PROMPT_TOKENS);
    assert_eq!(r["saved"]["completion_tokens"], 3 * COMPLETION_TOKENS);
    let saved = r["saved_usd"].as_f64().expect("saved_usd");
    assert!((saved - 0.81).abs() < 1e-9, "{saved}");
    let spent = r["spent_usd"].as_f64().expect("spent_usd");
    assert!((spent - 0.27 * new_requests.len() as f64).abs() < 1e-9);

    // compare: the requests part at decision 3 (the actions never do).
    let cmp = harnessvln()
        .args(["compare", s(&recorded), s(&out), "--json"])
        .output()
        .expect("compare");
    assert_ok(&cmp);
    let cmp: Value = serde_json::from_slice(&cmp.stdout).expect("json");
    let req = &cmp["episodes"][0]["requests"];
    assert_eq!(req["status"], "parted", "{cmp}");
    assert_eq!(req["call"], 3);
    assert_eq!(req["a"]["decision"], 3);
    assert_eq!(req["b"]["decision"], 3);
    assert_eq!(req["b"]["role"], "plan");
    let text = harnessvln()
        .args(["compare", s(&recorded), s(&out)])
        .output()
        .expect("compare");
    let text = String::from_utf8_lossy(&text.stdout).into_owned();
    assert!(
        text.contains("first differing request at decision 3"),
        "{text}"
    );
}

/// A bare plan request with `text` (no image: the prefix rule is about requests alone).
fn request(text: &str) -> ChatRequest {
    ChatRequest::new(
        Role::Plan,
        RoleTable::default().plan,
        "system prompt",
        vec![ContentPart::Text { text: text.into() }],
    )
}

fn client(url: String) -> LlmClient {
    LlmClient::new(LlmConfig {
        base_url: url,
        model: "fake-model".into(),
        api_key_env: None,
        timeout_s: 0.5,
        max_retries: 0,
        ..LlmConfig::default()
    })
    .expect("client")
}

const PLAN: &str = r#"{"todo_updates": [], "action": "observe", "stop": false}"#;

#[test]
fn after_the_first_differing_request_nothing_is_reused_even_an_identical_one() {
    let dir = temp_dir("reuse-prefix");
    let server = FakeOpenAi::start_responder(|_| Scripted::ok(PLAN));
    let mut live = client(server.base_url());
    let mut t = Transcript::in_run_dir(&dir).expect("transcript");
    for text in ["one", "two", "three"] {
        let out = plan_with_reask(&mut live, &request(text), 0, None, Some(&mut t));
        assert!(out.value.is_some());
    }
    let recorded = read_transcript(&dir.join("transcripts.jsonl")).expect("read");
    assert_eq!(server.requests().len(), 3);

    let mut reuse = ReusePlanner::new(client(server.base_url()), "rec", recorded);
    let sources: Vec<CallSource> = ["one", "TWO", "three"]
        .iter()
        .map(|text| {
            let out = plan_with_reask(
                &mut reuse,
                &request(text),
                0,
                Some(fallback_for(Role::Plan)),
                None,
            );
            out.records[0].source
        })
        .collect();
    // "three" equals the recorded third request, but the run parted at the second.
    assert_eq!(
        sources,
        [CallSource::Reused, CallSource::Network, CallSource::Network]
    );
    assert_eq!(
        server.requests().len(),
        5,
        "two calls sent after the first reused"
    );
    assert_eq!((reuse.reused(), reuse.parted_at()), (1, Some(1)));
}

#[test]
fn a_recorded_failure_is_asked_again() {
    let dir = temp_dir("reuse-failure");
    let mut gone = client(format!("http://127.0.0.1:{}/v1", refused_port()));
    let mut t = Transcript::in_run_dir(&dir).expect("transcript");
    let out = plan_with_reask(&mut gone, &request("one"), 0, None, Some(&mut t));
    assert!(out.value.is_none(), "the recorded call failed");
    let recorded = read_transcript(&dir.join("transcripts.jsonl")).expect("read");
    let server = FakeOpenAi::start_responder(|_| Scripted::ok(PLAN));
    let mut reuse = ReusePlanner::new(client(server.base_url()), "rec", recorded);
    let out = plan_with_reask(&mut reuse, &request("one"), 0, None, None);
    assert_eq!(out.records[0].source, CallSource::Network);
    assert!(out.value.is_some());
    assert_eq!(server.requests().len(), 1);
}

/// `run --reuse FROM` on an LLM scenario (an endpoint nobody listens on: nothing may be
/// asked); returns (exit code, stderr).
fn refused_run(dir: &Path, from: &Path, extra: &[&str]) -> (Option<i32>, String) {
    let url = format!("http://127.0.0.1:{}/v1", refused_port());
    let scenario = scenario_with(SMOKE, dir, llm_planner(&url, 0.2, 0), 50);
    let out = dir.join("run");
    let mut args = vec!["--reuse", s(from)];
    args.extend_from_slice(extra);
    let output = run(&scenario, &out, &args);
    assert!(
        !out.join("metrics.json").exists(),
        "a refused run leaves no episode behind"
    );
    (
        output.status.code(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

#[test]
fn a_bad_reuse_folder_is_refused_with_what_and_where() {
    let dir = temp_dir("reuse-bad");
    let missing = dir.join("no-such-run");
    let (code, err) = refused_run(&dir, &missing, &[]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("--reuse") && err.contains("is missing"),
        "{err}"
    );
    assert!(err.contains(s(&missing)), "{err}");

    let empty = dir.join("empty-run");
    std::fs::create_dir_all(&empty).expect("mkdir");
    let (code, err) = refused_run(&dir, &empty, &[]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("no transcripts.jsonl"), "{err}");

    std::fs::write(empty.join("transcripts.jsonl"), "{\"call\": 0}\n").expect("write");
    let (code, err) = refused_run(&dir, &empty, &[]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("line 1") && err.contains("transcripts.jsonl"),
        "{err}"
    );

    let (code, err) = refused_run(&dir, &empty, &["--planner", "heuristic"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("use --planner llm"), "{err}");

    #[cfg(unix)]
    {
        let link = dir.join("link-run");
        std::os::unix::fs::symlink(&empty, &link).expect("symlink");
        let (code, err) = refused_run(&dir, &link, &[]);
        assert_eq!(code, Some(2), "{err}");
        assert!(err.contains("symlink"), "{err}");
    }
}

/// A suite of two copies of the in-view scenario, `a` and `b` (plus `extra` more).
fn suite(dir: &Path, names: &[&str]) -> PathBuf {
    let text = std::fs::read_to_string(Path::new(PROJECT).join(SMOKE)).expect("read");
    let suite = dir.join(format!("suite-{}", names.len()));
    std::fs::create_dir_all(&suite).expect("suite dir");
    for name in names {
        let mut doc: serde_yaml::Value = serde_yaml::from_str(&text).expect("yaml");
        let map = doc.as_mapping_mut().expect("mapping");
        map.insert("name".into(), (*name).into());
        map.remove("expect");
        let path = suite.join(format!("{name}.yaml"));
        std::fs::write(path, serde_yaml::to_string(&doc).expect("yaml")).expect("write");
    }
    suite
}

fn eval(suite: &Path, out: &Path, extra: &[String]) -> std::process::Output {
    harnessvln()
        .arg("eval")
        .arg(suite)
        .arg("--out")
        .arg(out)
        .args(["--jobs", "2", "--quiet"])
        .args(extra)
        .output()
        .expect("spawn eval")
}

#[test]
fn eval_reuse_answers_each_episode_from_its_own_recording() {
    let dir = temp_dir("reuse-eval");
    let server = FakeOpenAi::start_responder(answer);
    let two = suite(&dir, &["a", "b"]);
    let mut flags = llm_flags(&server.base_url());
    flags.extend(["--price-in", "2.5", "--price-out", "10"].map(String::from));
    let recorded = dir.join("recorded");
    assert_ok(&eval(&two, &recorded, &flags));
    let n = server.requests().len();
    assert!(n >= 10, "both episodes called the planner: {n}");

    let out = dir.join("reused");
    let mut again = flags.clone();
    again.extend(["--reuse".to_string(), s(&recorded).to_string()]);
    let output = eval(&two, &out, &again);
    assert_ok(&output);
    assert_eq!(
        server.requests().len(),
        n,
        "nothing changed: nothing is sent"
    );
    let table =
        |d: &Path| std::fs::read_to_string(d.join("results.jsonl")).map(|t| t.lines().count());
    assert_eq!(table(&out).ok(), table(&recorded).ok());
    for id in ["a", "b"] {
        let ep = out.join("episodes").join(id);
        let calls = transcripts(&ep);
        assert!(!calls.is_empty());
        let from = recorded.join("episodes").join(id);
        for c in &calls {
            assert_eq!(c["record"]["source"], "reused", "{c}");
            assert_eq!(c["record"]["reused_from"]["run"], s(&from), "episode {id}");
        }
        let (ma, mb) = (metrics(&ep), metrics(&from));
        assert_eq!(ma["success"], mb["success"]);
        assert_eq!(ma["spl"], mb["spl"]);
    }
    let summary = read_json(&out.join("summary.json"));
    assert_eq!(summary["provenance"]["reused_from"], s(&recorded));
    let u = &summary["usage"];
    assert_eq!(u["calls"], 0, "{u}");
    assert_eq!(u["reused_calls"], n);
    assert_eq!(u["replay_only"], false);
    let saved = u["saved_usd"].as_f64().expect("saved_usd");
    assert!(
        (saved - 0.27 * n as f64).abs() < 1e-9,
        "{saved} for {n} calls"
    );
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        stdout.contains(&format!("reuse: {n} of {n} calls answered from")),
        "{stdout}"
    );

    // An episode the recorded evaluation does not hold is refused before anything runs.
    let three = suite(&dir, &["a", "b", "c"]);
    let output = eval(&three, &dir.join("refused"), &again);
    assert_eq!(output.status.code(), Some(2));
    let err = String::from_utf8_lossy(&output.stderr);
    assert!(
        err.contains("--reuse") && err.contains("1 of 3 episodes: c"),
        "{err}"
    );
    assert_eq!(server.requests().len(), n);
}
