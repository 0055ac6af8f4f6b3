//! Targets on another floor, on the Rust test world with a staircase under the body
//! (`test_support::stair_room`: its frames show no treads, so no staircase is ever seen on a
//! map): memory files each place under its floor, a place on the floor below is refused
//! until stairs down are seen, and a stop measures its target with the floors' height between.

use serde_json::json;

use super::check_tests::{call, observe, run, verdict};
use crate::harness::test_support::{assert_no_python, harness, instruction, objectnav, stair_room};
use crate::state::Action;
use crate::tool_api::Status;
use crate::tools::{builtin_registry, validate};

#[test]
fn places_are_filed_under_their_floor_and_one_downstairs_needs_stairs_seen() {
    let mut h = harness(stair_room(), objectnav("bed"));
    observe(&mut h);
    let below = h.consolidate_graph().expect("graph").expect("a place");
    // Up the flight and five flat moves on: floor 1 (floor_tests.rs walks it move by move).
    for _ in 0..19 {
        let r = h.env_step(Action::MoveForward, false).expect("step");
        assert!(!r.collided, "blocked at {:?}", h.pose());
    }
    assert_eq!(h.floors().label(), "floor 1 (z 2.80 m)");
    observe(&mut h);
    let above = h.consolidate_graph().expect("graph").expect("a place");
    assert_ne!(below, above);
    assert_eq!(h.graph().place_by_id(&below).unwrap().floor, 0);
    assert_eq!(h.graph().place_by_id(&above).unwrap().floor, 1);

    // The place upstairs is planned on this floor's map as always.
    let here = call("navigate_to", json!({"place_id": above}));
    assert_eq!(verdict(&mut h, here), "ok");
    // The one downstairs is refused, saying why: no stairs down on floor 1's map.
    let registry = builtin_registry();
    for tool in ["backtrack", "navigate_to"] {
        let checked = validate(&mut h, &registry, &call(tool, json!({"place_id": below})));
        assert_eq!(checked.reason(), "no_stairs_to_floor", "{tool}");
        assert!(
            checked.detail().starts_with(&format!(
                "place {below} is on floor 0 (z 0.00 m), down from here"
            )),
            "{}",
            checked.detail()
        );
    }
    // A point on a floor never walked, and `floor` without a point.
    let nowhere = call("navigate_to", json!({"target": [1.0, 2.0], "floor": 3}));
    assert_eq!(verdict(&mut h, nowhere), "unknown_floor");
    let stray = call("navigate_to", json!({"frontier": 0, "floor": 0}));
    assert_eq!(verdict(&mut h, stray), "invalid_arguments");
    // A point given with this floor's number is an ordinary point.
    let same = call("navigate_to", json!({"target": [6.0, 2.0], "floor": 1}));
    assert_eq!(verdict(&mut h, same), "ok");
    assert_no_python();
}

#[test]
fn a_stop_measures_the_target_it_aimed_at_with_the_floors_height_between() {
    let mut h = harness(
        stair_room(),
        instruction("Go up the stairs, then back down."),
    );
    for _ in 0..19 {
        h.env_step(Action::MoveForward, false).expect("step");
    }
    assert_eq!(h.floors().label(), "floor 1 (z 2.80 m)");
    observe(&mut h);
    let fb = run(&mut h, call("navigate_to", json!({"target": [6.5, 2.0]})));
    assert_eq!(fb.status, Status::Ok, "{fb:?}");
    // Turn round and walk back down the flight to the ground floor.
    for _ in 0..6 {
        h.env_step(Action::TurnLeft, true).expect("turn");
    }
    while h.floors().label() != "floor 0 (z 0.00 m)" {
        let r = h.env_step(Action::MoveForward, false).expect("step");
        assert!(
            !r.collided && h.pose().x_m > 0.5,
            "never got down: {:?}",
            h.pose()
        );
    }
    let fb = run(&mut h, call("request_stop", json!({})));
    let measured = fb.measurements["checks"]["projected_dist_m"]
        .as_f64()
        .expect("the projected distance was measured");
    let flat = h.pose().dist_to([6.5, 2.0]);
    assert!(
        (measured - flat.hypot(2.8)).abs() < 1e-9,
        "{measured} m, {flat} m in the plane"
    );
    assert_no_python();
}
