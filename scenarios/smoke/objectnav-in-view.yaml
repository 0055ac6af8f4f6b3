# yaml-language-server: $schema=../scenario.schema.json
# The easiest ObjectNav case: the chair stands 2.5 m straight ahead of the start, inside the
# first view. A run that fails here has a broken perception or stop path, not a search problem.
name: objectnav-in-view
description: A chair stands 2.5 m in front of the agent in a single living room.
world:
  rooms:
    - {name: living room, type: living_room, min: [0, 0], max: [6, 5]}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [3.5, 2.5], yaw: 0, color: [0.6, 0.3, 0.1]}
    - {category: sofa, shape: box, size: [2.0, 0.9, 0.8], at: [3.0, 4.4], yaw: 0, color: [0.25, 0.3, 0.55]}
    - {category: plant, shape: cylinder, radius: 0.2, height: 0.8, at: [5.5, 0.5], color: [0.1, 0.6, 0.2]}
    - {category: bookshelf, shape: box, size: [0.35, 1.2, 1.8], at: [5.75, 3.0], yaw: 0, color: [0.45, 0.3, 0.2]}
agent:
  start: {at: [1.0, 2.5], yaw: 0}
task:
  kind: objectnav
  target: chair
limits: {max_steps: 500}
planner: {kind: heuristic}
perception: {profile: clean}
expect:
  success: true
  max_steps: 120
