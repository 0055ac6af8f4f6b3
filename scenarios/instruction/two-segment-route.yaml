# yaml-language-server: $schema=../scenario.schema.json
# A two-segment route: a measured walk, a left turn into the next room, a landmark stop.
name: two-segment-route
description: Walk forward 3 meters, then turn left and stop next to the table.
world:
  rooms:
    - {name: hall, type: hallway, min: [0, 0], max: [6, 3]}
    - {name: office, type: office, min: [2.5, 3], max: [6, 7]}
  doors:
    - {between: [hall, office], at: [4.0, 3], width: 1.4}
  objects:
    - {category: table, mesh: table/table.urdf, at: [4.2, 5.6], yaw: 0, scale: 1.0}
    - {category: cabinet, shape: box, size: [0.5, 1.0, 1.2], at: [5.6, 1.5], color: [0.55, 0.4, 0.25]}
agent:
  start: {at: [0.8, 1.5], yaw: 0}
task:
  kind: instruction
  instruction: Walk forward 3 meters, then turn left and stop next to the table.
  goal: [4.2, 4.8]
expect:
  success: true
  max_steps: 300
