//! The oracle's geodesic across storeys, measured on the real pybullet world's walkable field
//! (python_tools' gt_walkable of tests/fixtures/two-storey-objectnav.yaml) against the path
//! along the stairs computed by hand.

use crate::common::scenario_run::{root, run_scenario, temp_dir};

/// The fixture's house with an instruction task from `start` (on the ground floor) to `goal`
/// at height `goal_z`, one step long: only the start's shortest path is wanted.
fn instruction_in_the_fixture(name: &str, start: [f64; 2], goal: [f64; 2], goal_z: f64) -> String {
    let text = std::fs::read_to_string(root().join("tests/fixtures/two-storey-objectnav.yaml"))
        .expect("read the fixture");
    let world = &text[text.find("world:").unwrap()..text.find("agent:").unwrap()];
    // run_scenario clears temp_dir(<file stem>), so the file lives in a folder of its own.
    let file = temp_dir(&format!("{name}-scenario")).join(format!("{name}.yaml"));
    std::fs::write(
        &file,
        format!(
            "name: {name}\n{world}agent:\n  start: {{at: [{}, {}], yaw: 180}}\ntask:\n  kind: instruction\n  instruction: Go up the stairs and stop on the landing.\n  goal: [{}, {}]\n  goal_z: {goal_z}\nlimits: {{max_steps: 1}}\nplanner: {{kind: heuristic}}\n",
            start[0], start[1], goal[0], goal[1]
        ),
    )
    .expect("write the scenario");
    file.display().to_string()
}

#[test]
fn the_geodesic_up_the_stairs_is_the_floor_legs_plus_the_stairs_ramp() {
    // Start 0.2 m before the first step (x 0.5), on the stair's axis (y 0.65); the flight
    // climbs 2.8 m over 16 treads of 0.25 m (x 0.5 to 4.5); the goal is 1.0 m beyond its top
    // on the landing: 0.2 + sqrt(4.0^2 + 2.8^2) + 1.0 = 0.2 + 4.88262 + 1.0 = 6.08262 m.
    let scenario = instruction_in_the_fixture("storeys-geodesic-up", [0.3, 0.65], [5.5, 0.65], 2.8);
    assert_up_the_stairs_by_hand(&scenario);
}

#[test]
fn a_goal_on_the_ground_floor_below_the_landing_is_not_measured_through_the_slab() {
    // A point on the ground floor, under the landing.
    let scenario =
        instruction_in_the_fixture("storeys-geodesic-flat", [0.3, 0.65], [5.5, 1.5], 0.0);
    let run = run_scenario(&scenario, &[]);
    let measured = run.metrics["shortest_path_length"]
        .as_f64()
        .expect("a geodesic");
    // The stair (x 0.5-4.5, y 0.15-1.15) stands between them. Around its corner (0.5, 1.15)
    // at the agent's 0.1 m radius: 0.51 m to (0.4, 1.15), a quarter circle of 0.157 m, then
    // 5.006 m from (0.5, 1.25): 5.67 m; stepping over the first step (0.175 m, climbable from
    // the floor) cuts that a little. Never below the straight line, 5.269 m, and nowhere
    // near the way over the landing (more than 6 m up the stairs alone).
    let straight = (5.2f64.powi(2) + 0.85f64.powi(2)).sqrt();
    let around_the_corner = 0.51 + std::f64::consts::FRAC_PI_2 * 0.1 + 5.006;
    assert!(
        measured > straight && measured <= around_the_corner + 0.02,
        "geodesic {measured:.4} m, straight line {straight:.4} m"
    );
}

/// The same house exported as a scene mesh (python_tools/house_mesh.py) and scored as a scan:
/// the mesh world finds its two floors and the oracle measures over the scan's walkable
/// field, where a stair's treads are flat; their grade comes from the flight's rise over its
/// run, so the geodesic still counts the flight's 3-D length.
#[test]
fn on_the_exported_mesh_the_geodesic_up_the_stairs_is_the_same_hand_computed_path() {
    let dir = temp_dir("storeys-geodesic-mesh-scene");
    let mesh = dir.join("two-storey.glb");
    let out = std::process::Command::new(root().join(".venv/bin/python"))
        .arg(root().join("python_tools/house_mesh.py"))
        .arg(root().join("tests/fixtures/two-storey-objectnav.yaml"))
        .arg(&mesh)
        .output()
        .expect("run house_mesh.py (make demo creates the venv)");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let file = temp_dir("storeys-geodesic-mesh-scenario").join("storeys-geodesic-mesh.yaml");
    std::fs::write(
        &file,
        format!(
            "name: storeys-geodesic-mesh\nworld:\n  mesh: {{file: {}, up: y, floor: 0.0}}\nagent:\n  start: {{at: [0.3, 0.65], yaw: 180}}\ntask:\n  kind: instruction\n  instruction: Go up the stairs and stop on the landing.\n  goal: [5.5, 0.65]\n  goal_z: 2.8\nlimits: {{max_steps: 1}}\nplanner: {{kind: heuristic}}\n",
            mesh.display()
        ),
    )
    .expect("write the scenario");
    assert_up_the_stairs_by_hand(&file.display().to_string());
}

/// The scenario's shortest path from 0.2 m before the fixture's first step to 1.0 m past its
/// top is the flight's 3-D length plus those legs, within 2 %:
/// 0.2 + sqrt(4.0^2 + 2.8^2) + 1.0 = 6.08262 m.
fn assert_up_the_stairs_by_hand(scenario: &str) {
    let run = run_scenario(scenario, &[]);
    let measured = run.metrics["shortest_path_length"]
        .as_f64()
        .expect("a geodesic");
    let by_hand = 0.2 + (4.0f64.powi(2) + 2.8f64.powi(2)).sqrt() + 1.0;
    let error = (measured - by_hand).abs() / by_hand;
    assert!(
        error < 0.02,
        "geodesic {measured:.4} m vs {by_hand:.4} m by hand ({:.2} %)",
        100.0 * error
    );
}
