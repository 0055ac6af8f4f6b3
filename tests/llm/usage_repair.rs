//! Acceptance: a loopback server that reports token usage (cached tokens included) and
//! refuses the first request carrying history images with an image-cap error. Through the
//! real binary's `eval`: the usage totals of summary.json and metrics.json are the sums of
//! what the server reported, the image cap is repaired by dropping history (current views
//! kept), and the price table gives the money to the cent.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use serde_json::{Value, json};

use super::eval_llm::{llm_flags, plan_for, planner_line, read_json};
use crate::common::episode::{
    PROJECT, assert_ok, harnessvln, init_reply, message_text, role_of, verify_stop,
};
use crate::common::fake_openai::{Captured, FakeOpenAi, Scripted, temp_dir};

/// What the server reports for every answered call.
const PROMPT: u64 = 120_000;
const CACHED: u64 = 80_000;
const COMPLETION: u64 = 1_500;

/// One copy of the in-view ObjectNav scenario, planner left at heuristic (the flags make it
/// an MLLM run).
fn one_episode_suite(dir: &Path) -> PathBuf {
    let text =
        std::fs::read_to_string(Path::new(PROJECT).join("scenarios/smoke/objectnav-in-view.yaml"))
            .expect("read scenario");
    let mut doc: serde_yaml::Value = serde_yaml::from_str(&text).expect("yaml");
    let map = doc.as_mapping_mut().expect("mapping");
    map.insert("name".into(), "only".into());
    map.remove("expect");
    let suite = dir.join("suite");
    std::fs::create_dir_all(&suite).expect("suite dir");
    std::fs::write(
        suite.join("only.yaml"),
        serde_yaml::to_string(&doc).expect("yaml"),
    )
    .expect("write scenario");
    suite
}

/// The label (text part) before each image of a request, in order.
fn image_labels(req: &Captured) -> Vec<String> {
    let mut out = Vec::new();
    for m in req.json()["messages"].as_array().into_iter().flatten() {
        let Some(parts) = m["content"].as_array() else {
            continue;
        };
        for (i, p) in parts.iter().enumerate() {
            if p["type"] == "image_url" {
                let label = i
                    .checked_sub(1)
                    .and_then(|j| parts[j]["text"].as_str())
                    .unwrap_or("");
                out.push(label.to_string());
            }
        }
    }
    out
}

fn has_history(req: &Captured) -> bool {
    image_labels(req).iter().any(|l| l.contains("History step"))
}

#[derive(Default)]
struct Tally {
    answered: AtomicU64,
    prompt: AtomicU64,
    cached: AtomicU64,
    completion: AtomicU64,
    /// Index (arrival order) of the request refused for its images.
    refused_at: Mutex<Option<usize>>,
    seen: AtomicU64,
}

fn server() -> (FakeOpenAi, Arc<Tally>) {
    let tally = Arc::new(Tally::default());
    let t = tally.clone();
    let server = FakeOpenAi::start_responder(move |req| {
        let index = t.seen.fetch_add(1, Ordering::SeqCst) as usize;
        let mut refused = t.refused_at.lock().expect("lock");
        if refused.is_none() && has_history(req) {
            *refused = Some(index);
            let cap = req.image_count() - 1;
            let body = json!({"object": "error", "type": "BadRequestError", "code": 400,
                "message": format!("At most {cap} image(s) may be provided in one request.")});
            return Scripted::status(400, &body.to_string());
        }
        drop(refused);
        let content = match role_of(req) {
            "init" => init_reply(),
            "verify" => verify_stop(),
            _ => plan_for(&message_text(&req.json()["messages"][1])),
        };
        t.answered.fetch_add(1, Ordering::SeqCst);
        t.prompt.fetch_add(PROMPT, Ordering::SeqCst);
        t.cached.fetch_add(CACHED, Ordering::SeqCst);
        t.completion.fetch_add(COMPLETION, Ordering::SeqCst);
        let body = json!({
            "id": "chatcmpl-usage", "object": "chat.completion", "model": "fake",
            "choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": "stop"}],
            "usage": {"prompt_tokens": PROMPT, "completion_tokens": COMPLETION,
                      "total_tokens": PROMPT + COMPLETION,
                      "prompt_tokens_details": {"cached_tokens": CACHED}}
        });
        Scripted::Reply {
            status: 200,
            headers: vec![],
            body: body.to_string(),
        }
    });
    (server, tally)
}

#[test]
fn usage_totals_are_the_servers_sums_the_image_cap_is_repaired_and_the_cost_is_exact() {
    let dir = temp_dir("usage-repair");
    let suite = one_episode_suite(&dir);
    let prices = dir.join("prices.yaml");
    std::fs::write(
        &prices,
        "models:\n  fake-model:\n    input_usd_per_million: 2.5\n    output_usd_per_million: 10\n    cached_input_usd_per_million: 1.25\n",
    )
    .expect("write prices");
    let (server, tally) = server();
    let out = dir.join("eval");
    let mut c = harnessvln();
    c.arg("eval")
        .arg(&suite)
        .arg("--out")
        .arg(&out)
        .args(["--jobs", "1", "--quiet", "--prices"])
        .arg(&prices)
        .args(llm_flags(&server.base_url()));
    assert_ok(&c.output().expect("spawn eval"));

    let reqs = server.requests();
    let n = tally.answered.load(Ordering::SeqCst);
    assert!(n >= 5, "init, plans and verify were answered: {n}");
    assert_eq!(
        reqs.len() as u64,
        n + 1,
        "one refusal, every other request answered"
    );

    // The refusal was repaired by dropping history: fewer images, current views kept.
    let at = tally
        .refused_at
        .lock()
        .expect("lock")
        .expect("a request carried history images");
    let (refused, retried) = (image_labels(&reqs[at]), image_labels(&reqs[at + 1]));
    assert_eq!(
        retried.len() + 1,
        refused.len(),
        "{refused:?} -> {retried:?}"
    );
    assert_eq!(reqs[at + 1].image_count(), refused.len() - 1);
    let current: Vec<&String> = refused.iter().filter(|l| l.contains("Current")).collect();
    assert!(!current.is_empty());
    for c in &current {
        assert!(retried.contains(c), "{c} was dropped: {retried:?}");
    }
    let history = |labels: &[String]| -> Vec<String> {
        labels
            .iter()
            .filter(|l| l.contains("History step"))
            .map(|l| l.rsplit('\n').next().unwrap_or(l).to_string())
            .collect()
    };
    let (h_before, h_after) = (history(&refused), history(&retried));
    assert_eq!(
        h_after.as_slice(),
        &h_before[1..],
        "the oldest history image went"
    );

    // The transcript records the repair, and later calls start under the learned cap.
    let episode = out.join("episodes").join("only");
    let transcript = crate::common::episode::transcripts(&episode);
    let repairs: Vec<&Value> = transcript
        .iter()
        .flat_map(|e| e["record"]["repairs"].as_array().into_iter().flatten())
        .collect();
    let first = repairs.first().expect("a repair was recorded");
    assert_eq!(first["kind"], "image_limit");
    assert_eq!(first["learned"], false);
    assert_eq!(first["images_before"], refused.len());
    assert_eq!(first["images_after"], refused.len() - 1);
    assert_eq!(first["limit"], refused.len() - 1);
    assert!(repairs[1..].iter().all(|r| r["learned"] == true));

    // Totals: the sums of what the server reported, in summary.json and metrics.json.
    let summary = read_json(&out.join("summary.json"));
    let usage = &summary["usage"];
    assert_eq!(usage["calls"], n, "{usage}");
    assert_eq!(usage["retries"], 1, "the refused attempt: {usage}");
    assert_eq!(usage["failed_calls"], 0, "the repaired call succeeded");
    let (prompt, cached, completion) = (
        tally.prompt.load(Ordering::SeqCst),
        tally.cached.load(Ordering::SeqCst),
        tally.completion.load(Ordering::SeqCst),
    );
    assert_eq!(usage["prompt_tokens"], prompt);
    assert_eq!(usage["cached_tokens"], cached);
    assert_eq!(usage["completion_tokens"], completion);
    assert_eq!(usage["cached_share"], 0.6667, "80k of 120k");
    let ep = &usage["episodes"][0];
    assert_eq!(
        (
            &ep["prompt_tokens"],
            &ep["cached_tokens"],
            &ep["completion_tokens"]
        ),
        (&json!(prompt), &json!(cached), &json!(completion))
    );
    let roles = usage["by_role"].as_object().expect("by role");
    let sum = |k: &str| -> u64 { roles.values().map(|r| r[k].as_u64().unwrap_or(0)).sum() };
    assert_eq!((sum("calls"), sum("cached_tokens")), (n, cached));
    let metrics = read_json(&episode.join("metrics.json"));
    assert_eq!(metrics["success"], 1, "{metrics}");
    let m = &metrics["usage"];
    assert_eq!(
        (
            &m["calls"],
            &m["prompt_tokens"],
            &m["cached_tokens"],
            &m["completion_tokens"]
        ),
        (
            &json!(n),
            &json!(prompt),
            &json!(cached),
            &json!(completion)
        )
    );

    // Money, by hand: per call 40,000 uncached in at $2.50/M = $0.10, 80,000 cached at
    // $1.25/M = $0.10, 1,500 out at $10/M = $0.015: $0.215 a call.
    let cost = usage["cost_usd"].as_f64().expect("priced");
    let cents = (21.5 * n as f64).round();
    assert_eq!((cost * 100.0).round(), cents, "cost {cost} for {n} calls");
    assert_eq!(
        ep["cost_usd"].as_f64().map(|c| (c * 100.0).round()),
        Some(cents)
    );
    let line = planner_line(&out);
    assert!(line.contains("(67% cached)"), "{line}");
    assert!(line.contains(&format!("${:.2}", cents / 100.0)), "{line}");
}
