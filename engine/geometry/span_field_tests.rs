//! Geodesics over hand-built two-storey span fields (`test_storeys.rs`).

use super::GeometryError;
use super::span_field::{SpanField, SpanLayer};
use crate::geometry::test_storeys::{CLIMB, UPPER, span, straight, two_storeys};
use crate::scenario::{StairShape, StairSpec, StairTurn};

#[test]
fn the_geodesic_up_a_straight_stair_is_floor_plus_ramp_plus_landing_leg() {
    let f = two_storeys(&straight(16, 0.25), 200, 80);
    let a = [0.125, 0.625, 0.0];
    let b = [5.525, 0.625, UPPER];
    let t = f.march(&[span(&f, b)], CLIMB).unwrap();
    // Floor leg 0.5 - 0.125 = 0.375; ramp sqrt(4.0^2 + 2.8^2) = sqrt(23.84) = 4.88262;
    // upper leg 5.525 - 4.5 = 1.025: 6.28262 m.
    let hand = 0.375 + (4.0f64.powi(2) + 2.8f64.powi(2)).sqrt() + 1.025;
    assert!((hand - 6.28262).abs() < 1e-5);
    let got = t[span(&f, a)];
    assert!(
        (got - hand).abs() / hand < 0.02,
        "geodesic {got} vs hand {hand}"
    );
    // The lower floor under the upper one is its own surface: a short walk, not the stair.
    let below_b = t[span(&f, [5.525, 0.625, 0.0])];
    assert!(
        below_b > got,
        "downstairs of b is farther than a: {below_b}"
    );
    // Descending from a climbs the steps to b, never down.
    let path = f.descend(&t, a, CLIMB, 0.5);
    let end = path.last().unwrap();
    assert!(
        (end[0] - b[0]).abs() < 1e-9 && (end[2] - UPPER).abs() < 1e-6,
        "{end:?}"
    );
    assert!(path.windows(2).all(|w| w[1][2] >= w[0][2] - 1e-9));
}

#[test]
fn a_riser_above_the_max_climb_disconnects_the_floors() {
    // Eight risers of 2.8 / 8 = 0.35 m over the same 4 m run.
    let f = two_storeys(&straight(8, 0.5), 200, 80);
    let t = f.march(&[span(&f, [5.525, 0.625, UPPER])], CLIMB).unwrap();
    assert!(t[span(&f, [0.125, 0.625, 0.0])].is_infinite());
    assert!(t[span(&f, [7.0, 3.0, UPPER])].is_finite());
    // The same stair for an agent that climbs 0.4 m joins them again.
    let t = f.march(&[span(&f, [5.525, 0.625, UPPER])], 0.4).unwrap();
    assert!(t[span(&f, [0.125, 0.625, 0.0])].is_finite());
}

#[test]
fn the_geodesic_up_an_l_stair_is_both_flights_turning_at_the_landing() {
    // stairs.rs's L: flight 1 climbs +y over x 0.5..1.5, y 2..4 (8 treads, 1.4 m); the
    // landing is x 0.5..1.5, y 4..5; flight 2 climbs +x over x 1.5..3.5, y 4..5 (1.4 m).
    let stair = StairSpec {
        storey: 0,
        shape: StairShape::L,
        at: [1.0, 2.0],
        yaw: 90.0,
        width: 1.0,
        steps: 16,
        tread: 0.25,
        landing_after: Some(8),
        turn: Some(StairTurn::Right),
    };
    let f = two_storeys(&stair, 120, 140);
    // a stands below the landing's inner corner (1.5, 4), b beyond the top edge x = 3.5,
    // both just inside the stair's inner edges, so the taut route runs straight up flight
    // 1, turns at the corner (the landing adds only the turn) and runs up flight 2.
    let a = [1.475, 1.025, 0.0];
    let b = [4.025, 4.025, UPPER];
    let t = f.march(&[span(&f, b)], CLIMB).unwrap();
    // Each flight: sqrt(2.0^2 + 1.4^2) = sqrt(5.96) = 2.44131; floor legs 2.0 - 1.025 =
    // 0.975 and 4.025 - 3.5 = 0.525: 0.975 + 2 * 2.44131 + 0.525 = 6.38262 m.
    let flight = (2.0f64.powi(2) + 1.4f64.powi(2)).sqrt();
    let hand = 0.975 + 2.0 * flight + 0.525;
    assert!((hand - 6.38262).abs() < 1e-5);
    let got = t[span(&f, a)];
    assert!(
        (got - hand).abs() / hand < 0.02,
        "geodesic {got} vs hand {hand}"
    );
}

#[test]
fn spans_connect_to_the_neighbour_closest_in_height_within_the_climb() {
    let n = 2;
    let layers = vec![
        SpanLayer {
            height: vec![0.0, 0.1],
            grade: vec![0.0; n],
        },
        SpanLayer {
            height: vec![0.25, 0.3],
            grade: vec![0.0; n],
        },
    ];
    let f = SpanField::new([0.0, 0.0], 1.0, 2, 1, layers).unwrap();
    // From 0.25 both 0.1 and 0.3 are within 0.2: the nearer 0.3 (layer 1, cell 1) wins.
    assert_eq!(f.neighbour(2, (1, 0), 0.2), Some(3));
    assert_eq!(f.neighbour(0, (1, 0), 0.2), Some(1));
    assert_eq!(f.neighbour(0, (1, 0), 0.05), None);
    assert_eq!(f.neighbour(0, (-1, 0), 0.2), None, "off the grid");
}

#[test]
fn malformed_fields_are_refused_with_the_reason() {
    let layer = |h: Vec<f32>, g: Vec<f32>| SpanLayer {
        height: h,
        grade: g,
    };
    let err = |r: Result<SpanField, GeometryError>| r.unwrap_err().to_string();
    let ok = layer(vec![0.0; 4], vec![0.0; 4]);
    assert!(err(SpanField::new([0.0; 2], -0.05, 2, 2, vec![ok.clone()])).contains("positive"));
    assert!(err(SpanField::new([0.0; 2], 0.05, 0, 2, vec![ok.clone()])).contains("empty"));
    assert!(err(SpanField::new([0.0; 2], 0.05, 2, 2, vec![])).contains("no layers"));
    let short = layer(vec![0.0; 3], vec![0.0; 4]);
    assert!(
        err(SpanField::new([0.0; 2], 0.05, 2, 2, vec![short])).contains("needs 4 values, got 3")
    );
    let bad_grade = layer(
        vec![0.0, f32::NAN, 0.0, 0.0],
        vec![0.0, f32::NAN, f32::NAN, 0.0],
    );
    assert!(
        err(SpanField::new([0.0; 2], 0.05, 2, 2, vec![bad_grade])).contains("cell 2: grade NaN")
    );
    // A NaN grade where nothing is standable is fine.
    let fine = layer(vec![0.0, f32::NAN, 0.0, 0.0], vec![0.0, f32::NAN, 0.0, 0.0]);
    assert!(SpanField::new([0.0; 2], 0.05, 2, 2, vec![fine]).is_ok());
}
