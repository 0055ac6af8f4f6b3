# yaml-language-server: $schema=../scenario.schema.json
# The noisy detector hallucinates boxes on the living-room walls; seen from close up they
# are gone. An approach that arrives and then grounds nothing is recorded as inconsistent
# grounding (reflection memory), and a box seen later at that spot is offered only flagged
# (vanished_box): the agent explores on instead of walking back to it, and finds the plant
# in the bedroom.
name: vanished-not-reapproached
description: A hypothesis that vanished on arrival is recorded and not approached again.
world:
  rooms:
    - {name: living room, type: living_room, min: [0, 0], max: [6, 4]}
    - {name: bedroom, type: bedroom, min: [6, 0], max: [10, 4]}
  doors:
    - {between: [living room, bedroom], at: [6, 2.0], width: 0.9}
  objects:
    - {category: plant, shape: cylinder, radius: 0.25, height: 1.0, at: [9.0, 3.2], color: [0.1, 0.6, 0.2]}
agent:
  start: {at: [1.0, 1.5], yaw: 0}
seed: 5
task: {kind: objectnav, target: plant}
perception: {profile: noisy, false_positive_rate: 0.3, lookalike_rate: 0.0, miss_rate: 0.0}
expect:
  success: true
  max_steps: 190
  events:
    - {kind: inconsistent_grounding}
    - {kind: vanished_box}
    - {kind: stop_accepted}
