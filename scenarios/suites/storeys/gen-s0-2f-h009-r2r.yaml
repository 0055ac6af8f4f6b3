name: gen-s0-2f-h009-r2r
description: 'Generated two-storey house 9 (3 rooms on floor 0, 5 on floor 1; a straight stair of 16 steps of 0.175 m in the hallway). Same floor: floor 0 (ground floor). R2R instruction (25 words), 10 reference waypoints, geodesic 4.81 m.'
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
    - 5.7
    - 0.65
    yaw: 180.0
    width: 1.0
    steps: 16
    tread: 0.25
  rooms:
  - name: hallway
    type: hallway
    min:
    - 0.0
    - 0.0
    max:
    - 8.9
    - 2.7
  - name: living room
    type: living_room
    min:
    - 0.0
    - 2.7
    max:
    - 5.3
    - 7.2
  - name: kitchen
    type: kitchen
    min:
    - 5.3
    - 2.7
    max:
    - 8.9
    - 7.2
  - name: landing
    type: hallway
    min:
    - 0.0
    - 0.0
    max:
    - 5.9
    - 3.6
    storey: 1
  - name: bedroom
    type: bedroom
    min:
    - 5.9
    - 0.0
    max:
    - 8.9
    - 4.4
    storey: 1
  - name: bedroom 2
    type: bedroom
    min:
    - 0.0
    - 3.6
    max:
    - 2.6
    - 7.2
    storey: 1
  - name: bedroom 3
    type: bedroom
    min:
    - 2.6
    - 3.6
    max:
    - 5.9
    - 7.2
    storey: 1
  - name: bathroom
    type: bathroom
    min:
    - 5.9
    - 4.4
    max:
    - 8.9
    - 7.2
    storey: 1
  doors:
  - between:
    - hallway
    - kitchen
    at:
    - 7.6
    - 2.7
    width: 0.9
  - between:
    - hallway
    - living room
    at:
    - 2.5
    - 2.7
    width: 0.9
  - between:
    - bedroom
    - bathroom
    at:
    - 7.4
    - 4.4
    width: 0.9
  - between:
    - landing
    - bedroom 3
    at:
    - 4.3
    - 3.6
    width: 0.9
  - between:
    - bedroom 3
    - bathroom
    at:
    - 5.9
    - 5.45
    width: 0.9
  - between:
    - bedroom 2
    - bedroom 3
    at:
    - 2.6
    - 5.35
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
    - 0.17
    - 0.51
    - 0.19
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 8.65
    - 0.25
    yaw: 0.0
    color:
    - 0.88
    - 0.87
    - 0.64
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 4.75
    - 5.55
    yaw: -90.0
    color:
    - 0.36
    - 0.4
    - 0.51
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 1.15
    - 6.95
    yaw: 180.0
    color:
    - 0.07
    - 0.08
    - 0.13
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 2.0
    - 5.35
    yaw: 0.0
    color:
    - 0.64
    - 0.23
    - 0.2
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 0.25
    - 5.55
    yaw: 90.0
    color:
    - 0.59
    - 0.31
    - 0.18
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 7.75
    - 6.8
    yaw: 180.0
    color:
    - 0.75
    - 0.71
    - 0.63
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 5.8
    - 3.15
    yaw: 0.0
    color:
    - 0.93
    - 0.95
    - 0.9
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 8.55
    - 5.05
    yaw: -90.0
    color:
    - 0.81
    - 0.82
    - 0.82
  - category: table
    mesh: table/table.urdf
    at:
    - 7.5
    - 4.8
    yaw: 90.0
    scale: 0.8
    color:
    - 0.55
    - 0.4
    - 0.22
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 6.45
    - 5.35
    yaw: 90.0
    color:
    - 0.54
    - 0.27
    - 0.15
  - category: stool
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 6.3
    - 4.55
    yaw: 90.0
    color:
    - 0.27
    - 0.27
    - 0.31
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 0.3
    yaw: 0.0
    color:
    - 0.18
    - 0.58
    - 0.2
    storey: 1
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 5.65
    - 3.35
    yaw: 0.0
    color:
    - 0.87
    - 0.83
    - 0.57
    storey: 1
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 7.8
    - 1.4
    yaw: -90.0
    color:
    - 0.79
    - 0.73
    - 0.9
    storey: 1
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 8.7
    - 4.2
    yaw: 0.0
    color:
    - 0.97
    - 0.89
    - 0.73
    storey: 1
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 7.5
    - 3.0
    yaw: 0.0
    color:
    - 0.28
    - 0.52
    - 0.57
    storey: 1
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 0.4
    - 6.4
    yaw: 90.0
    color:
    - 0.5
    - 0.41
    - 0.2
    storey: 1
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 2.4
    - 7.0
    yaw: 0.0
    color:
    - 0.94
    - 0.93
    - 0.66
    storey: 1
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 3.7
    - 6.8
    yaw: 180.0
    color:
    - 0.5
    - 0.33
    - 0.23
    storey: 1
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 2.8
    - 3.8
    yaw: 0.0
    color:
    - 0.96
    - 0.94
    - 0.74
    storey: 1
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 5.6
    - 6.9
    yaw: 0.0
    color:
    - 0.11
    - 0.5
    - 0.22
    storey: 1
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 6.85
    - 6.8
    yaw: 180.0
    color:
    - 0.97
    - 0.94
    - 0.95
    storey: 1
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 8.6
    - 6.25
    yaw: -90.0
    color:
    - 0.83
    - 0.86
    - 0.94
    storey: 1
agent:
  start:
    at:
    - 1.4
    - 0.4
    yaw: -30.0
task:
  kind: instruction
  instruction: Turn left and walk out of the hallway past the green plant, continue straight into the living room and stop next to the red armchair.
  goal:
  - 2.7
  - 4.95
  goal_z: 0.0
  reference_path:
  - - 1.4
    - 0.4
  - - 1.49
    - 0.91
  - - 1.58
    - 1.42
  - - 1.68
    - 1.93
  - - 1.95
    - 2.23
  - - 2.23
    - 2.53
  - - 2.34
    - 3.13
  - - 2.45
    - 3.73
  - - 2.56
    - 4.33
  - - 2.7
    - 4.95
limits:
  max_steps: 500
config:
  map:
    climb_steps: true
