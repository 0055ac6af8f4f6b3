# yaml-language-server: $schema=../scenario.schema.json
# Under noisy perception the detector calls the armchair next to the start "a chair" from
# every angle (look-alike rate 1.0), while the chair is two rooms away. The stop at the
# armchair passes depth but the verifier on the fresh view refuses it; the armchair is then
# remembered as not the target, and the agent finds the chair.
name: lookalike-near-start
description: A persistent look-alike near the start is refused at stop time; the real target is two rooms away.
world:
  rooms:
    - {name: living room, type: living_room, min: [0, 0], max: [4, 4]}
    - {name: hall, type: hallway, min: [4, 0], max: [6, 4]}
    - {name: bedroom, type: bedroom, min: [6, 0], max: [10, 4]}
  doors:
    - {between: [living room, hall], at: [4, 2], width: 1.0}
    - {between: [hall, bedroom], at: [6, 2], width: 1.0}
  objects:
    - {category: armchair, shape: box, size: [0.8, 0.8, 0.8], at: [2.6, 1.0], color: [0.6, 0.2, 0.2]}
    - {category: chair, shape: box, size: [0.45, 0.45, 0.9], at: [8.8, 3.0], color: [0.54, 0.28, 0.18]}
agent:
  start: {at: [1.0, 2.0], yaw: 0}
task: {kind: objectnav, target: chair}
perception: {profile: noisy, lookalike_rate: 1.0, false_positive_rate: 0.0, miss_rate: 0.0}
expect:
  success: true
  events:
    - {kind: verifier, reason: not_target}
    - {kind: stop_rejected, reason: stop_semantic_failed}
    - {kind: stop_accepted}
