# yaml-language-server: $schema=../scenario.schema.json
# A combined task as in the paper's real-world runs: a route instruction, then an object
# search. The TODO list carries both; the ST graph keeps evidence across the switch.
name: combined-route-then-teddy
description: Walk down the corridor into the bedroom, then find the teddy bear.
world:
  rooms:
    - {name: corridor, type: hallway, min: [0, 0], max: [7, 2]}
    - {name: bedroom, type: bedroom, min: [3, 2], max: [7, 6]}
  doors:
    - {between: [corridor, bedroom], at: [5.0, 2], width: 1.2}
  objects:
    - {category: plant, shape: cylinder, radius: 0.2, height: 0.8, at: [6.5, 1.0], color: [0.1, 0.6, 0.2]}
    - {category: teddy bear, mesh: teddy_large.urdf, at: [4.0, 5.0], yaw: 0, scale: 1.0}
    - {category: bed, shape: box, size: [1.4, 2.0, 0.5], at: [6.1, 4.6], color: [0.7, 0.7, 0.9]}
agent:
  start: {at: [0.8, 1.0], yaw: 0}
task:
  kind: combined
  instruction: Walk down the corridor to the plant.
  goal: [5.8, 1.0]
  target: teddy bear
expect:
  success: true
  max_steps: 400
