# yaml-language-server: $schema=../scenario.schema.json
# The start faces a wall 0.3 m away (the wall line x = 6), so the first view is all wall and a
# step forward collides; the chair is behind the agent. Tests that the agent looks around
# instead of pushing into the wall.
name: objectnav-facing-wall
description: The agent starts 0.3 m from a wall, facing it; the chair is behind it.
world:
  rooms:
    - {name: bedroom, type: bedroom, min: [0, 0], max: [6, 5]}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [2.0, 2.5], yaw: 30, color: [0.7, 0.2, 0.2]}
    - {category: bed, shape: box, size: [2.0, 1.6, 0.55], at: [1.2, 4.0], yaw: 0, color: [0.9, 0.9, 0.95]}
    - {category: nightstand, shape: box, size: [0.45, 0.4, 0.55], at: [2.6, 4.55], yaw: 0, color: [0.5, 0.35, 0.2]}
    - {category: lamp, shape: cylinder, radius: 0.15, height: 1.5, at: [0.4, 0.4], color: [0.95, 0.8, 0.3]}
agent:
  start: {at: [5.7, 2.5], yaw: 0}
task:
  kind: objectnav
  target: chair
perception: {profile: clean}
expect:
  success: true
  max_steps: 150
