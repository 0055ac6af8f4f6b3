//! Every check of validation on a harness over the Rust test world: each refusal with its
//! reason code, and the passing case next to it. No interpreter is started.

use serde_json::json;

use super::*;
use crate::geometry::test_sensors::BoxSensors;
use crate::geometry::testworld::BoxWorld;
use crate::graph::{EntityObservation, FailureTarget};
use crate::harness::FaultPlan;
use crate::harness::Harness;
use crate::harness::test_support::{
    assert_no_python, harness, harness_config, objectnav, room, test_config,
};
use crate::state::{Action, Pose2, ViewLabel};

/// Take the forward view where the agent stands and make it the current one.
fn look(h: &mut Harness) -> String {
    let pose = h.pose();
    let obs = h.capture(ViewLabel::Forward, pose, false).expect("render");
    h.views_taken(std::slice::from_ref(&obs.id), pose, false);
    obs.id
}

/// A graph entity of `category` at `xy`, seen in the current view.
fn entity(h: &mut Harness, category: &str, xy: [f64; 2]) -> String {
    let observation_id = look(h);
    h.push_pending_entity(EntityObservation {
        category: category.into(),
        aliases: Vec::new(),
        position: xy,
        confidence: 0.9,
        observation_id,
        floor: h.floors().number(),
    });
    h.consolidate_graph().expect("consolidate");
    h.graph()
        .entities()
        .find(|e| e.category == category)
        .map(|e| e.entity_id.clone())
        .expect("the entity was consolidated")
}

fn code<T>(r: Result<T, Rejection>) -> &'static str {
    match r {
        Ok(_) => "ok",
        Err(e) => e.code(),
    }
}

#[test]
fn provenance_refuses_unknown_ids_and_accepts_known_ones() {
    let mut h = harness(room(), objectnav("chair"));
    let ob = look(&mut h);
    let check = |h: &Harness, tool: &str, args| code(check_provenance(h, tool, &args));
    assert_eq!(
        check(&h, "navigate_to", json!({"evidence_ids": ["ob-999999"]})),
        "unknown_evidence"
    );
    assert_eq!(
        check(&h, "navigate_to", json!({"evidence_ids": [ob]})),
        "ok"
    );
    assert_eq!(
        check(&h, "query_depth", json!({"observation_id": "ob-424242"})),
        "unknown_observation"
    );
    assert_eq!(
        check(&h, "query_depth", json!({"observation_id": ob})),
        "ok"
    );
    assert_eq!(
        check(&h, "navigate_to", json!({"entity_id": "en-0042"})),
        "unknown_entity"
    );
    assert_eq!(
        check(&h, "backtrack", json!({"place_id": "pl-0042"})),
        "unknown_place"
    );
    assert_eq!(check(&h, "query_depth", json!({})), "missing_evidence");
    assert_no_python();
}

#[test]
fn provenance_refuses_a_measurement_of_a_view_from_another_pose() {
    let mut h = harness(room(), objectnav("chair"));
    let ob = look(&mut h);
    h.env_step(Action::MoveForward, false).expect("step");
    let r = check_provenance(&h, "query_depth", &json!({"observation_id": ob}));
    assert_eq!(code(r.clone()), "stale_observation");
    assert!(r.unwrap_err().detail.contains("observe again"));
    // Citing it as evidence is still fine: it names a real observation.
    assert_eq!(
        code(check_provenance(
            &h,
            "navigate_to",
            &json!({"evidence_ids": [ob]})
        )),
        "ok"
    );
    assert_no_python();
}

#[test]
fn subgoal_refuses_another_todo_and_an_approach_to_the_wrong_category() {
    let mut h = harness(room(), objectnav("chair"));
    h.init_todos(&json!({"todos": [
        {"text": "find the chair", "kind": "object"},
        {"text": "stop by it", "kind": "object"},
    ]}));
    let active = h
        .progress()
        .active()
        .expect("first todo active")
        .todo_id
        .clone();
    let other = h.progress().items()[1].todo_id.clone();
    let r = check_subgoal(&h, "navigate_to", &json!({"todo_id": other}));
    assert_eq!(code(r.clone()), "subgoal_mismatch");
    assert!(r.unwrap_err().detail.contains(&active));
    assert_eq!(
        code(check_subgoal(
            &h,
            "navigate_to",
            &json!({"todo_id": active})
        )),
        "ok"
    );

    let sofa = entity(&mut h, "sofa", [3.0, 2.0]);
    let r = check_subgoal(&h, "navigate_to", &json!({"entity_id": sofa}));
    assert_eq!(code(r.clone()), "subgoal_mismatch");
    assert!(r.unwrap_err().detail.contains("is a sofa"));
    let chair = entity(&mut h, "chair", [3.0, 3.0]);
    assert_eq!(
        code(check_subgoal(
            &h,
            "navigate_to",
            &json!({"entity_id": chair})
        )),
        "ok"
    );
    assert_no_python();
}

#[test]
fn failure_history_refuses_a_target_with_an_applicable_failure() {
    let mut h = harness(room(), objectnav("chair"));
    let chair = entity(&mut h, "chair", [3.0, 2.0]);
    let args = json!({"entity_id": chair});
    assert_eq!(code(check_failure_history(&h, "navigate_to", &args)), "ok");
    let target = FailureTarget::Entity {
        entity_id: chair.clone(),
    };
    h.annotate_failure(&target, "unreachable", "ev-000001");
    let r = check_failure_history(&h, "navigate_to", &args);
    assert_eq!(code(r.clone()), "failure_history");
    assert!(r.unwrap_err().detail.contains("`unreachable`"));
    // Another target is not affected.
    let sofa = entity(&mut h, "sofa", [1.5, 3.5]);
    assert_eq!(
        code(check_failure_history(
            &h,
            "navigate_to",
            &json!({"entity_id": sofa})
        )),
        "ok"
    );
    assert_no_python();
}

fn point(xy: [f64; 2]) -> NavTarget {
    NavTarget {
        floor: None,
        goal_xy: xy,
        requested_xy: xy,
        kind: "point",
        entity_id: None,
        place_id: None,
        standoff_m: None,
    }
}

/// A small closed room seen all around (twelve views), the agent in its middle; with
/// `snap_m` as the executor's target snap radius.
fn seen_room(snap_m: f64) -> Harness {
    let mut cfg = test_config();
    cfg.executor.target_snap_m = snap_m;
    let sensors = BoxSensors::new(
        BoxWorld::room([0.0, 0.0], [4.0, 4.0], 0.1),
        &cfg.sim,
        Pose2::new(2.0, 2.0, 0.0),
    );
    let mut h = harness_config(sensors, objectnav("chair"), FaultPlan::default(), cfg);
    for _ in 0..12 {
        look(&mut h);
        h.env_step(Action::TurnLeft, true).expect("turn");
    }
    h
}

#[test]
fn reachable_refuses_unknown_space_obstacles_and_unreachable_goals() {
    let mut h = harness(room(), objectnav("chair"));
    // Before any observation the room ahead is unknown.
    assert_eq!(
        code(check_reachable(&h, &point([4.0, 2.0]))),
        "target_unknown_space"
    );
    look(&mut h);
    let plan = check_reachable(&h, &point([3.0, 2.0])).expect("free floor ahead is reachable");
    assert!(plan.plan.path_length_m > 1.5 && plan.plan.path_length_m < 2.5);

    // A point against a seen wall (where the agent disk does not fit): snapped to the floor
    // in front of it, or refused when the executor may not snap.
    let h = seen_room(0.5);
    assert_eq!(code(check_reachable(&h, &point([3.98, 2.0]))), "ok");
    let r = check_reachable(&seen_room(0.0), &point([3.98, 2.0]));
    assert_eq!(code(r.clone()), "target_in_obstacle");
    assert!(r.unwrap_err().detail.contains("inside an obstacle"));
    // Outside the closed room: no route on the agent's own map.
    let mut outside = point([5.0, 2.0]);
    outside.kind = "place";
    assert_eq!(code(check_reachable(&h, &outside)), "unreachable_on_map");
    assert_no_python();
}
