//! Goals on the upper floor of the reference scenario's house (16 risers of 0.175 m over
//! 4 m along +x from [0.5, 0.65]; floors at 0 and 2.8 m), measured over its spans.

use super::goal_field::GoalBox;
use super::span_goal_field::SpanGoalField;
use crate::geometry::test_storeys::{CLIMB, UPPER, straight, two_storeys, two_storeys_with};

/// The fixture's body radius (config.sim.agent_radius_m).
const RADIUS: f64 = 0.1;
/// The ramp of the stair: sqrt(4.0^2 + 2.8^2) = sqrt(23.84) = 4.88262 m.
const RAMP: f64 = 4.882622246293481;

/// Metres of walking per horizontal metre on a step of grade 0.175 / 0.25 = 0.7: sqrt(1.49).
const SLOPE_COST: f64 = 1.2206555615733703;

/// The fixture's bed: 2.0 x 1.6 m at [8.5, 1.2] upstairs.
const BED: GoalBox = ([8.5, 1.2], [1.0, 0.8]);

fn near_bed(p: [f64; 2]) -> bool {
    let (at, he) = BED;
    // The world's standable test keeps the body's disk off the bed.
    let dx = ((p[0] - at[0]).abs() - he[0]).max(0.0);
    let dy = ((p[1] - at[1]).abs() - he[1]).max(0.0);
    dx.hypot(dy) < RADIUS
}

/// A route that must go round the stair's side: no more than 5 % over its lower bound.
fn above_bound(got: Option<f64>, bound: f64) {
    let got = got.expect("reachable");
    assert!(
        got >= bound && got <= bound * 1.05,
        "geodesic {got} vs lower bound {bound}"
    );
}

fn close(got: Option<f64>, hand: f64) {
    let got = got.expect("reachable");
    assert!(
        (got - hand).abs() / hand < 0.02,
        "geodesic {got} vs hand {hand}"
    );
}

#[test]
fn an_object_upstairs_is_reached_by_the_stairs_and_not_from_the_floor_below_it() {
    let spans = two_storeys_with(&straight(16, 0.25), 200, 80, near_bed);
    let f = SpanGoalField::build_objects(spans, CLIMB, RADIUS, &[(BED, UPPER)]).unwrap();
    // Along y = 0.625 the first standable cell by the bed is centred at 7.375 (0.125 m
    // off its west side, 7.425 is within the radius): 0.375 + 4.88262 + (7.375 - 4.5)
    // = 8.13262 m from [0.125, 0.625] downstairs.
    close(f.at([0.125, 0.625, 0.0]), 0.375 + RAMP + 2.875);
    // Right under the bed, downstairs: the only way up is to step onto the first step
    // (x 0.5..0.75, 0.175 m) from any side, at least 7.375 - 0.75 = 6.625 m away, cross
    // the 15 steps after it (at least 3.75 m at 1.22066 m per metre: 4.57746 m) and walk
    // 7.375 - 4.5 = 2.875 m upstairs: at least 14.07746 m.
    above_bound(f.at([7.375, 0.625, 0.0]), 6.625 + 3.75 * SLOPE_COST + 2.875);
    // Upstairs at that spot it is the goal itself.
    assert_eq!(f.at([7.375, 0.625, UPPER]), Some(0.0));
    // Halfway between the floors over the hall there is no surface to measure from.
    assert_eq!(f.at([3.0, 3.0, 1.4]), None);
}

#[test]
fn an_instruction_goal_upstairs_is_the_span_at_its_height() {
    let spans = two_storeys(&straight(16, 0.25), 200, 80);
    let goal = [5.525, 0.625, UPPER];
    let f = SpanGoalField::build_points(spans, CLIMB, &[goal]).unwrap();
    // 0.375 + 4.88262 + 1.025 = 6.28262 m from the floor before the stair.
    close(f.at([0.125, 0.625, 0.0]), 0.375 + RAMP + 1.025);
    // The same point on the floor below is not the goal: to the first step (at least
    // 5.525 - 0.75 = 4.775 m), over the other 15 (4.57746 m) and back along 1.025 m
    // upstairs: at least 10.37746 m.
    above_bound(f.at([5.525, 0.625, 0.0]), 4.775 + 3.75 * SLOPE_COST + 1.025);
    let path = f.descend([0.125, 0.625, 0.0]);
    let end = path.last().unwrap();
    assert!(
        (end[0] - goal[0]).abs() < 1e-9 && (end[2] - UPPER).abs() < 1e-6,
        "{end:?}"
    );
}

#[test]
fn no_goal_span_means_no_field() {
    let spans = two_storeys(&straight(16, 0.25), 200, 80);
    // A bed "on" a storey at 5.6 m: no surface within 0.5 m of that floor.
    assert!(SpanGoalField::build_objects(spans, CLIMB, RADIUS, &[(BED, 5.6)]).is_none());
}
