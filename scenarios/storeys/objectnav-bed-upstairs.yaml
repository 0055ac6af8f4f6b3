# yaml-language-server: $schema=../scenario.schema.json
# Two storeys joined by a straight staircase in the hall; the bed is upstairs.
name: storeys-objectnav-bed-upstairs
description: Find the bed, which is on the upper floor; the stairs climb along the hall's south wall.
world:
  wall: {height: 2.5}
  storeys:
    - {z: 0.0}
    - {z: 2.8}
  rooms:
    - {name: hall, type: hallway, min: [0, 0], max: [6, 4]}
    - {name: kitchen, type: kitchen, min: [6, 0], max: [10, 4]}
    - {name: landing, type: hallway, min: [0, 0], max: [6, 4], storey: 1}
    - {name: bedroom, type: bedroom, min: [6, 0], max: [10, 4], storey: 1}
  doors:
    - {between: [hall, kitchen], at: [6, 2], width: 0.9}
    - {between: [landing, bedroom], at: [6, 3], width: 0.9}
  stairs:
    - {storey: 0, shape: straight, at: [0.5, 0.65], yaw: 0, width: 1.0, steps: 16, tread: 0.25}
  objects:
    - {category: refrigerator, shape: box, size: [0.75, 0.7, 1.8], at: [9.5, 3.5]}
    - {category: bed, shape: box, size: [2.0, 1.6, 0.6], at: [8.5, 1.2], storey: 1}
    - {category: chair, shape: box, size: [0.45, 0.45, 0.9], at: [2.0, 3.4], storey: 1}
agent:
  start: {at: [1.0, 3.0], yaw: 0}
task:
  kind: objectnav
  target: bed
limits: {max_steps: 500}
planner: {kind: heuristic}
# The agent's map plans up the stairs: a copy of tests/fixtures/two-storey-objectnav.yaml.
config: {map: {climb_steps: true}}
perception: {profile: clean}
expect:
  success: true
