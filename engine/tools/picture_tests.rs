//! `recall` and `show_map` through the validate → dispatch pipeline on the Rust test world:
//! each refusal with its reason code, the accepted call next to it, and what the next
//! prompt then gets.

use serde_json::{Value, json};

use super::{builtin_registry, dispatch, update, validate};
use crate::harness::Harness;
use crate::harness::test_support::{
    assert_no_python, harness, harness_config, objectnav, room, test_config,
};
use crate::planner::MapImageMode;
use crate::tool_api::{Feedback, Status};

fn call(tool: &str, args: Value) -> Value {
    json!({"action": {"tool": tool, "args": args}})
}

fn run(h: &mut Harness, proposal: Value) -> (String, Feedback) {
    let registry = builtin_registry();
    let checked = validate(h, &registry, &proposal);
    let reason = checked.reason().to_string();
    let dispatched = dispatch(h, &registry, &checked).expect("dispatch");
    let fb = dispatched.feedback().clone();
    update(h, &dispatched).expect("update");
    (reason, fb)
}

/// One forward view; returns its id.
fn look(h: &mut Harness) -> String {
    let (_, fb) = run(h, call("observe", json!({"views": "forward"})));
    assert_eq!(fb.status, Status::Ok, "{fb:?}");
    fb.measurements["observation_ids"][0]
        .as_str()
        .unwrap()
        .to_string()
}

#[test]
fn show_map_is_refused_when_the_mode_is_off_and_asks_once_on_request() {
    let mut h = harness(room(), objectnav("chair"));
    let (reason, fb) = run(&mut h, call("show_map", json!({})));
    assert_eq!(reason, "map_image_off");
    assert_eq!(fb.status, Status::Rejected);
    assert!(!h.take_map_due());

    h.set_map_image_mode(MapImageMode::OnRequest);
    assert!(!h.take_map_due(), "on request: nothing until asked");
    let offered = super::offered_actions(&h, &builtin_registry());
    assert!(offered.iter().any(|a| a.id == "show_map"));
    let (reason, fb) = run(&mut h, json!({"action": "show_map"}));
    assert_eq!((reason.as_str(), fb.status), ("ok", Status::Ok));
    assert!(h.take_map_due(), "the next prompt carries the map");
    assert!(!h.take_map_due(), "and only the next one");

    h.set_map_image_mode(MapImageMode::EveryDecision);
    assert!(h.take_map_due() && h.take_map_due());
    assert_no_python();
}

#[test]
fn recall_refuses_unknown_ids_and_views_without_a_picture() {
    let mut h = harness(room(), objectnav("chair"));
    let seen = look(&mut h);
    let (reason, _) = run(
        &mut h,
        call("recall", json!({"observation_id": "ob-999999"})),
    );
    assert_eq!(reason, "unknown_observation");
    let (reason, _) = run(&mut h, call("recall", json!({"place_id": "pl-9999"})));
    assert_eq!(reason, "unknown_place");
    let (reason, _) = run(&mut h, call("recall", json!({"entity_id": "en-9999"})));
    assert_eq!(reason, "unknown_entity");
    let (reason, _) = run(&mut h, call("recall", json!({})));
    assert_eq!(reason, "invalid_arguments");
    let (reason, _) = run(
        &mut h,
        call(
            "recall",
            json!({"observation_id": seen, "place_id": "pl-0001"}),
        ),
    );
    assert_eq!(reason, "invalid_arguments", "one id at a time");
    // A navigation view keeps only depth: nothing to show.
    h.capture_navigation().unwrap();
    let nav = h.views().all().last().unwrap().id.clone();
    assert!(h.views().frame(&nav).is_none());
    let (reason, _) = run(&mut h, call("recall", json!({"observation_id": nav})));
    assert_eq!(reason, "no_picture");
    assert!(h.pending_recalls().is_empty());
    assert_no_python();
}

#[test]
fn a_recalled_view_waits_for_the_next_prompt_once() {
    let mut h = harness(room(), objectnav("chair"));
    let first = look(&mut h);
    let (reason, fb) = run(&mut h, call("recall", json!({"observation_id": first})));
    assert_eq!(reason, "ok");
    assert_eq!(fb.measurements["observation_id"], first.as_str());
    assert!(fb.evidence_ids.contains(&first), "{:?}", fb.evidence_ids);
    // Asked twice, shown once.
    run(&mut h, call("recall", json!({"observation_id": first})));
    let recalled = h.take_recalls();
    assert_eq!(recalled.len(), 1);
    assert_eq!(recalled[0].observation_id, first);
    assert_eq!(recalled[0].view, "forward");
    assert!(h.take_recalls().is_empty(), "handed out once");
    let url = h.picture_data_url(&first, 320).unwrap().unwrap();
    assert!(url.starts_with("data:image/jpeg;base64,"));
    assert_no_python();
}

#[test]
fn the_best_view_of_a_place_is_its_most_recent_picture() {
    let mut h = harness(room(), objectnav("chair"));
    look(&mut h);
    h.consolidate_graph().unwrap();
    let second = look(&mut h);
    let place = h.consolidate_graph().unwrap().expect("a place");
    let (reason, fb) = run(&mut h, call("recall", json!({"place_id": place})));
    assert_eq!(reason, "ok", "{fb:?}");
    assert_eq!(fb.measurements["observation_id"], second.as_str());
    assert_eq!(fb.measurements["asked_for"], place.as_str());
    assert_no_python();
}

#[test]
fn a_recall_the_image_budget_cannot_hold_is_refused() {
    let mut cfg = test_config();
    cfg.context.max_images = 3;
    let mut h = harness_config(room(), objectnav("chair"), Default::default(), cfg);
    let a = look(&mut h);
    let b = look(&mut h);
    // One current view + room for a map: one recall fits, a second does not.
    let (reason, _) = run(&mut h, call("recall", json!({"observation_id": a})));
    assert_eq!(reason, "ok");
    let (reason, fb) = run(&mut h, call("recall", json!({"observation_id": b})));
    assert_eq!(reason, "image_budget", "{fb:?}");
    assert_no_python();
}
