//! `eval` with an MLLM through the real binary against a loopback OpenAI-compatible server:
//! the planner and endpoint flags reach every episode, `--llm-concurrency 1` holds over two
//! worker processes (the server counts the requests it holds at once), the usage totals are
//! the server's per-call usage summed and priced, and `--planner replay --from` reruns the
//! evaluation from its recordings without one request.

use std::path::{Path, PathBuf};
use std::process::Output;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use serde_json::{Value, json};

use crate::common::episode::{
    PROJECT, assert_ok, harnessvln, init_reply, message_text, plan_reply, role_of, verify_stop,
};
use crate::common::fake_openai::{Captured, FakeOpenAi, Scripted, temp_dir};

const SMOKE: &str = "scenarios/smoke/objectnav-in-view.yaml";

/// Usage the server reports for every answered call.
const PROMPT_TOKENS: u64 = 120_000;
const COMPLETION_TOKENS: u64 = 1_500;

/// A suite folder of two copies of the in-view ObjectNav scenario (named `a` and `b`) with
/// the scenario's own planner left at heuristic: only eval's flags make them MLLM runs.
fn suite(dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(Path::new(PROJECT).join(SMOKE)).expect("read scenario");
    let suite = dir.join("suite");
    std::fs::create_dir_all(&suite).expect("suite dir");
    for name in ["a", "b"] {
        let mut doc: serde_yaml::Value = serde_yaml::from_str(&text).expect("yaml");
        let map = doc.as_mapping_mut().expect("mapping");
        map.insert("name".into(), name.into());
        map.remove("expect");
        std::fs::write(
            suite.join(format!("{name}.yaml")),
            serde_yaml::to_string(&doc).expect("yaml"),
        )
        .expect("write scenario");
    }
    suite
}

/// The plan reply from the plan prompt alone (the two episodes run at once, so no reply may
/// depend on call order): ground the chair, walk to it, ground it again, stop. The first
/// grounding spends the 12 steps of one observation turn; the walk spends more.
pub(crate) fn plan_for(text: &str) -> String {
    let step: u32 = text
        .lines()
        .find_map(|l| l.strip_prefix("Step "))
        .and_then(|l| l.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .unwrap_or(0);
    let last_tool = text
        .lines()
        .find_map(|l| l.strip_prefix("Last tool feedback: "))
        .and_then(|j| serde_json::from_str::<Value>(j).ok())
        .and_then(|f| f["tool"].as_str().map(str::to_string));
    match last_tool.as_deref() {
        Some("ground_target") if step <= 12 => plan_reply("approach target", false),
        Some("ground_target") => plan_reply("request_stop", true),
        _ => plan_reply("ground_target", false),
    }
}

/// The reply to `req` with the fixed usage, after `delay_ms` (so unlimited workers overlap).
fn answer(req: &Captured, delay_ms: u64) -> Scripted {
    let content = match role_of(req) {
        "init" => init_reply(),
        "verify" => verify_stop(),
        _ => {
            let v = req.json();
            plan_for(&message_text(&v["messages"][1]))
        }
    };
    let body = json!({
        "id": "chatcmpl-eval", "object": "chat.completion", "model": "fake",
        "choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": "stop"}],
        "usage": {"prompt_tokens": PROMPT_TOKENS, "completion_tokens": COMPLETION_TOKENS,
                  "total_tokens": PROMPT_TOKENS + COMPLETION_TOKENS}
    })
    .to_string();
    Scripted::Sleep {
        ms: delay_ms,
        then: Box::new(Scripted::Reply {
            status: 200,
            headers: vec![],
            body,
        }),
    }
}

/// A server answering every request, the first with a 429 (one retry), counting the calls
/// it answered with usage.
fn server(delay_ms: u64) -> (FakeOpenAi, Arc<AtomicU64>) {
    let answered = Arc::new(AtomicU64::new(0));
    let first = AtomicBool::new(true);
    let counter = answered.clone();
    let server = FakeOpenAi::start_responder(move |req| {
        if first.swap(false, Ordering::SeqCst) {
            return Scripted::status(429, r#"{"error": "slow down"}"#)
                .with_header("Retry-After", "0");
        }
        counter.fetch_add(1, Ordering::SeqCst);
        answer(req, delay_ms)
    });
    (server, answered)
}

fn eval(suite: &Path, out: &Path, extra: &[&str]) -> Output {
    let mut c = harnessvln();
    c.arg("eval")
        .arg(suite)
        .arg("--out")
        .arg(out)
        .args(["--jobs", "2", "--quiet"])
        .args(extra);
    c.output().expect("spawn harnessvln eval")
}

pub(crate) fn llm_flags(url: &str) -> Vec<String> {
    [
        "--planner",
        "llm",
        "--base-url",
        url,
        "--model",
        "fake-model",
        "--api-key-env",
        "HVLN_TEST_KEY",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

pub(crate) fn read_json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).expect("JSON")
}

/// table.md without its planner usage line (which says what the calls cost).
fn results_table(out: &Path) -> String {
    std::fs::read_to_string(out.join("table.md"))
        .expect("table.md")
        .lines()
        .filter(|l| !l.starts_with("Planner: "))
        .collect::<Vec<_>>()
        .join("\n")
}

pub(crate) fn planner_line(out: &Path) -> String {
    std::fs::read_to_string(out.join("table.md"))
        .expect("table.md")
        .lines()
        .find(|l| l.starts_with("Planner: "))
        .unwrap_or_else(|| panic!("no planner line in {}/table.md", out.display()))
        .to_string()
}

#[test]
fn eval_with_an_mllm_keeps_one_request_in_flight_prices_the_tokens_and_replays_for_free() {
    let dir = temp_dir("eval-llm");
    let suite = suite(&dir);
    let (server, answered) = server(60);
    let out = dir.join("eval");
    let mut flags = llm_flags(&server.base_url());
    flags.extend(
        [
            "--llm-concurrency",
            "1",
            "--price-in",
            "2.5",
            "--price-out",
            "10",
        ]
        .map(String::from),
    );
    let flags: Vec<&str> = flags.iter().map(String::as_str).collect();
    let output = eval(&suite, &out, &flags);
    assert_ok(&output);

    // Two workers, one request at a time.
    let requests = server.requests().len();
    assert!(
        requests >= 10,
        "both episodes called the planner: {requests}"
    );
    assert_eq!(
        server.peak_in_flight(),
        1,
        "two requests were in flight at once"
    );

    // The flags reached every episode and the provenance.
    let summary = read_json(&out.join("summary.json"));
    let prov = &summary["provenance"];
    assert_eq!(prov["planners"], json!(["llm:fake-model"]), "{prov}");
    let overrides: Vec<&str> = prov["overrides"]
        .as_array()
        .expect("overrides")
        .iter()
        .filter_map(Value::as_str)
        .collect();
    for f in [
        "--planner",
        "llm",
        "--model",
        "fake-model",
        "--llm-concurrency",
    ] {
        assert!(overrides.contains(&f), "{f} not in {overrides:?}");
    }
    assert!(overrides.contains(&server.base_url().as_str()));
    for id in ["a", "b"] {
        let run = read_json(&out.join("episodes").join(id).join("run.json"));
        assert_eq!(run["planner"]["kind"], "llm");
        assert_eq!(run["planner"]["api_key_env"], "HVLN_TEST_KEY");
        assert_eq!(run["planner"]["llm_concurrency"], 1);
        let m = read_json(&out.join("episodes").join(id).join("metrics.json"));
        assert_eq!(m["success"], 1, "episode {id}: {m}");
    }

    // Totals are the server's per-call usage summed: every answered call reported the same.
    let n = answered.load(Ordering::SeqCst);
    assert_eq!(n as usize + 1, requests, "one 429, the rest answered");
    let usage = &summary["usage"];
    assert_eq!(usage["calls"], n, "{usage}");
    assert_eq!(usage["retries"], 1, "the 429 was retried once: {usage}");
    assert_eq!(usage["prompt_tokens"], n * PROMPT_TOKENS);
    assert_eq!(usage["completion_tokens"], n * COMPLETION_TOKENS);
    let per_episode: u64 = usage["episodes"]
        .as_array()
        .expect("per-episode usage")
        .iter()
        .map(|e| e["prompt_tokens"].as_u64().expect("tokens"))
        .sum();
    assert_eq!(per_episode, n * PROMPT_TOKENS);
    let roles = usage["by_role"].as_object().expect("by role");
    let role_calls: u64 = roles
        .values()
        .map(|r| r["calls"].as_u64().unwrap_or(0))
        .sum();
    assert_eq!(role_calls, n);
    assert_eq!(roles["init"]["calls"], 2, "one init per episode");
    // Hand computed: 120,000 tokens in at $2.50/M = $0.30, 1,500 out at $10/M = $0.015,
    // so $0.315 a call.
    let cost = usage["cost_usd"].as_f64().expect("cost");
    let expected_cents = (31.5 * n as f64).round();
    assert_eq!(
        (cost * 100.0).round(),
        expected_cents,
        "cost {cost} for {n} calls"
    );
    let line = planner_line(&out);
    assert!(line.contains(&format!("{n} calls (1 retries")), "{line}");
    assert!(
        line.contains(&format!("${:.2}", expected_cents / 100.0)),
        "{line}"
    );

    // Replay: the same table from the recordings, no request, no cost.
    let before = server.requests().len();
    let replayed = dir.join("replay");
    let output = eval(
        &suite,
        &replayed,
        &[
            "--planner",
            "replay",
            "--from",
            out.to_str().expect("path"),
            "--price-in",
            "2.5",
            "--price-out",
            "10",
        ],
    );
    assert_ok(&output);
    assert_eq!(server.requests().len(), before, "the replay sent requests");
    assert_eq!(results_table(&replayed), results_table(&out));
    let r = read_json(&replayed.join("summary.json"));
    assert_eq!(r["usage"]["replay_only"], true, "{}", r["usage"]);
    assert_eq!(r["usage"]["calls"], 0);
    assert_eq!(r["usage"]["replayed_calls"], n, "every call replayed");
    assert_eq!(r["usage"]["cost_usd"], 0.0);
    assert_eq!(
        r["provenance"]["replayed_from"],
        out.display().to_string().as_str()
    );
    assert!(planner_line(&replayed).contains("(replay)"));
}

/// The control: without the limit the same two workers do overlap at this server, so the
/// check above can fail.
#[test]
fn without_a_limit_two_workers_overlap() {
    let dir = temp_dir("eval-llm-free");
    let suite = suite(&dir);
    let (server, _) = server(800);
    let out = dir.join("eval");
    let flags = llm_flags(&server.base_url());
    let mut flags: Vec<&str> = flags.iter().map(String::as_str).collect();
    flags.extend(["--max-steps", "1"]);
    assert_ok(&eval(&suite, &out, &flags));
    assert!(server.peak_in_flight() >= 2, "no overlap without a limit");
}

#[test]
fn a_replay_without_recordings_is_refused_before_anything_runs() {
    let dir = temp_dir("eval-replay-refused");
    let suite = suite(&dir);
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).expect("dir");
    let out = dir.join("out");
    let output = eval(
        &suite,
        &out,
        &[
            "--planner",
            "replay",
            "--from",
            empty.to_str().expect("path"),
        ],
    );
    assert_eq!(output.status.code(), Some(2));
    let err = String::from_utf8_lossy(&output.stderr);
    assert!(
        err.contains("no recorded planner calls") && err.contains("a, b"),
        "{err}"
    );
    let output = eval(&suite, &out, &["--planner", "replay"]);
    assert!(String::from_utf8_lossy(&output.stderr).contains("needs --from"));
    assert!(!out.join("episodes").join("a").exists());
}
