//! Pixel targets through validate -> dispatch on the Rust test world: a floor pixel resolves
//! to the point worked out by hand from the pinhole model and is reached; a wall pixel, a
//! floor pixel at a wall's foot, a pixel outside the image and one without depth are each
//! refused with their reason and the measured numbers. No interpreter is started.

use serde_json::{Value, json};

use super::builtin_registry;
use super::check_tests::{call, observe, run, verdict};
use super::validate;
use crate::harness::Harness;
use crate::harness::test_support::{assert_no_python, harness, objectnav, room};
use crate::tool_api::Status;

/// The test camera (160 x 120, 79 degree hfov): its focal length in pixels.
fn fx() -> f64 {
    80.0 / 39.5f64.to_radians().tan()
}

fn pixel(ob: &str, u: i64, v: i64) -> Value {
    call(
        "navigate_to",
        json!({"observation_id": ob, "pixel": [u, v]}),
    )
}

/// The refusal's reason code and detail.
fn refusal(h: &mut Harness, proposal: Value) -> (String, String) {
    let checked = validate(h, &builtin_registry(), &proposal);
    let detail = checked
        .rejection()
        .map(|r| r.detail.clone())
        .unwrap_or_default();
    (checked.reason().to_string(), detail)
}

/// The number just before `unit` in `text` ("1.14 m above" -> 1.14).
fn number_before(text: &str, unit: &str) -> f64 {
    let head = &text[..text
        .find(unit)
        .unwrap_or_else(|| panic!("{unit:?} in {text}"))];
    let word = head.split_whitespace().last().unwrap_or_default();
    word.parse()
        .unwrap_or_else(|_| panic!("a number before {unit:?} in {text}"))
}

#[test]
fn a_floor_pixel_resolves_to_the_hand_computed_point_and_is_reached() {
    // The agent stands at (1, 2) facing +x, camera 0.88 m up. Row 100 is 40 px below the
    // principal row: the floor there is 0.88 fx / 40 ahead; column 60 is 20 px left of the
    // centre, 20 * depth / fx = 0.44 m to the left (+y).
    let mut h = harness(room(), objectnav("chair"));
    let ob = observe(&mut h).evidence_ids[0].clone();
    let depth = 0.88 * fx() / 40.0;
    let want = [1.0 + depth, 2.44];
    let fb = run(&mut h, pixel(&ob, 60, 100));
    assert_eq!(fb.status, Status::Ok, "{fb:?}");
    let m = &fb.measurements;
    assert_eq!(m["kind"], "pixel");
    assert_eq!(m["observation_id"], json!(ob));
    let got: [f64; 2] = serde_json::from_value(m["resolved_xy"].clone()).expect("resolved_xy");
    assert!(
        (got[0] - want[0]).abs() < 1e-4 && (got[1] - want[1]).abs() < 1e-4,
        "{got:?} vs {want:?}"
    );
    assert!(
        (m["depth_m"].as_f64().unwrap() - depth).abs() < 1e-4,
        "{m:?}"
    );
    assert!(m["point_height_m"].as_f64().unwrap().abs() < 1e-4, "{m:?}");
    assert!(h.pose().dist_to(want) < 0.3, "{:?}", h.pose());
    assert_no_python();
}

#[test]
fn a_wall_pixel_is_refused_with_the_height_it_measured() {
    // Column 2 looks 78 px left of the centre, at the side wall 2 m to the left: z-depth
    // 2 fx / 78; row 50 is 10 px above the principal row, so the point is 0.88 + 10 * 2 / 78
    // = 1.136 m up the wall.
    let mut h = harness(room(), objectnav("chair"));
    let ob = observe(&mut h).evidence_ids[0].clone();
    let (code, detail) = refusal(&mut h, pixel(&ob, 2, 50));
    assert_eq!(code, "pixel_on_wall", "{detail}");
    let height = number_before(&detail, "m above the floor");
    assert!((height - (0.88 + 20.0 / 78.0)).abs() < 0.02, "{detail}");
    assert_no_python();
}

#[test]
fn a_floor_pixel_at_a_walls_foot_is_refused_with_its_clearance() {
    // Column 2, row 96: floor 68.64 / 36 = 1.91 m to the left, 0.09 m short of the wall;
    // the agent disk and inflation need 0.15 m.
    let mut h = harness(room(), objectnav("chair"));
    let ob = observe(&mut h).evidence_ids[0].clone();
    let (code, detail) = refusal(&mut h, pixel(&ob, 2, 96));
    assert_eq!(code, "pixel_on_wall", "{detail}");
    let clearance = number_before(&detail, "m from an occupied cell");
    assert!(clearance < 0.15, "{detail}");
    assert!(detail.contains("needs 0.15 m"), "{detail}");
    // A row nearer the agent is clear of the wall and accepted.
    assert_eq!(verdict(&mut h, pixel(&ob, 2, 110)), "ok");
    assert_no_python();
}

#[test]
fn a_pixel_outside_the_image_or_without_depth_is_refused() {
    let mut h = harness(room(), objectnav("chair"));
    let ob = observe(&mut h).evidence_ids[0].clone();
    for (u, v) in [(160, 10), (-1, 5), (20, 120)] {
        let (code, detail) = refusal(&mut h, pixel(&ob, u, v));
        assert_eq!(code, "pixel_outside_image", "({u}, {v}): {detail}");
        assert!(detail.contains("160 x 120"), "{detail}");
    }
    // Straight ahead above the horizon: the far wall is 5 m away, at the sensor's max.
    let (code, detail) = refusal(&mut h, pixel(&ob, 80, 30));
    assert_eq!(code, "pixel_beyond_depth", "{detail}");
    assert!(detail.contains("5.00 m"), "{detail}");
    assert_no_python();
}

#[test]
fn a_pixel_target_needs_a_recorded_view_with_its_depth() {
    let mut h = harness(room(), objectnav("chair"));
    assert_eq!(
        verdict(&mut h, pixel("ob-999999", 60, 100)),
        "unknown_observation"
    );
    let ob = observe(&mut h).evidence_ids[0].clone();
    assert_eq!(
        verdict(&mut h, call("navigate_to", json!({"pixel": [60, 100]}))),
        "invalid_arguments"
    );
    // A view of an old pose still resolves through its recorded camera pose...
    run(
        &mut h,
        call(
            "navigate_to",
            json!({"direction": "forward", "distance_m": 0.5}),
        ),
    );
    assert_eq!(verdict(&mut h, pixel(&ob, 60, 100)), "ok");
    // ...but a navigation view kept only its reduced depth in the map: nothing to read.
    let depthless = h
        .views()
        .all()
        .find(|m| h.views().frame(&m.id).is_none())
        .map(|m| m.id.clone())
        .expect("navigation views keep no frame");
    assert_eq!(
        verdict(&mut h, pixel(&depthless, 60, 100)),
        "stale_observation"
    );
    assert_no_python();
}
