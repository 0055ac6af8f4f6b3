name: gen-s0-2f-h000-rxr
description: 'Generated two-storey house 0 (3 rooms on floor 0, 4 on floor 1; a L-shaped stair of 18 steps of 0.156 m in the hallway). Same floor: floor 0 (ground floor). RXR instruction (84 words), 24 reference waypoints, geodesic 4.45 m.'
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
    shape: l
    at:
    - 4.66
    - 0.65
    yaw: 180.0
    width: 1.0
    steps: 18
    tread: 0.27
    landing_after: 13
    turn: right
  rooms:
  - name: hallway
    type: hallway
    min:
    - 0.0
    - 0.0
    max:
    - 10.8
    - 2.9
  - name: living room
    type: living_room
    min:
    - 0.0
    - 2.9
    max:
    - 5.7
    - 7.3
  - name: kitchen
    type: kitchen
    min:
    - 5.7
    - 2.9
    max:
    - 10.8
    - 7.3
  - name: landing
    type: hallway
    min:
    - 0.0
    - 0.0
    max:
    - 5.6
    - 3.6
    storey: 1
  - name: bathroom
    type: bathroom
    min:
    - 5.6
    - 0.0
    max:
    - 10.8
    - 2.9
    storey: 1
  - name: bedroom
    type: bedroom
    min:
    - 5.6
    - 2.9
    max:
    - 10.8
    - 7.3
    storey: 1
  - name: bedroom 2
    type: bedroom
    min:
    - 0.0
    - 3.6
    max:
    - 5.6
    - 7.3
    storey: 1
  doors:
  - between:
    - hallway
    - living room
    at:
    - 3.8
    - 2.9
    width: 0.9
  - between:
    - living room
    - kitchen
    at:
    - 5.7
    - 4.7
    width: 0.9
  - between:
    - bedroom
    - bedroom 2
    at:
    - 5.6
    - 5.55
    width: 0.9
  - between:
    - bathroom
    - bedroom
    at:
    - 7.25
    - 2.9
    width: 0.9
  - between:
    - landing
    - bedroom 2
    at:
    - 3.6
    - 3.6
    width: 0.9
  objects:
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 10.5
    - 2.6
    yaw: 0.0
    color:
    - 0.14
    - 0.57
    - 0.2
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 10.55
    - 0.25
    yaw: 0.0
    color:
    - 0.92
    - 0.84
    - 0.58
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 2.8
    - 6.75
    yaw: 180.0
    color:
    - 0.34
    - 0.41
    - 0.52
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 0.25
    - 4.8
    yaw: 90.0
    color:
    - 0.05
    - 0.06
    - 0.07
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 1.3
    - 4.15
    yaw: 0.0
    color:
    - 0.64
    - 0.29
    - 0.17
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 7.0
    yaw: 0.0
    color:
    - 0.14
    - 0.57
    - 0.16
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 5.45
    - 7.05
    yaw: 0.0
    color:
    - 0.88
    - 0.82
    - 0.59
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 7.35
    - 3.3
    yaw: 0.0
    color:
    - 0.73
    - 0.74
    - 0.72
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 7.2
    - 6.85
    yaw: 180.0
    color:
    - 0.9
    - 0.91
    - 0.94
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 10.45
    - 6.45
    yaw: -90.0
    color:
    - 0.75
    - 0.77
    - 0.89
  - category: table
    mesh: table/table.urdf
    at:
    - 7.95
    - 4.6
    yaw: 90.0
    scale: 0.8
    color:
    - 0.52
    - 0.4
    - 0.23
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 9.3
    - 6.15
    yaw: 90.0
    color:
    - 0.53
    - 0.25
    - 0.11
  - category: cabinet
    shape: box
    size:
    - 1.0
    - 0.45
    - 1.9
    at:
    - 10.5
    - 5.25
    yaw: -90.0
    color:
    - 0.59
    - 0.54
    - 0.36
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 5.3
    - 3.3
    yaw: 0.0
    color:
    - 0.12
    - 0.51
    - 0.16
    storey: 1
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 10.4
    - 0.9
    yaw: -90.0
    color:
    - 0.89
    - 0.92
    - 0.87
    storey: 1
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 9.9
    - 2.6
    yaw: 180.0
    color:
    - 0.84
    - 0.84
    - 0.85
    storey: 1
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 9.0
    - 0.1
    yaw: 0.0
    color:
    - 0.77
    - 0.84
    - 0.86
    storey: 1
  - category: plant
    shape: cylinder
    radius: 0.15
    height: 0.6
    at:
    - 5.85
    - 0.25
    yaw: 0.0
    color:
    - 0.1
    - 0.56
    - 0.19
    storey: 1
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 7.9
    - 6.2
    yaw: 180.0
    color:
    - 0.72
    - 0.74
    - 0.9
    storey: 1
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 10.4
    - 6.15
    yaw: -90.0
    color:
    - 0.55
    - 0.32
    - 0.16
    storey: 1
  - category: tv
    shape: box
    size:
    - 1.0
    - 0.3
    - 1.0
    at:
    - 10.55
    - 4.05
    yaw: -90.0
    color:
    - 0.04
    - 0.11
    - 0.13
    storey: 1
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 2.2
    - 6.2
    yaw: 180.0
    color:
    - 0.8
    - 0.74
    - 0.85
    storey: 1
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 0.4
    - 4.5
    yaw: 90.0
    color:
    - 0.51
    - 0.33
    - 0.24
    storey: 1
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 5.4
    - 7.1
    yaw: 0.0
    color:
    - 0.91
    - 0.88
    - 0.71
    storey: 1
  - category: tv
    shape: box
    size:
    - 1.0
    - 0.3
    - 1.0
    at:
    - 0.25
    - 6.55
    yaw: 90.0
    color:
    - 0.08
    - 0.11
    - 0.08
    storey: 1
agent:
  start:
    at:
    - 4.85
    - 2.05
    yaw: -150.0
task:
  kind: instruction
  instruction: You are starting in the hallway of the house. Turn left and walk over to the yellow lamp and stand next to it for a moment. From there, head towards the doorway that leads out of this room. Go through the doorway into the living room and turn right. Go through the doorway into the kitchen and turn right. Keep walking through the kitchen until you reach the light grey counter, then stop right next to it. That is the end of the route.
  goal:
  - 6.25
  - 3.85
  goal_z: 0.0
  reference_path:
  - - 4.85
    - 2.05
  - - 5.52
    - 1.85
  - - 6.18
    - 1.64
  - - 6.85
    - 1.44
  - - 7.51
    - 1.24
  - - 8.18
    - 1.03
  - - 8.84
    - 0.83
  - - 9.51
    - 0.63
  - - 10.18
    - 0.43
  - - 9.5
    - 0.68
  - - 8.82
    - 0.93
  - - 8.14
    - 1.18
  - - 7.46
    - 1.43
  - - 6.79
    - 1.68
  - - 6.11
    - 1.93
  - - 5.43
    - 2.17
  - - 4.75
    - 2.42
  - - 4.08
    - 2.68
  - - 4.08
    - 3.13
  - - 4.56
    - 3.56
  - - 5.04
    - 3.99
  - - 5.53
    - 4.43
  - - 5.93
    - 4.43
  - - 6.25
    - 3.85
limits:
  max_steps: 500
config:
  map:
    climb_steps: true
