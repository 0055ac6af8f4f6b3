# yaml-language-server: $schema=../scenario.schema.json
# Noisy perception plus a hallucinated box on the far wall at the stop check (the paper's
# OVON 1297 failure): fresh depth at the box's bottom edge reads far beyond 2.5 m, so the
# stop is rejected with the measured value before the verifier is even asked, and the agent
# then stops at the real sink. The planner trusts its arrival, as the paper's MLLM did; the
# close-up misses of an image-cut outline are off (occlusion_miss 0): this scenario is about
# the far box, and that planner has no answer to a sink it cannot see from 0.8 m.
name: far-box-at-stop
description: Under noisy perception a far hallucinated box at stop time is rejected by fresh depth.
world:
  rooms:
    - {name: bathroom, type: bathroom, min: [0, 0], max: [7.4, 5]}
  objects:
    - {category: sink, shape: box, size: [0.6, 0.5, 0.85], at: [3.6, 1.5], color: [0.95, 0.95, 0.95]}
agent:
  start: {at: [1.0, 1.5], yaw: 0}
task: {kind: objectnav, target: sink}
planner: {script: ../planners/trusting.rhai}
perception: {profile: noisy, false_positive_rate: 0.0, miss_rate: 0.0, occlusion_miss: 0.0}
faults:
  # Grounding calls: 1 at the start, 2 after the approach — that one is the false positive.
  - {tool: ground_target, call: 2, inject: false_positive}
expect:
  success: true
  events:
    - {kind: stop_rejected, reason: stop_geometric_failed}
    - {kind: stop_accepted}
