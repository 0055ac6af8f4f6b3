//! Each built-in tool's check, through the one validate → token → dispatch pipeline, on a
//! harness over the Rust test world: every refusal with its reason code, the accepted call
//! next to it, and the runs whose outcome a check cannot decide (stop validation, sensor
//! failures). No interpreter is started.

use serde_json::{Value, json};

use super::{builtin_registry, dispatch, update, validate};
use crate::geometry::test_sensors::BoxSensors;
use crate::harness::Harness;
use crate::harness::test_support::{
    assert_no_python, fault_on_first_call, harness, harness_with, instruction, objectnav, room,
};
use crate::scenario::FaultKind;
use crate::tool_api::{Feedback, Status};

pub(super) fn call(tool: &str, args: Value) -> Value {
    json!({"action": {"tool": tool, "args": args}})
}

/// The reason code validation gives a proposal ("ok" when it passes).
pub(super) fn verdict(h: &mut Harness, proposal: Value) -> String {
    let registry = builtin_registry();
    let checked = validate(h, &registry, &proposal);
    checked.reason().to_string()
}

/// Validate, dispatch and apply a proposal, as the loop does; the feedback.
pub(super) fn run(h: &mut Harness, proposal: Value) -> Feedback {
    let registry = builtin_registry();
    let checked = validate(h, &registry, &proposal);
    let dispatched = dispatch(h, &registry, &checked).expect("dispatch");
    let fb = dispatched.feedback().clone();
    update(h, &dispatched).expect("update");
    fb
}

pub(super) fn observe(h: &mut Harness) -> Feedback {
    let fb = run(h, call("observe", json!({"views": "forward"})));
    assert_eq!(fb.status, Status::Ok, "{fb:?}");
    fb
}

/// The room with a chair on the far side, straight ahead of the agent.
fn room_with_chair() -> BoxSensors {
    room().with_object("chair", [4.4, 1.7], [4.9, 2.3])
}

#[test]
fn proposals_that_name_no_call_are_refused() {
    let mut h = harness(room(), objectnav("chair"));
    assert_eq!(verdict(&mut h, json!([1, 2])), "malformed_proposal");
    assert_eq!(
        verdict(&mut h, json!({"action": {"args": {}}})),
        "malformed_proposal"
    );
    assert_eq!(verdict(&mut h, json!({"action": "a99"})), "unknown_action");
    assert_eq!(verdict(&mut h, call("teleport", json!({}))), "unknown_tool");
    assert_no_python();
}

#[test]
fn perception_and_memory_tools_check_only_their_arguments() {
    let mut h = harness(room_with_chair(), objectnav("chair"));
    for (tool, good, bad) in [
        ("observe", json!({"views": "four"}), json!({"views": 4})),
        ("observe_panorama", json!({}), json!({"views": "four"})),
        (
            "retrieve_memory",
            json!({"query": "chair"}),
            json!({"query": 3}),
        ),
        (
            "ground_target",
            json!({"query": "chair"}),
            json!({"query": ["chair"]}),
        ),
        ("request_stop", json!({}), json!({"bbox_2d": "middle"})),
    ] {
        assert_eq!(verdict(&mut h, call(tool, good)), "ok", "{tool}");
        assert_eq!(
            verdict(&mut h, call(tool, bad.clone())),
            "invalid_arguments",
            "{tool} {bad}"
        );
    }
    assert_no_python();
}

#[test]
fn query_depth_needs_a_current_view_or_a_grounding() {
    let mut h = harness(room_with_chair(), objectnav("chair"));
    assert_eq!(
        verdict(&mut h, call("query_depth", json!({}))),
        "missing_evidence"
    );
    let ob = observe(&mut h).evidence_ids[0].clone();
    let fb = run(&mut h, call("query_depth", json!({"observation_id": ob})));
    assert_eq!(fb.status, Status::Ok, "{fb:?}");
    run(
        &mut h,
        call(
            "navigate_to",
            json!({"direction": "forward", "distance_m": 0.5}),
        ),
    );
    assert_eq!(
        verdict(&mut h, call("query_depth", json!({"observation_id": ob}))),
        "stale_observation"
    );
    assert_no_python();
}

#[test]
fn navigate_to_resolves_its_target_or_says_why_not() {
    let mut h = harness(room(), objectnav("chair"));
    assert_eq!(
        verdict(&mut h, call("navigate_to", json!({"target": [3.0, 2.0]}))),
        "target_unknown_space"
    );
    observe(&mut h);
    assert_eq!(
        verdict(&mut h, call("navigate_to", json!({"target": [3.0, 2.0]}))),
        "ok"
    );
    // Outside the room, behind the far wall: nothing known there.
    assert_eq!(
        verdict(&mut h, call("navigate_to", json!({"target": [7.0, 2.0]}))),
        "target_unknown_space"
    );
    assert_eq!(
        verdict(&mut h, call("navigate_to", json!({}))),
        "invalid_arguments"
    );
    assert_eq!(
        verdict(&mut h, call("navigate_to", json!({"entity_id": "en-0009"}))),
        "unknown_entity"
    );
    assert_eq!(
        verdict(&mut h, call("navigate_to", json!({"place_id": "pl-0009"}))),
        "unknown_place"
    );
    assert_eq!(
        verdict(&mut h, call("navigate_to", json!({"frontier": 99}))),
        "unknown_frontier"
    );
    assert_eq!(
        verdict(&mut h, call("navigate_to", json!({"direction": "up"}))),
        "invalid_arguments"
    );
    // Behind the agent nothing is known yet: no free space to walk into.
    assert_eq!(
        verdict(&mut h, call("navigate_to", json!({"direction": "behind"}))),
        "no_free_space"
    );
    let fb = run(&mut h, call("navigate_to", json!({"target": [3.0, 2.0]})));
    assert_eq!(fb.status, Status::Ok, "{fb:?}");
    assert!(h.pose().dist_to([3.0, 2.0]) < 0.3, "{:?}", h.pose());
    assert_no_python();
}

#[test]
fn backtrack_goes_only_to_a_remembered_place() {
    let mut h = harness(room(), objectnav("chair"));
    assert_eq!(
        verdict(&mut h, call("backtrack", json!({"place_id": "pl-0001"}))),
        "unknown_place"
    );
    observe(&mut h);
    let start_place = h.consolidate_graph().expect("graph").expect("a place");
    run(&mut h, call("navigate_to", json!({"target": [3.0, 2.0]})));
    assert_eq!(
        verdict(&mut h, call("backtrack", json!({"place_id": start_place}))),
        "ok"
    );
    let fb = run(&mut h, call("backtrack", json!({"place_id": start_place})));
    assert_eq!(fb.status, Status::Ok, "{fb:?}");
    assert!(h.pose().dist_to([1.0, 2.0]) < 0.5);
    assert_no_python();
}

#[test]
fn a_token_runs_once_and_only_on_the_state_it_was_checked_on() {
    let mut h = harness(room(), objectnav("chair"));
    let registry = builtin_registry();
    let recall = call("retrieve_memory", json!({"query": "chair"}));
    let first = validate(&mut h, &registry, &recall);
    let fb = dispatch(&mut h, &registry, &first).expect("dispatch");
    assert_eq!(fb.feedback().status, Status::Ok);
    let again = dispatch(&mut h, &registry, &first).expect("dispatch");
    assert_eq!(again.feedback().failure_kind(), Some("already_dispatched"));
    // Checked, then the state changes (a look updates the map): validate again.
    let stale = validate(&mut h, &registry, &recall);
    observe(&mut h);
    let late = dispatch(&mut h, &registry, &stale).expect("dispatch");
    assert_eq!(late.feedback().failure_kind(), Some("stale_proposal"));
    assert_no_python();
}

/// Ground the task target in the current view and walk up to it, as the offline planner
/// does; the entity id of the grounding.
fn ground_and_approach(h: &mut Harness, query: &str) -> String {
    observe(h);
    let fb = run(h, call("ground_target", json!({"query": query})));
    assert_eq!(fb.status, Status::Ok, "{fb:?}");
    h.consolidate_graph().expect("graph");
    let entity = h
        .graph()
        .entities()
        .next()
        .expect("the grounded object is in the graph")
        .entity_id
        .clone();
    let fb = run(h, call("navigate_to", json!({"entity_id": entity})));
    assert_eq!(fb.status, Status::Ok, "{fb:?}");
    observe(h);
    let fb = run(h, call("ground_target", json!({"query": query})));
    assert_eq!(fb.status, Status::Ok, "{fb:?}");
    entity
}

#[test]
fn a_stop_by_the_target_is_accepted() {
    let mut h = harness(room_with_chair(), objectnav("chair"));
    ground_and_approach(&mut h, "chair");
    let fb = run(&mut h, json!({"stop": true}));
    assert_eq!(fb.status, Status::Ok, "{fb:?}");
    assert!(h.is_terminal() && h.terminal().unwrap().stopped);
    assert_no_python();
}

#[test]
fn a_stop_at_a_lookalike_is_refused_by_the_verifier_then_cooled_down() {
    // An armchair the detector reports as a chair; the verifier sees what it is.
    let sensors = room().with_lookalike("armchair", "chair", [4.4, 1.7], [4.9, 2.3]);
    let mut h = harness(sensors, objectnav("chair"));
    ground_and_approach(&mut h, "chair");
    let fb = run(&mut h, json!({"stop": true}));
    assert_eq!(fb.failure_kind(), Some("stop_semantic_failed"), "{fb:?}");
    assert!(!h.is_terminal());
    let fb = run(&mut h, json!({"stop": true}));
    assert_eq!(fb.failure_kind(), Some("stop_cooldown"), "{fb:?}");
    assert_no_python();
}

#[test]
fn a_stop_from_across_the_room_is_refused_on_depth() {
    let mut h = harness(room_with_chair(), objectnav("chair"));
    observe(&mut h);
    let fb = run(&mut h, call("ground_target", json!({"query": "chair"})));
    assert_eq!(fb.status, Status::Ok, "{fb:?}");
    let fb = run(&mut h, json!({"stop": true}));
    assert_eq!(fb.failure_kind(), Some("stop_geometric_failed"), "{fb:?}");
    assert_no_python();
}

/// An instruction episode walked to its endpoint; `give_up_final` blocks the last segment.
fn route_walked(give_up_final: bool) -> Harness {
    let mut h = harness(
        room(),
        instruction("Walk to the far wall, then stop by it."),
    );
    h.init_todos(&json!({"todos": [
        {"text": "walk to the far wall", "kind": "route"},
        {"text": "stop by the far wall", "kind": "route"},
    ]}));
    if give_up_final {
        h.apply_todo_updates(&json!({"todo_updates": [
            {"todo_id": "todo-2", "status": "blocked", "reason": "the wall cannot be reached"}
        ]}))
        .expect("the updates serialise");
    }
    observe(&mut h);
    run(&mut h, call("navigate_to", json!({"target": [4.5, 2.0]})));
    h
}

#[test]
fn a_route_stop_needs_its_final_segment_not_given_up() {
    let mut h = route_walked(true);
    let fb = run(&mut h, json!({"stop": true}));
    assert_eq!(fb.failure_kind(), Some("stop_progress_failed"), "{fb:?}");
    let mut h = route_walked(false);
    let fb = run(&mut h, json!({"stop": true}));
    assert_eq!(fb.status, Status::Ok, "{fb:?}");
    assert_no_python();
}

#[test]
fn a_sensor_exception_is_failed_feedback_with_its_traceback() {
    let faults = fault_on_first_call("ground_target", FaultKind::PythonException);
    let mut h = harness_with(room_with_chair(), objectnav("chair"), faults);
    observe(&mut h);
    let fb = run(&mut h, call("ground_target", json!({"query": "chair"})));
    assert_eq!(fb.status, Status::Failed);
    assert_eq!(fb.failure_kind(), Some("python_exception"));
    let json = fb.to_json();
    assert!(
        json["measurements"]["traceback"]
            .as_str()
            .is_some_and(|t| t.contains("raise_fault")),
        "{json}"
    );
    // The next call is not faulted and grounds the chair.
    let fb = run(&mut h, call("ground_target", json!({"query": "chair"})));
    assert_eq!(fb.status, Status::Ok, "{fb:?}");
    assert_no_python();
}
