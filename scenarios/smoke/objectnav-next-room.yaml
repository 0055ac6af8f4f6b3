# yaml-language-server: $schema=../scenario.schema.json
# The docs/design.md §9 example: the chair is not visible from the start; the agent has to find the
# door on the right and search the kitchen.
name: objectnav-next-room
description: The chair is in the kitchen, through the door on the right.
world:
  wall: {height: 2.5, thickness: 0.1, color: [0.85, 0.85, 0.8]}
  rooms:                               # axis-aligned rectangles; shared edges become walls
    - {name: living room, type: living_room, min: [0, 0], max: [5, 4]}
    - {name: kitchen, type: kitchen, min: [5, 0], max: [9, 4]}
  doors:                               # an opening in the wall between two rooms
    - {between: [living room, kitchen], at: [5, 2], width: 0.9}
  objects:                             # category is what detectors and tasks refer to
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [7.5, 3.0], yaw: 0, color: [0.6, 0.3, 0.1]}
    - {category: plant, shape: cylinder, radius: 0.2, height: 0.8, at: [1, 3.5], color: [0.1, 0.6, 0.2]}
    - {category: table, mesh: table/table.urdf, at: [2, 2], yaw: 90, scale: 1.0}
agent:
  start: {at: [1.0, 1.0], yaw: 0}
task:
  kind: objectnav
  target: chair
limits: {max_steps: 500}
planner: {kind: heuristic}
perception: {profile: clean}
harness: {memory: true, graph: true, stop_validation: true}
expect:
  success: true
  max_steps: 200
