# yaml-language-server: $schema=../scenario.schema.json
# Forward moves of the first navigation are reported blocked; at the second collision the
# executor gives up with `collision` feedback, the failure is recorded, and the agent recovers.
name: collision
description: Injected collisions end a navigation call with collision feedback.
world:
  rooms:
    - {name: room, type: living_room, min: [0, 0], max: [6, 5]}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [4.0, 2.5], color: [0.6, 0.3, 0.1]}
agent:
  start: {at: [1.0, 2.5], yaw: 0}
task: {kind: objectnav, target: chair}
faults:
  - {tool: navigate_to, call: 1, inject: collision, magnitude: 8}
config:
  executor: {max_collisions: 2}
expect:
  success: true
  events:
    - {kind: collision}
