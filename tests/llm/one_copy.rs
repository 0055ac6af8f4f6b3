//! Each picture once: when the planner looks around twice from the same pose, the forward
//! view of the second look is the same picture as a history step of the first. The server
//! receives it once, labelled with both observation ids, and the run's records count the
//! images that were sent (transcripts and call records) and the tokens the server
//! reported, exactly.

use std::collections::HashSet;

use crate::common::episode::{
    RoleScript, assert_ok, init_reply, llm_planner, plan_reply, run, scenario_with, transcripts,
    verify_stop,
};
use crate::common::fake_openai::{Captured, FakeOpenAi, temp_dir};
use harnessvln::planner::cache::image_hash;

const SMOKE: &str = "scenarios/smoke/objectnav-in-view.yaml";

/// (label before the image, image url) of each image of the user message.
fn labelled_images(req: &Captured) -> Vec<(String, String)> {
    let v = req.json();
    let parts = v["messages"][1]["content"]
        .as_array()
        .cloned()
        .unwrap_or_default();
    let mut out = Vec::new();
    for (i, p) in parts.iter().enumerate() {
        if p["type"] == "image_url" {
            let label = i
                .checked_sub(1)
                .and_then(|j| parts[j]["text"].as_str())
                .unwrap_or("")
                .to_string();
            out.push((
                label,
                p["image_url"]["url"].as_str().unwrap_or("").to_string(),
            ));
        }
    }
    out
}

/// The `[ob-...]` ids a label names.
fn ids_in(label: &str) -> Vec<&str> {
    label
        .split('[')
        .skip(1)
        .filter_map(|s| s.split_once(']').map(|(id, _)| id))
        .filter(|id| id.starts_with("ob-"))
        .collect()
}

#[test]
fn a_history_step_that_is_the_current_view_is_sent_once_with_both_ids() {
    let plans = ["observe", "observe", "observe"]
        .iter()
        .map(|a| plan_reply(a, false))
        .collect();
    let script = RoleScript::new(
        vec![("plan", plans)],
        vec![
            ("init", init_reply()),
            ("plan", plan_reply("request_stop", true)),
            ("verify", verify_stop()),
        ],
    );
    let server = FakeOpenAi::start_responder(move |req| script.respond(req));
    let dir = temp_dir("llm-one-copy");
    let scenario = scenario_with(SMOKE, &dir, llm_planner(&server.base_url(), 5.0, 1), 120);
    let out = dir.join("run");
    assert_ok(&run(&scenario, &out, &[]));
    let requests = server.requests();

    let mut merged = Vec::new();
    for r in &requests {
        let images = labelled_images(r);
        let mut urls = HashSet::new();
        for (label, url) in &images {
            assert!(
                urls.insert(url),
                "a picture sent twice, again under {label:?}"
            );
            if label.contains(" = ") {
                merged.push(label.clone());
            }
        }
        assert_eq!(r.image_count(), images.len());
    }
    // The forward view of a second look from the same pose is a history step of the
    // first one: one copy, both ids, the current view's label included.
    let both = merged
        .iter()
        .find(|l| l.contains("History step ") && l.contains(" = Current FORWARD view [ob-"))
        .unwrap_or_else(|| panic!("no merged history/current label in {merged:?}"));
    let ids = ids_in(both);
    assert!(ids.len() >= 2 && ids[0] != ids[1], "{both}");

    // The records count what was sent: per call, the images, their hashes and the bytes.
    let lines = transcripts(&out);
    assert_eq!(lines.len(), requests.len());
    let mut prompt_tokens = 0;
    for (line, r) in lines.iter().zip(&requests) {
        let sent: Vec<String> = labelled_images(r)
            .iter()
            .map(|(_, url)| image_hash(url))
            .collect();
        let recorded: Vec<String> = line["request"]["image_hashes"]
            .as_array()
            .expect("hashes")
            .iter()
            .filter_map(|h| h.as_str().map(str::to_string))
            .collect();
        assert_eq!(recorded, sent, "call {}", line["call"]);
        assert_eq!(line["request"]["image_count"], sent.len());
        assert_eq!(line["record"]["image_count"], sent.len());
        assert_eq!(line["record"]["request_bytes"], r.body.len());
        let reply = line["reply_text"].as_str().expect("a reply");
        assert_eq!(line["record"]["prompt_tokens"], 100 + reply.len());
        prompt_tokens += 100 + reply.len();
    }
    // Tokens are the server's (the fake reports 100 + the reply's length), summed.
    let metrics = crate::common::episode::metrics(&out);
    assert_eq!(
        metrics["usage"]["prompt_tokens"], prompt_tokens,
        "{metrics}"
    );
}
