# yaml-language-server: $schema=../scenario.schema.json
# R2R-style under noise: the lamp half-way down the corridor is "a plant" to the detector
# from every view. The route follower walks to it and asks to stop there; the verifier
# refuses it on a fresh view. The final segment stays open (it is only done when a stop is
# accepted), the lamp is remembered as not the plant, and the follower grounds again and
# walks on to the real plant at the far end.
name: route-lookalike-landmark
description: A route's final landmark grounded on a look-alike is refused at stop time; the follower searches on and stops at the real one.
world:
  rooms:
    - {name: corridor, type: hallway, min: [0, 0], max: [12, 2]}
  objects:
    - {category: lamp, shape: cylinder, radius: 0.2, height: 1.4, at: [4.0, 1.7], color: [0.9, 0.8, 0.3]}
    - {category: plant, shape: cylinder, radius: 0.22, height: 0.9, at: [11.0, 1.0], color: [0.1, 0.6, 0.2]}
agent:
  start: {at: [0.8, 1.0], yaw: 0}
task:
  kind: instruction
  instruction: Walk down the corridor and stop next to the plant.
  goal: [10.3, 1.0]
perception: {profile: noisy, lookalike_rate: 1.0, false_positive_rate: 0.0, miss_rate: 0.0}
expect:
  success: true
  max_steps: 400
  events:
    - {kind: stop_rejected, reason: stop_semantic_failed}
    - {kind: not_target_skipped}
    - {kind: stop_accepted}
