# yaml-language-server: $schema=../scenario.schema.json
# A tight action cap per executor call: long navigations end with `no_progress` feedback,
# the failure is recorded, and the planner keeps going in short hops.
name: no-progress
description: The executor reports no_progress when a call runs out of actions.
world:
  rooms:
    - {name: living room, type: living_room, min: [0, 0], max: [5, 4]}
    - {name: kitchen, type: kitchen, min: [5, 0], max: [9, 4]}
  doors:
    - {between: [living room, kitchen], at: [5, 2], width: 0.9}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [7.5, 3.0], color: [0.6, 0.3, 0.1]}
agent:
  start: {at: [1.0, 1.0], yaw: 0}
task: {kind: objectnav, target: chair}
config:
  executor: {max_actions_per_call: 6}
expect:
  events:
    - {kind: no_progress}
