# yaml-language-server: $schema=../scenario.schema.json
# Enter a named room through its door and stop by an object in it.
name: enter-kitchen-stop-by-fridge
description: Go through the door into the kitchen and stop by the refrigerator.
world:
  rooms:
    - {name: living room, type: living_room, min: [0, 0], max: [5, 4]}
    - {name: kitchen, type: kitchen, min: [5, 0], max: [9, 4]}
  doors:
    - {between: [living room, kitchen], at: [5, 2], width: 1.0}
  objects:
    - {category: refrigerator, shape: box, size: [0.7, 0.7, 1.8], at: [8.4, 2.4], color: [0.9, 0.9, 0.95]}
    - {category: sofa, shape: box, size: [2.0, 0.8, 0.8], at: [2.0, 0.6], color: [0.3, 0.3, 0.6]}
    - {category: table, mesh: table/table.urdf, at: [1.5, 3.0], yaw: 90, scale: 1.0}
agent:
  start: {at: [3.4, 2.0], yaw: 0}
task:
  kind: instruction
  instruction: Go through the door into the kitchen and stop by the refrigerator.
  goal: [7.6, 2.4]
expect:
  success: true
  max_steps: 250
