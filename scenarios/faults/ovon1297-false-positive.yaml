# yaml-language-server: $schema=../scenario.schema.json
# The paper's HM3D-OVON 1297 case: at the stop check the detector grounds a false positive
# on the far wall; fresh depth there reads about 4.6 m, so the harness rejects the stop
# (despite the projected navigation target being close) and the agent then succeeds. The
# planner is one that stops on any box once its approach arrived, as the paper's MLLM did
# (the offline planner would first check that the box is where it went).
name: ovon1297-false-positive
description: A false positive at stop time is rejected by fresh depth; the episode then succeeds.
world:
  rooms:
    - {name: hall, type: living_room, min: [0, 0], max: [7.4, 5]}
  objects:
    - {category: picture, shape: box, size: [0.08, 0.9, 0.7], at: [3.6, 1.5], color: [0.8, 0.2, 0.5]}
    - {category: plant, shape: cylinder, radius: 0.2, height: 0.8, at: [1.0, 4.3], color: [0.1, 0.6, 0.2]}
agent:
  start: {at: [1.0, 1.5], yaw: 0}
task: {kind: objectnav, target: picture}
planner: {script: ../planners/trusting.rhai}
faults:
  # Grounding calls: 1 at the start, 2 after the approach — that one is the false positive.
  - {tool: ground_target, call: 2, inject: false_positive}
expect:
  success: true
  events:
    - {kind: stop_rejected, reason: stop_geometric_failed}
    - {kind: stop_accepted, reason: depth}
