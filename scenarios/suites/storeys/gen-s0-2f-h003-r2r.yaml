name: gen-s0-2f-h003-r2r
description: 'Generated two-storey house 3 (3 rooms on floor 0, 3 on floor 1; a straight stair of 16 steps of 0.175 m in the hallway). Same floor: floor 1 (upper floor). R2R instruction (27 words), 16 reference waypoints, geodesic 9.55 m.'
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
    - 3.9
    - 0.6
    yaw: 0.0
    width: 0.9
    steps: 16
    tread: 0.27
  rooms:
  - name: hallway
    type: hallway
    min:
    - 0.0
    - 0.0
    max:
    - 10.0
    - 3.1
  - name: living room
    type: living_room
    min:
    - 0.0
    - 3.1
    max:
    - 6.1
    - 6.3
  - name: kitchen
    type: kitchen
    min:
    - 6.1
    - 3.1
    max:
    - 10.0
    - 6.3
  - name: bedroom
    type: bedroom
    min:
    - 0.0
    - 0.0
    max:
    - 3.7
    - 6.3
    storey: 1
  - name: landing
    type: hallway
    min:
    - 3.7
    - 0.0
    max:
    - 10.0
    - 3.6
    storey: 1
  - name: bathroom
    type: bathroom
    min:
    - 3.7
    - 3.6
    max:
    - 10.0
    - 6.3
    storey: 1
  doors:
  - between:
    - hallway
    - kitchen
    at:
    - 8.5
    - 3.1
    width: 0.9
  - between:
    - hallway
    - living room
    at:
    - 4.75
    - 3.1
    width: 0.9
  - between:
    - bedroom
    - bathroom
    at:
    - 3.7
    - 5.2
    width: 0.9
  - between:
    - landing
    - bathroom
    at:
    - 5.5
    - 3.6
    width: 0.9
  objects:
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 2.35
    - 3.65
    yaw: 0.0
    color:
    - 0.34
    - 0.44
    - 0.57
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 4.35
    - 6.05
    yaw: 180.0
    color:
    - 0.11
    - 0.1
    - 0.05
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 6.0
    yaw: 0.0
    color:
    - 0.17
    - 0.58
    - 0.17
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 0.25
    - 3.35
    yaw: 0.0
    color:
    - 0.88
    - 0.82
    - 0.56
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 5.85
    - 5.45
    yaw: -90.0
    color:
    - 0.5
    - 0.4
    - 0.22
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 8.75
    - 5.9
    yaw: 180.0
    color:
    - 0.73
    - 0.67
    - 0.65
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 6.9
    - 5.85
    yaw: 180.0
    color:
    - 0.9
    - 0.89
    - 0.94
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 9.05
    - 4.65
    yaw: 0.0
    color:
    - 0.51
    - 0.32
    - 0.18
  - category: stool
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 7.4
    - 4.15
    yaw: 0.0
    color:
    - 0.31
    - 0.25
    - 0.31
  - category: plant
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 6.35
    - 3.35
    yaw: 0.0
    color:
    - 0.13
    - 0.52
    - 0.24
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.1
    - 4.6
    yaw: 90.0
    color:
    - 0.72
    - 0.74
    - 0.88
    storey: 1
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 1.2
    - 5.9
    yaw: 180.0
    color:
    - 0.58
    - 0.37
    - 0.22
    storey: 1
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 2.05
    - 0.1
    yaw: 0.0
    color:
    - 0.75
    - 0.83
    - 0.95
    storey: 1
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 0.3
    yaw: 0.0
    color:
    - 0.14
    - 0.51
    - 0.21
    storey: 1
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 4.0
    - 3.3
    yaw: 0.0
    color:
    - 0.13
    - 0.54
    - 0.24
    storey: 1
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 6.9
    - 4.0
    yaw: 0.0
    color:
    - 0.92
    - 0.89
    - 0.86
    storey: 1
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 7.75
    - 3.9
    yaw: 0.0
    color:
    - 0.81
    - 0.93
    - 0.94
    storey: 1
  - category: bathtub
    shape: box
    size:
    - 1.7
    - 0.75
    - 0.55
    at:
    - 8.8
    - 5.85
    yaw: 180.0
    color:
    - 0.91
    - 0.97
    - 0.99
    storey: 1
  - category: plant
    shape: cylinder
    radius: 0.15
    height: 0.6
    at:
    - 9.75
    - 3.85
    yaw: 0.0
    color:
    - 0.2
    - 0.58
    - 0.17
    storey: 1
agent:
  start:
    at:
    - 0.75
    - 3.05
    yaw: 0.0
    z: 2.8
task:
  kind: instruction
  instruction: Walk out of the bedroom past the light grey bed, continue straight into the bathroom, walking past the white toilet and stop next to the white bathtub.
  goal:
  - 9.7
  - 5.25
  goal_z: 2.8
  reference_path:
  - - 0.75
    - 3.05
  - - 1.29
    - 3.31
  - - 1.83
    - 3.57
  - - 2.38
    - 3.83
  - - 2.76
    - 4.19
  - - 3.14
    - 4.56
  - - 3.53
    - 4.93
  - - 4.21
    - 4.96
  - - 4.89
    - 4.99
  - - 5.58
    - 5.03
  - - 6.26
    - 5.06
  - - 6.94
    - 5.09
  - - 7.63
    - 5.13
  - - 8.31
    - 5.16
  - - 8.99
    - 5.19
  - - 9.7
    - 5.25
limits:
  max_steps: 500
config:
  map:
    climb_steps: true
