//! The perception bridge on a real pybullet frame: the verifier answers through pyo3 with its
//! Python time accounted, bad boxes are errors rather than panics, and the engine and the
//! Python sensors resolve the same parameters from the one profile table.

use std::time::Duration;

use harnessvln::episode::perception_json;
use harnessvln::python::{PyDetector, PyWorld, perception_profile};
use harnessvln::scenario::from_str;
use harnessvln::state::Frame;
use harnessvln::state::SensorTimers;
use serde_json::{Value, json};

// An armchair 0.9 m ahead: a look-alike of "chair", confused by the detector at rate 1; the
// chair itself stands behind the agent, out of view.
const SCENE: &str = r#"
name: verifier-bridge
world:
  rooms: [{name: hall, type: living_room, min: [0, 0], max: [6, 4]}]
  objects:
    - {category: armchair, shape: box, size: [0.85, 0.85, 0.95], at: [3.0, 2.0], yaw: 0, color: [0.6, 0.25, 0.2]}
    - {category: chair, shape: box, size: [0.45, 0.45, 0.9], at: [0.4, 0.4], yaw: 0, color: [0.5, 0.3, 0.15]}
agent: {start: {at: [1.7, 2.0], yaw: 0}}
task: {kind: objectnav, target: chair}
perception: {profile: noisy, lookalike_rate: 1.0}
"#;

fn bbox_of(frame: &Frame, body: i32) -> [f64; 4] {
    let (mut x1, mut y1, mut x2, mut y2) = (u32::MAX, u32::MAX, 0, 0);
    for (i, _) in frame.seg.iter().enumerate().filter(|(_, s)| **s == body) {
        let (x, y) = (i as u32 % frame.width, i as u32 / frame.width);
        (x1, y1, x2, y2) = (x1.min(x), y1.min(y), x2.max(x + 1), y2.max(y + 1));
    }
    assert!(x2 > x1, "body {body} is not in view");
    [x1 as f64, y1 as f64, x2 as f64, y2 as f64]
}

#[test]
fn verifier_answers_on_a_real_frame_and_both_sides_read_one_profile_table() {
    let scenario = from_str(SCENE, "verifier-bridge.yaml").expect("scenario");
    let perception = perception_json(&scenario).expect("profile table");
    let world_json = scenario.world_json().expect("world");
    let (mut world, _truth) =
        PyWorld::open(&world_json, &scenario.start_json(), &json!({})).expect("world");
    // As in an episode, the sensors exist before the first frame, so its pose is known.
    let first = PyDetector::new(&world, &perception, 0).expect("detector");
    let frame = world.render().expect("frame");
    let labels = world.labels().expect("labels");
    let (id, _) = labels
        .as_object()
        .and_then(|m| m.iter().find(|(_, c)| *c == "armchair"))
        .expect("armchair label");
    let armchair = bbox_of(&frame, id.parse().expect("body id"));

    // The scenario's override on top of the noisy row; the rest is the file's.
    let noisy = perception_profile("noisy").expect("noisy");
    assert_eq!(perception["lookalike_rate"], 1.0);
    assert_eq!(perception["miss_rate"], noisy["miss_rate"]);
    assert_eq!(perception["profile"], "noisy");
    let mut expected = perception.as_object().cloned().expect("map");
    expected.remove("profile");
    // The detector is named, not a parameter: the sensors check it and leave it out.
    assert_eq!(
        expected.remove("detector"),
        Some(Value::from("sensor-model"))
    );

    let mut timers = SensorTimers::default();
    let mut rejected = 0;
    assert_eq!(
        first.params().expect("params"),
        Value::Object(expected.clone())
    );
    for seed in 0..12 {
        let detector = PyDetector::new(&world, &perception, seed).expect("detector");
        assert_eq!(
            detector.params().expect("params"),
            Value::Object(expected.clone())
        );
        let verdict = detector
            .verify(&frame, armchair, "chair", &mut timers)
            .expect("verify");
        assert!(
            verdict.confidence > 0.9 && verdict.confidence < 1.0,
            "{verdict:?}"
        );
        if !verdict.is_target {
            rejected += 1;
            assert_eq!(verdict.reason, "the box shows an armchair, not a chair");
        }
        // Asking again about the same frame gives the same answer.
        let again = detector
            .verify(&frame, armchair, "chair", &mut timers)
            .expect("verify");
        assert_eq!(again, verdict);
    }
    assert!(
        rejected >= 10,
        "close up the verifier sees an armchair ({rejected}/12)"
    );
    assert!(
        timers.other > Duration::ZERO,
        "verifier time counts as Python time"
    );

    let detector = PyDetector::new(&world, &perception, 1).expect("detector");
    let truth = detector
        .verify(&frame, armchair, "armchair", &mut timers)
        .expect("verify");
    assert!(truth.is_target, "{truth:?}");
    let err = detector
        .verify(&frame, [700.0, 0.0, 800.0, 10.0], "chair", &mut timers)
        .expect_err("a box outside the frame");
    assert!(
        err.message.contains("is empty inside the 640 x 480 frame"),
        "{}",
        err.message
    );
    let err = detector
        .verify(&frame, armchair, "  the ", &mut timers)
        .expect_err("no category");
    assert!(
        err.message.contains("query must name an object category"),
        "{}",
        err.message
    );
}

#[test]
fn clean_depth_is_exact_and_noisy_depth_is_noisy_but_repeatable() {
    let scenario = from_str(SCENE, "verifier-bridge.yaml").expect("scenario");
    let world_json = scenario.world_json().expect("world");
    let (mut world, _truth) =
        PyWorld::open(&world_json, &scenario.start_json(), &json!({})).expect("world");
    let mut clean_scenario = scenario.clone();
    clean_scenario.perception = Default::default();
    let clean = PyDetector::new(&world, &perception_json(&clean_scenario).expect("clean"), 3)
        .expect("detector");
    let noisy =
        PyDetector::new(&world, &perception_json(&scenario).expect("noisy"), 3).expect("detector");
    let frame = world.render().expect("frame");
    let q = harnessvln::state::DepthQuery {
        pixel: [320, 300],
        patch: 5,
        noise_m: 0.0,
        seed: 0,
    };
    let mut timers = SensorTimers::default();
    let exact = clean.depth_stats(&frame, q, &mut timers).expect("depth");
    assert!(
        (exact.median - 0.875).abs() < 0.02 && exact.std < 1e-3,
        "{exact:?}"
    );
    let sensed = noisy.depth_stats(&frame, q, &mut timers).expect("depth");
    assert!(
        sensed.std > 0.001 && (sensed.median - exact.median).abs() < 0.05,
        "{sensed:?}"
    );
    assert_eq!(
        noisy.depth_stats(&frame, q, &mut timers).expect("depth"),
        sensed
    );
}
