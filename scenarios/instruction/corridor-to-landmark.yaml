# yaml-language-server: $schema=../scenario.schema.json
# R2R-style: follow a corridor, then stop at a landmark.
name: corridor-to-landmark
description: Walk down the corridor and stop next to the plant at its far end.
world:
  rooms:
    - {name: corridor, type: hallway, min: [0, 0], max: [10, 2]}
  objects:
    - {category: plant, shape: cylinder, radius: 0.22, height: 0.9, at: [8.9, 1.0], color: [0.1, 0.6, 0.2]}
    - {category: bench, shape: box, size: [1.2, 0.4, 0.45], at: [3.0, 0.25], color: [0.5, 0.35, 0.2]}
agent:
  start: {at: [0.8, 1.0], yaw: 0}
task:
  kind: instruction
  instruction: Walk down the corridor and stop next to the plant.
  goal: [8.2, 1.0]
expect:
  success: true
  max_steps: 200
