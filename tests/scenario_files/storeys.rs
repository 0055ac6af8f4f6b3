//! A house with storeys and stairs: the reference file loads, and each kind of mistake in
//! one is refused with its path and reason.

use harnessvln::scenario::{self, ScenarioError};

use crate::common::scenario_run::root;

fn fixture() -> String {
    std::fs::read_to_string(root().join("tests/fixtures/two-storey-objectnav.yaml"))
        .expect("read the two-storey fixture")
}

/// The fixture with `from` replaced by `to` (which must occur), loaded: its error text.
fn refused(from: &str, to: &str) -> String {
    let text = fixture();
    assert!(text.contains(from), "fixture lacks {from:?}");
    let err = scenario::from_str(&text.replacen(from, to, 1), "two.yaml")
        .expect_err("the edited house must be refused");
    assert!(matches!(err, ScenarioError::Invalid { .. }), "{err}");
    err.to_string()
}

#[test]
fn the_two_storey_house_loads_with_its_storeys_and_stairs() {
    let s = scenario::from_str(&fixture(), "two.yaml").expect("the fixture loads");
    assert!(s.world.is_multi_storey());
    assert_eq!(s.world.storey_z(1), Some(2.8));
    assert_eq!(s.world.storey_at(2.8), Some(1));
    let stair = &s.world.stairs[0];
    let blocks = stair.blocks(2.8);
    assert_eq!(blocks.len(), 16);
    assert!((blocks[15].top - 2.8).abs() < 1e-12);
    let top = stair.top();
    assert!(
        (top[0] - 4.5).abs() < 1e-9 && (top[1] - 0.65).abs() < 1e-9,
        "{top:?}"
    );
    // A single-storey file serializes without any of the new keys.
    let world = s.world_json().expect("world serializes");
    assert_eq!(world["rooms"][2]["storey"], 1);
    assert!(world["rooms"][0].get("storey").is_none());
}

#[test]
fn a_door_between_storeys_is_refused() {
    let err = refused("[landing, bedroom]", "[hall, landing]");
    assert!(err.contains("world.doors[1].between"), "{err}");
    assert!(err.contains("on different storeys"), "{err}");
}

#[test]
fn a_storey_index_past_the_last_is_refused() {
    let err = refused("at: [8.5, 1.2], storey: 1", "at: [8.5, 1.2], storey: 3");
    assert!(err.contains("world.objects[1].storey"), "{err}");
    assert!(err.contains("storey 3 does not exist"), "{err}");
}

#[test]
fn storeys_closer_than_the_wall_height_are_refused() {
    let err = refused("{z: 2.8}", "{z: 2.4}");
    assert!(err.contains("world.storeys[1].z"), "{err}");
    assert!(err.contains("plus the wall height"), "{err}");
}

#[test]
fn stairs_that_arrive_outside_the_upper_rooms_are_refused() {
    // Climbing west from x = 5.5 the flight ends at x = 1.5 on storey 0; with the landing
    // room gone the upper floor has no room there.
    let err = refused(
        "- {name: landing, type: hallway, min: [0, 0], max: [6, 4], storey: 1}",
        "- {name: landing, type: hallway, min: [4.6, 0], max: [6, 4], storey: 1}",
    );
    assert!(err.contains("world.stairs[0]"), "{err}");
    assert!(err.contains("not inside a room of storey 1"), "{err}");
}

#[test]
fn a_start_between_floors_is_refused() {
    let err = refused(
        "start: {at: [1.0, 3.0], yaw: 0}",
        "start: {at: [1.0, 3.0], yaw: 0, z: 1.3}",
    );
    assert!(err.contains("agent.start.z"), "{err}");
    assert!(err.contains("no storey has its floor at z = 1.3"), "{err}");
}

#[test]
fn a_turn_on_a_straight_stair_is_refused() {
    let err = refused("shape: straight,", "shape: straight, turn: left,");
    assert!(
        err.contains("world.stairs[0].turn: applies to shape l"),
        "{err}"
    );
}
