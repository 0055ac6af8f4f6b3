//! Context stays bounded over a long episode with the MLLM planner: no request carries
//! more than 50 images, each image's label is one short line, and the plan request's
//! other text near step 400 is at most 1.2x its text near step 50. Run with `--nocapture`
//! to see the figures.

use crate::common::episode::{
    RoleScript, assert_ok, events, llm_planner, planner, run, transcripts,
};
use crate::common::fake_openai::{FakeOpenAi, temp_dir};
use crate::common::worlds::closed_room_scenario;
use harnessvln::record::DecisionLine;
use serde_json::Value;

/// An image's label (`Waypoint N (...):\nHistory step 14 [ob-000009]`, `Current FORWARD
/// view [ob-000021]`): one per image, so its share grows with the image count, which the
/// cap bounds.
fn is_image_label(part: &str) -> bool {
    part.starts_with("Waypoint ")
        || part.starts_with("History step ")
        || part.starts_with("Current ")
}

/// The plan request made nearest env step `step` (a decision plans at the step the one
/// before it ended on): (that step, prompt text chars, text chars of the request other
/// than image labels (system prompt included), the longest image label per id, images).
fn plan_request_near(
    ev: &[DecisionLine],
    calls: &[Value],
    step: u64,
) -> (u64, usize, usize, usize, u64) {
    let planned_at = |i: usize| {
        if i == 0 { 0 } else { u64::from(ev[i - 1].step) }
    };
    let (i, best) = ev
        .iter()
        .enumerate()
        .filter(|(_, e)| planner(e)["role"] == "plan")
        .min_by_key(|(i, _)| planned_at(*i).abs_diff(step))
        .expect("a plan decision");
    // Pair the decision with its transcript call by the prompt text it recorded (the
    // record joins the stable text and the step's tail; the tail names the step).
    let prompt = planner(best)["prompt"].as_str().unwrap_or("");
    let call = calls
        .iter()
        .find(|c| {
            c["role"] == "plan"
                && c["request"]["text_parts"].as_array().is_some_and(|t| {
                    t.iter()
                        .filter_map(Value::as_str)
                        .any(|p| p.starts_with("Step ") && prompt.ends_with(p))
                })
        })
        .expect("transcript entry of that plan call");
    let parts: Vec<&str> = call["request"]["text_parts"]
        .as_array()
        .map(|t| t.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    let text: usize = parts
        .iter()
        .filter(|p| !is_image_label(p))
        .map(|p| p.len())
        .sum();
    // Per id it names: one picture standing for several ids carries all their labels.
    let longest_label = parts
        .iter()
        .filter(|p| is_image_label(p))
        .map(|p| p.len() / p.matches("[ob-").count().max(1))
        .max()
        .unwrap_or(0);
    (
        planned_at(i),
        prompt.len(),
        text,
        longest_label,
        call["request"]["image_count"].as_u64().unwrap_or(0),
    )
}

#[test]
fn long_episode_context_stays_bounded() {
    let script = RoleScript::explorer();
    let server = FakeOpenAi::start_responder(move |req| script.respond(req));
    let dir = temp_dir("llm-context");
    // JSON is YAML flow syntax.
    let planner = llm_planner(&server.base_url(), 5.0, 1).to_string();
    let scenario = closed_room_scenario(&dir, "long-context", &planner, 450);
    let out = dir.join("run");
    assert_ok(&run(&scenario, &out, &[]));
    let ev = events(&out);
    let calls = transcripts(&out);
    let last_step = ev.last().map(|e| u64::from(e.step)).unwrap_or(0);
    assert!(
        last_step >= 400,
        "the episode must reach step 400 (ended at {last_step})"
    );

    let max_images = calls
        .iter()
        .filter_map(|c| c["request"]["image_count"].as_u64())
        .max()
        .unwrap_or(0);
    let wire_max = server
        .requests()
        .iter()
        .map(|r| r.image_count())
        .max()
        .unwrap_or(0);
    assert!(
        max_images <= 50 && wire_max <= 50,
        "a request carried {max_images} images (wire: {wire_max})"
    );

    let (s50, p50, t50, l50, i50) = plan_request_near(&ev, &calls, 50);
    let (s400, p400, t400, l400, i400) = plan_request_near(&ev, &calls, 400);
    println!(
        "plan request near step 50: planned at step {s50}, prompt {p50} chars, other text {t50} chars, {i50} images (labels up to {l50} chars)"
    );
    println!(
        "plan request near step 400: planned at step {s400}, prompt {p400} chars, other text {t400} chars, {i400} images (labels up to {l400} chars)"
    );
    println!(
        "max images in any request: {max_images} (on the wire: {wire_max}); calls: {}",
        calls.len()
    );
    assert!(i400 > 4, "history images must be sent (got {i400})");
    // Labels are one short line per image, so with at most 50 images their text is bounded.
    assert!(l400 <= 80, "an image label is {l400} chars");
    assert!(
        (t400 as f64) <= 1.2 * t50 as f64,
        "request text grew from {t50} to {t400} chars"
    );
    assert!(
        (p400 as f64) <= 1.2 * p50 as f64,
        "prompt text grew from {p50} to {p400} chars"
    );
}
