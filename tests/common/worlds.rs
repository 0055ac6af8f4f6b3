//! Scenario text for tests that need a long episode: a four-room flat whose chair stands in
//! a room without a door, so a planner keeps exploring until the step budget runs out.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// `planner_yaml` is the body of the `planner:` mapping, e.g. `{kind: heuristic}`.
pub fn closed_room_scenario(dir: &Path, name: &str, planner_yaml: &str, max_steps: u32) -> PathBuf {
    let text = format!(
        r#"name: {name}
description: The chair is in a closed room; the rest of the flat is explorable.
world:
  rooms:
    - {{name: hall, type: living_room, min: [0, 0], max: [6, 5]}}
    - {{name: study, type: office, min: [6, 0], max: [12, 5]}}
    - {{name: bedroom, type: bedroom, min: [0, 5], max: [6, 10]}}
    - {{name: vault, type: storage, min: [6, 5], max: [12, 10]}}
  doors:
    - {{between: [hall, study], at: [6, 2.5], width: 1.0}}
    - {{between: [hall, bedroom], at: [3, 5], width: 1.0}}
  objects:
    - {{category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [9.0, 7.5], yaw: 0, color: [0.6, 0.3, 0.1]}}
    - {{category: sofa, shape: box, size: [2.0, 0.9, 0.8], at: [3.0, 0.6], yaw: 0, color: [0.25, 0.3, 0.55]}}
    - {{category: bed, shape: box, size: [2.0, 1.6, 0.6], at: [1.5, 8.5], yaw: 0, color: [0.7, 0.7, 0.9]}}
    - {{category: desk, shape: box, size: [1.2, 0.6, 0.75], at: [10.5, 1.0], yaw: 0, color: [0.5, 0.35, 0.2]}}
agent:
  start: {{at: [1.0, 2.5], yaw: 0}}
task:
  kind: objectnav
  target: chair
limits: {{max_steps: {max_steps}}}
planner: {planner_yaml}
perception: {{profile: clean}}
"#
    );
    let path = dir.join(format!("{name}.yaml"));
    std::fs::write(&path, text).expect("write scenario");
    path
}
