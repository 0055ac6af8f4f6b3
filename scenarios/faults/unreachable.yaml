# yaml-language-server: $schema=../scenario.schema.json
# The first navigation reports the target unreachable: a reflection event, then recovery.
name: unreachable
description: An injected unreachable target is recorded and the agent recovers.
world:
  rooms:
    - {name: room, type: living_room, min: [0, 0], max: [6, 5]}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [4.0, 3.0], color: [0.6, 0.3, 0.1]}
agent:
  start: {at: [1.0, 1.5], yaw: 0}
task: {kind: objectnav, target: chair}
faults:
  - {tool: navigate_to, call: 1, inject: unreachable}
expect:
  success: true
  events:
    - {kind: unreachable_target}
    - {kind: unreachable}
