# yaml-language-server: $schema=../scenario.schema.json
# A backtrack across floors, in the house of r2r-down-the-stairs.yaml (episode
# gen-s0-2f-h002-r2r of scenarios/suites/storeys: a straight stair of 18 steps of 0.156 m).
# The planner (floor-hopper.rhai) starts in the upstairs bedroom, explores until it sees the
# stairs, takes them down, looks around on the ground floor, then backtracks to its first
# place, which memory files under floor 1: validation plans onto the stairs up, the run
# walks the flight and drives to the place on the upper floor's map, where the stop is
# accepted.
name: storeys-backtrack-across-floors
description: Down the stairs and back up to the start by a backtrack to a place on the floor above.
world:
  wall:
    height: 2.5
    thickness: 0.1
    color:
    - 0.85
    - 0.85
    - 0.8
  storeys:
  - z: 0.0
  - z: 2.8
  stairs:
  - storey: 0
    shape: straight
    at:
    - 5.95
    - 0.65
    yaw: 180.0
    width: 1.0
    steps: 18
    tread: 0.27
  rooms:
  - name: hallway
    type: hallway
    min:
    - 0.0
    - 0.0
    max:
    - 8.8
    - 2.7
  - name: living room
    type: living_room
    min:
    - 0.0
    - 2.7
    max:
    - 4.6
    - 6.5
  - name: kitchen
    type: kitchen
    min:
    - 4.6
    - 2.7
    max:
    - 8.8
    - 6.5
  - name: landing
    type: hallway
    min:
    - 0.0
    - 0.0
    max:
    - 6.2
    - 3.1
    storey: 1
  - name: bedroom
    type: bedroom
    min:
    - 6.2
    - 0.0
    max:
    - 8.8
    - 6.5
    storey: 1
  - name: bedroom 2
    type: bedroom
    min:
    - 0.0
    - 3.1
    max:
    - 3.6
    - 6.5
    storey: 1
  - name: bathroom
    type: bathroom
    min:
    - 3.6
    - 3.1
    max:
    - 6.2
    - 6.5
    storey: 1
  doors:
  - between:
    - hallway
    - living room
    at:
    - 2.2
    - 2.7
    width: 0.9
  - between:
    - living room
    - kitchen
    at:
    - 4.6
    - 3.95
    width: 0.9
  - between:
    - landing
    - bedroom 2
    at:
    - 1.4
    - 3.1
    width: 0.9
  - between:
    - bedroom 2
    - bathroom
    at:
    - 3.6
    - 4.6
    width: 0.9
  - between:
    - landing
    - bathroom
    at:
    - 5.05
    - 3.1
    width: 0.9
  - between:
    - bedroom
    - bathroom
    at:
    - 6.2
    - 5.0
    width: 0.9
  objects:
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 0.3
    yaw: 0.0
    color:
    - 0.11
    - 0.51
    - 0.17
  - category: shelf
    shape: box
    size:
    - 0.9
    - 0.3
    - 1.8
    at:
    - 0.25
    - 1.25
    yaw: 90.0
    color:
    - 0.5
    - 0.4
    - 0.25
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 0.25
    - 2.45
    yaw: 0.0
    color:
    - 0.87
    - 0.84
    - 0.56
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 0.55
    - 5.05
    yaw: 90.0
    color:
    - 0.37
    - 0.38
    - 0.5
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 4.35
    - 5.75
    yaw: -90.0
    color:
    - 0.06
    - 0.09
    - 0.11
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 2.1
    - 5.2
    yaw: 0.0
    color:
    - 0.61
    - 0.26
    - 0.16
  - category: table
    mesh: table/table.urdf
    at:
    - 2.15
    - 4.2
    yaw: 0.0
    scale: 0.6
    color:
    - 0.51
    - 0.34
    - 0.23
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 8.4
    - 4.85
    yaw: -90.0
    color:
    - 0.79
    - 0.73
    - 0.7
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 7.45
    - 6.05
    yaw: 180.0
    color:
    - 0.94
    - 0.9
    - 0.88
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 6.0
    - 6.15
    yaw: 180.0
    color:
    - 0.85
    - 0.85
    - 0.87
  - category: table
    mesh: table/table.urdf
    at:
    - 6.95
    - 4.75
    yaw: 0.0
    scale: 0.8
    color:
    - 0.54
    - 0.41
    - 0.21
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 7.1
    - 3.55
    yaw: 0.0
    color:
    - 0.48
    - 0.32
    - 0.19
  - category: stool
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 5.85
    - 5.05
    yaw: 0.0
    color:
    - 0.29
    - 0.28
    - 0.35
  - category: cabinet
    shape: box
    size:
    - 1.0
    - 0.45
    - 1.9
    at:
    - 6.05
    - 3.0
    yaw: 0.0
    color:
    - 0.62
    - 0.48
    - 0.43
  - category: plant
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 8.55
    - 2.95
    yaw: 0.0
    color:
    - 0.18
    - 0.51
    - 0.2
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 7.65
    - 1.1
    yaw: 0.0
    color:
    - 0.74
    - 0.66
    - 0.81
    storey: 1
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 8.4
    - 3.15
    yaw: -90.0
    color:
    - 0.54
    - 0.38
    - 0.22
    storey: 1
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 8.5
    - 6.2
    yaw: 0.0
    color:
    - 0.16
    - 0.53
    - 0.21
    storey: 1
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.1
    - 5.45
    yaw: 90.0
    color:
    - 0.72
    - 0.65
    - 0.85
    storey: 1
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 3.1
    - 3.2
    yaw: 0.0
    color:
    - 0.76
    - 0.89
    - 0.92
    storey: 1
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 3.4
    - 6.3
    yaw: 0.0
    color:
    - 0.92
    - 0.88
    - 0.67
    storey: 1
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 5.15
    - 6.1
    yaw: 180.0
    color:
    - 0.92
    - 0.94
    - 0.89
    storey: 1
agent:
  start: {at: [0.85, 3.7], yaw: -150.0, z: 2.8}
task:
  kind: instruction
  instruction: Go down the stairs, then come back up to where you started and stop there.
  goal: [0.85, 3.7]
  goal_z: 2.8
limits: {max_steps: 500}
planner: {script: ../planners/floor-hopper.rhai}
perception: {profile: clean}
config: {map: {climb_steps: true}}
expect:
  success: true
  events:
    - {kind: floor_changed}
    - {kind: backtracked, reason: arrived}
    - {kind: stop_accepted}
