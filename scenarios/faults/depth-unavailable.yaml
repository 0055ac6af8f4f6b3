# yaml-language-server: $schema=../scenario.schema.json
# Depth is unavailable at the stop check: the projected-target fallback decides (<= 1.0 m).
name: depth-unavailable
description: With no depth at stop time, the distance to the projected navigation target decides.
world:
  rooms:
    - {name: room, type: living_room, min: [0, 0], max: [6, 5]}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [3.5, 2.5], color: [0.6, 0.3, 0.1]}
agent:
  start: {at: [1.0, 2.5], yaw: 0}
task: {kind: objectnav, target: chair}
faults:
  - {at_step: 0, tool: query_depth, inject: depth_unavailable}
expect:
  success: true
  events:
    - {kind: stop_accepted, reason: projected}
