//! The harness keeps a map per floor: up a staircase of the test world (the body's height
//! follows the ground; `test_support::stair_room`: 10 treads of 0.28 m from x = 2.1 to
//! 4.6 m, the upper floor at 2.8 m; the agent's 0.25 m steps land mid-tread).

use crate::harness::Harness;
use crate::harness::test_support::{harness, objectnav, stair_room, test_config};
use crate::state::Action;

fn floor_notes(h: &Harness) -> Vec<String> {
    h.record()
        .events
        .iter()
        .filter(|e| e.kind == "floor_changed")
        .filter_map(|e| e.detail.clone())
        .collect()
}

fn forward(h: &mut Harness, n: usize) {
    for _ in 0..n {
        let r = h.env_step(Action::MoveForward, false).expect("step");
        assert!(!r.collided, "blocked at {:?}", h.pose());
    }
}

#[test]
fn up_the_stairs_the_upper_floor_gets_its_own_map_and_down_again_the_first_returns() {
    let mut h = harness(stair_room(), objectnav("bed"));
    let ground_cells = h.map().explored_cells();
    assert_eq!(h.floors().label(), "floor 0 (z 0.00 m)");
    // x 1.0 -> 3.5: up to 1.68 m, still the ground floor's map.
    forward(&mut h, 10);
    assert!((h.body().z_m() - 1.68).abs() < 1e-9, "{}", h.body().z_m());
    assert!(floor_notes(&h).is_empty());
    // x 3.75 (1.96 m): 1.8 m above the floor, a provisional map of the stairs.
    forward(&mut h, 1);
    assert_eq!(h.floors().label(), "stairs (z 1.96 m)");
    assert!((h.map().floor_z_m() - 1.96).abs() < 1e-9);
    // Up to the top step (x 4.5, 2.8 m), 0.84 m above the provisional map's height: a fresh
    // one at the body's. Up to four flat steps could still be a tread walked sideways or a
    // landing crossed; the fifth (x 5.75) settles the body on the floor above.
    forward(&mut h, 2);
    assert_eq!(h.floors().label(), "stairs (z 1.96 m)");
    forward(&mut h, 1);
    assert_eq!(h.floors().label(), "stairs (z 2.80 m)");
    forward(&mut h, 4);
    assert_eq!(h.floors().label(), "stairs (z 2.80 m)");
    forward(&mut h, 1);
    assert_eq!(h.floors().label(), "floor 1 (z 2.80 m)");
    assert!((h.map().floor_z_m() - 2.8).abs() < 1e-9);
    assert!((h.map().eye_height_m() - test_config().sim.sensor_height_m).abs() < 1e-12);
    assert_eq!(
        floor_notes(&h),
        [
            "from floor 0 (z 0.00 m) to stairs (z 1.96 m) at z 1.96 m",
            "from stairs (z 1.96 m) to stairs (z 2.80 m) at z 2.80 m",
            "from stairs (z 2.80 m) to floor 1 (z 2.80 m) at z 2.80 m"
        ]
    );
    // Turn around (six 30 degree turns) and walk back: at x 2.75 (0.84 m) the body is
    // 1.96 m below floor 1, a provisional map again; at x 2.0 it is 0.84 m below that and
    // within 0.5 m of floor 0, whose map (with everything it had seen) comes back.
    for _ in 0..6 {
        h.env_step(Action::TurnLeft, true).expect("turn");
    }
    forward(&mut h, 12);
    assert_eq!(h.floors().label(), "stairs (z 0.84 m)");
    forward(&mut h, 2);
    assert_eq!(h.floors().label(), "stairs (z 0.84 m)");
    forward(&mut h, 1);
    assert_eq!(h.floors().label(), "floor 0 (z 0.00 m)");
    assert_eq!(h.map().floor_z_m(), 0.0);
    assert!(h.map().explored_cells() >= ground_cells);
    assert_eq!(floor_notes(&h).len(), 5);
}
