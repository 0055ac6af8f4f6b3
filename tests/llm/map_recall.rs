//! The map image and `recall` in real LLM-planner episodes (pybullet world, loopback
//! server): the map is in the plan request, labelled with the ids it shows and decodable
//! at its size; `recall` of a past id puts that view's image into the next request; an
//! unknown id is refused with its reason code; `show_map` brings the map on request.

use std::sync::Mutex;

use crate::common::episode::{
    assert_ok, events, init_reply, message_text, plan_reply, role_of, run, scenario_with,
    verify_stop,
};
use crate::common::fake_openai::{Captured, FakeOpenAi, Scripted, temp_dir};
use base64::Engine;
use serde_json::{Value, json};

/// One scripted plan reply, from the plan prompt's text.
pub(super) type Reply = Box<dyn Fn(&str) -> String + Send + Sync>;

const SMOKE: &str = "scenarios/smoke/objectnav-in-view.yaml";

fn planner_block(base_url: &str, map_image: Option<&str>) -> Value {
    let mut p = json!({"kind": "llm", "base_url": base_url, "model": "fake-model",
        "api_key_env": "HVLN_TEST_KEY", "timeout_s": 5.0, "max_retries": 0});
    if let Some(m) = map_image {
        p["map_image"] = json!(m);
    }
    p
}

/// The user message's parts of a request.
fn parts(req: &Captured) -> Vec<Value> {
    req.json()["messages"][1]["content"]
        .as_array()
        .cloned()
        .unwrap_or_default()
}

/// The image that follows the text part starting with `label`, as (caption, data URL).
pub(super) fn image_after(req: &Captured, label: &str) -> Option<(String, String)> {
    let p = parts(req);
    let i = p
        .iter()
        .position(|x| x["text"].as_str().is_some_and(|t| t.starts_with(label)))?;
    let url = p.get(i + 1)?["image_url"]["url"].as_str()?.to_string();
    Some((p[i]["text"].as_str()?.to_string(), url))
}

pub(super) fn decode(url: &str) -> image::DynamicImage {
    let b64 = url.split_once(',').expect("a data URL").1;
    let bytes = base64::engine::general_purpose::STANDARD
        .decode(b64)
        .unwrap();
    image::load_from_memory(&bytes).expect("the image decodes")
}

/// The plan requests of an episode with the map image in `mode`.
pub(super) fn episode_with_map(tag: &str, mode: &str, plans: Vec<Reply>) -> Vec<Captured> {
    episode(tag, Some(mode), plans).1
}

/// Plans answered in order by `plans` (then a stop); the rest by role.
fn episode(
    tag: &str,
    map_image: Option<&str>,
    plans: Vec<Reply>,
) -> (std::path::PathBuf, Vec<Captured>) {
    let queue = Mutex::new(plans.into_iter().collect::<std::collections::VecDeque<_>>());
    let server = FakeOpenAi::start_responder(move |req| match role_of(req) {
        "init" => Scripted::ok(&init_reply()),
        "verify" => Scripted::ok(&verify_stop()),
        "plan" => {
            let text = message_text(&req.json()["messages"][1]);
            match queue.lock().unwrap().pop_front() {
                Some(f) => Scripted::ok(&f(&text)),
                None => Scripted::ok(&plan_reply("request_stop", true)),
            }
        }
        _ => Scripted::status(500, "no reply scripted"),
    });
    let dir = temp_dir(tag);
    let scenario = scenario_with(
        SMOKE,
        &dir,
        planner_block(&server.base_url(), map_image),
        200,
    );
    let out = dir.join("run");
    assert_ok(&run(&scenario, &out, &[]));
    let plans: Vec<Captured> = server
        .requests()
        .into_iter()
        .filter(|r| role_of(r) == "plan")
        .collect();
    (out, plans)
}

/// A plan reply that grounds the target and keeps the id of the prompt's forward view.
pub(super) fn remember_first_forward(slot: std::sync::Arc<Mutex<String>>) -> Reply {
    Box::new(move |text: &str| {
        let id = text
            .lines()
            .find(|l| l.starts_with("- ob-") && l.ends_with("(forward)"))
            .and_then(|l| l.split_whitespace().nth(1))
            .unwrap_or_default()
            .to_string();
        *slot.lock().unwrap() = id;
        plan_reply("ground_target", false)
    })
}

/// A plan reply that recalls the id `remember_first_forward` kept.
pub(super) fn recall_remembered(slot: std::sync::Arc<Mutex<String>>) -> Reply {
    Box::new(move |_| {
        let id = slot.lock().unwrap().clone();
        json!({"todo_updates": [], "action": {"tool": "recall", "args": {"observation_id": id}}, "stop": false})
            .to_string()
    })
}

fn say(action: &'static str) -> Reply {
    Box::new(move |_| plan_reply(action, false))
}

fn call(tool: &'static str, args: Value) -> Reply {
    Box::new(move |_| {
        json!({"todo_updates": [], "action": {"tool": tool, "args": args}, "stop": false})
            .to_string()
    })
}

#[test]
fn every_decision_the_plan_request_carries_a_labelled_map_image() {
    let (out, plans) = episode(
        "map-every",
        Some("every_decision"),
        vec![
            say("ground_target"),
            say("approach target"),
            say("ground_target"),
        ],
    );
    assert!(plans.len() >= 3, "{} plan requests", plans.len());
    for req in &plans {
        let (caption, url) =
            image_after(req, "Map of the explored area").expect("a map image in the plan request");
        assert!(url.starts_with("data:image/png;base64,"), "{}", &url[..40]);
        let img = decode(&url);
        assert_eq!((img.width(), img.height()), (512, 512));
        // The label names the map's own id and the ids it shows, e.g. the place and the
        // frontiers offered by id.
        let id = caption
            .split_once('[')
            .and_then(|(_, r)| r.split_once(']'))
            .map(|(id, _)| id.to_string())
            .unwrap();
        assert!(id.starts_with("ob-"), "{caption}");
        assert!(caption.contains("pl-"), "places labelled: {caption}");
        // The same picture is in the run folder under its id.
        let file = std::fs::read(out.join(format!("maps/{id}.png"))).expect("maps/<id>.png");
        let sent = base64::engine::general_purpose::STANDARD
            .decode(url.split_once(',').unwrap().1)
            .unwrap();
        assert_eq!(file, sent);
    }
    let noted = events(&out)
        .iter()
        .flat_map(|e| e.events.clone())
        .filter(|n| n.kind == "map_image")
        .count();
    assert!(noted >= plans.len(), "every map recorded: {noted}");
}

#[test]
fn recall_of_a_past_id_shows_its_view_and_an_unknown_id_is_refused() {
    let first = std::sync::Arc::new(Mutex::new(String::new()));
    let remember = remember_first_forward(first.clone());
    let recall = recall_remembered(first.clone());
    let (out, plans) = episode(
        "recall",
        None,
        vec![
            remember,
            say("approach target"),
            recall,
            call("recall", json!({"observation_id": "ob-999999"})),
            say("ground_target"),
        ],
    );
    let id = first.lock().unwrap().clone();
    assert!(id.starts_with("ob-"), "the first forward view: {id:?}");
    let labels: Vec<Value> = parts(&plans[0])
        .into_iter()
        .filter_map(|p| p.get("text").cloned())
        .collect();
    let (_, original) = image_after(&plans[0], &format!("Current FORWARD view [{id}]"))
        .unwrap_or_else(|| panic!("first view {id}: {labels:?}"));
    assert!(
        image_after(&plans[2], "Recalled").is_none(),
        "nothing recalled before the call"
    );
    let (caption, url) = image_after(&plans[3], "Recalled").expect("the recalled view");
    assert!(caption.contains(&format!("[{id}]")), "{caption}");
    assert_eq!(url, original, "the same picture comes back");
    assert!(image_after(&plans[4], "Recalled").is_none(), "shown once");
    let ev = events(&out);
    let refused = ev
        .iter()
        .find(|e| {
            e.validation
                .as_ref()
                .is_some_and(|v| v.reason == "unknown_observation")
        })
        .expect("the unknown id refused");
    assert_eq!(refused.tool.as_deref(), Some("recall"));
    let next = message_text(&plans[4].json()["messages"][1]);
    assert!(
        next.contains("unknown_observation"),
        "the planner is told why"
    );
}

#[test]
fn on_request_the_map_comes_after_show_map_only() {
    let (_out, plans) = episode(
        "map-on-request",
        None,
        vec![
            say("show_map"),
            say("ground_target"),
            say("approach target"),
        ],
    );
    let first = message_text(&plans[0].json()["messages"][1]);
    assert!(first.contains("\"show_map\""), "offered by id");
    assert!(image_after(&plans[0], "Map of the explored area").is_none());
    let (_, url) = image_after(&plans[1], "Map of the explored area").expect("map after show_map");
    assert_eq!(decode(&url).width(), 512);
    assert!(
        image_after(&plans[2], "Map of the explored area").is_none(),
        "once per request"
    );
}
