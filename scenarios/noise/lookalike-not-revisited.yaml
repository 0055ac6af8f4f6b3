# yaml-language-server: $schema=../scenario.schema.json
# The lamp by the start looks like "a plant" to the noisy detector from every view. Once
# the verifier has refused it at stop time it is remembered as not the target: later
# groundings skip it (not_target_skipped) instead of leading the agent back to it, and the
# plant at the far end of the room is found within the budget.
name: lookalike-not-revisited
description: A look-alike refused at stop time is skipped by later groundings, not revisited.
world:
  rooms:
    - {name: living room, type: living_room, min: [0, 0], max: [8, 4]}
  objects:
    - {category: lamp, shape: cylinder, radius: 0.2, height: 1.4, at: [2.4, 2.8], color: [0.9, 0.8, 0.3]}
    - {category: plant, shape: cylinder, radius: 0.25, height: 1.0, at: [7.2, 1.0], color: [0.1, 0.6, 0.2]}
agent:
  start: {at: [1.0, 1.5], yaw: 30}
task: {kind: objectnav, target: plant}
perception: {profile: noisy, lookalike_rate: 1.0, false_positive_rate: 0.0, miss_rate: 0.0}
expect:
  success: true
  max_steps: 400
  events:
    - {kind: stop_rejected, reason: stop_semantic_failed}
    - {kind: not_target_skipped}
    - {kind: stop_accepted}
