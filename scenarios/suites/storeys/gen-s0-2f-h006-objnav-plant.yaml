name: gen-s0-2f-h006-objnav-plant
description: 'Generated two-storey house 6 (4 rooms on floor 0, 5 on floor 1; a L-shaped stair of 18 steps of 0.156 m in the hallway). Crosses floors: from floor 0 (ground floor) to floor 1 (upper floor). Find the plant (0 instances of ''plant'' on floor 0, 2 on floor 1); start on floor 0 (ground floor) in the hallway, target on floor 1 (upper floor), up the stairs, geodesic 15.48 m; look-alikes present: lamp.'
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
    - 7.05
    yaw: 180.0
    width: 1.0
    steps: 18
    tread: 0.27
    landing_after: 13
    turn: left
  rooms:
  - name: hallway
    type: hallway
    min:
    - 0.0
    - 4.8
    max:
    - 10.9
    - 7.7
  - name: kitchen
    type: kitchen
    min:
    - 0.0
    - 0.0
    max:
    - 3.4
    - 4.8
  - name: bathroom
    type: bathroom
    min:
    - 3.4
    - 0.0
    max:
    - 6.0
    - 4.8
  - name: living room
    type: living_room
    min:
    - 6.0
    - 0.0
    max:
    - 10.9
    - 4.8
  - name: bedroom
    type: bedroom
    min:
    - 0.0
    - 0.0
    max:
    - 5.1
    - 4.3
    storey: 1
  - name: office
    type: office
    min:
    - 5.1
    - 0.0
    max:
    - 8.3
    - 4.9
    storey: 1
  - name: bathroom 2
    type: bathroom
    min:
    - 8.3
    - 0.0
    max:
    - 10.9
    - 4.9
    storey: 1
  - name: landing
    type: hallway
    min:
    - 0.0
    - 4.3
    max:
    - 5.1
    - 7.7
    storey: 1
  - name: bedroom 2
    type: bedroom
    min:
    - 5.1
    - 4.9
    max:
    - 10.9
    - 7.7
    storey: 1
  doors:
  - between:
    - kitchen
    - bathroom
    at:
    - 3.4
    - 3.3
    width: 0.9
  - between:
    - hallway
    - bathroom
    at:
    - 4.6
    - 4.8
    width: 0.9
  - between:
    - hallway
    - living room
    at:
    - 9.05
    - 4.8
    width: 0.9
  - between:
    - office
    - bedroom 2
    at:
    - 6.45
    - 4.9
    width: 0.9
  - between:
    - office
    - bathroom 2
    at:
    - 8.3
    - 3.2
    width: 0.9
  - between:
    - bedroom
    - landing
    at:
    - 3.5
    - 4.3
    width: 0.9
  - between:
    - bedroom
    - office
    at:
    - 5.1
    - 1.15
    width: 0.9
  objects:
  - category: shelf
    shape: box
    size:
    - 0.9
    - 0.3
    - 1.8
    at:
    - 2.95
    - 5.05
    yaw: 0.0
    color:
    - 0.56
    - 0.39
    - 0.24
  - category: stool
    shape: cylinder
    radius: 0.18
    height: 0.5
    at:
    - 10.65
    - 7.45
    yaw: 0.0
    color:
    - 0.45
    - 0.34
    - 0.25
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 0.4
    - 3.1
    yaw: 90.0
    color:
    - 0.71
    - 0.73
    - 0.64
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 1.65
    - 4.35
    yaw: 180.0
    color:
    - 0.94
    - 0.94
    - 0.87
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 0.35
    - 1.1
    yaw: 90.0
    color:
    - 0.81
    - 0.78
    - 0.82
  - category: table
    mesh: table/table.urdf
    at:
    - 1.6
    - 1.35
    yaw: 0.0
    scale: 0.8
    color:
    - 0.5
    - 0.34
    - 0.17
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 1.95
    - 2.45
    yaw: 90.0
    color:
    - 0.49
    - 0.28
    - 0.2
  - category: cabinet
    shape: box
    size:
    - 1.0
    - 0.45
    - 1.9
    at:
    - 3.1
    - 0.95
    yaw: -90.0
    color:
    - 0.63
    - 0.51
    - 0.44
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 5.6
    - 2.45
    yaw: -90.0
    color:
    - 0.96
    - 0.93
    - 0.89
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 5.7
    - 1.45
    yaw: -90.0
    color:
    - 0.88
    - 0.89
    - 0.91
  - category: bathtub
    shape: box
    size:
    - 1.7
    - 0.75
    - 0.55
    at:
    - 5.05
    - 0.45
    yaw: 0.0
    color:
    - 0.93
    - 0.92
    - 0.99
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 5.9
    - 3.65
    yaw: -90.0
    color:
    - 0.75
    - 0.88
    - 0.88
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 10.35
    - 1.1
    yaw: -90.0
    color:
    - 0.39
    - 0.37
    - 0.56
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 9.0
    - 0.25
    yaw: 0.0
    color:
    - 0.1
    - 0.04
    - 0.11
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 7.6
    - 1.15
    yaw: 0.0
    color:
    - 0.6
    - 0.22
    - 0.16
  - category: table
    mesh: table/table.urdf
    at:
    - 7.35
    - 3.05
    yaw: 90.0
    scale: 0.6
    color:
    - 0.56
    - 0.43
    - 0.24
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 10.65
    - 4.55
    yaw: 0.0
    color:
    - 0.9
    - 0.88
    - 0.65
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 7.35
    - 0.25
    yaw: 0.0
    color:
    - 0.53
    - 0.32
    - 0.18
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.1
    - 2.55
    yaw: 90.0
    color:
    - 0.72
    - 0.73
    - 0.83
    storey: 1
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 2.8
    - 0.4
    yaw: 0.0
    color:
    - 0.51
    - 0.34
    - 0.2
    storey: 1
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 3.35
    - 2.05
    yaw: 0.0
    color:
    - 0.29
    - 0.49
    - 0.63
    storey: 1
  - category: desk
    shape: box
    size:
    - 1.4
    - 0.7
    - 0.75
    at:
    - 7.85
    - 1.2
    yaw: -90.0
    color:
    - 0.51
    - 0.38
    - 0.16
    storey: 1
  - category: chair
    shape: box
    size:
    - 0.5
    - 0.5
    - 1.0
    at:
    - 6.35
    - 2.35
    yaw: 0.0
    color:
    - 0.15
    - 0.12
    - 0.22
    storey: 1
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.9
    at:
    - 5.35
    - 2.8
    yaw: 90.0
    color:
    - 0.6
    - 0.4
    - 0.24
    storey: 1
  - category: cabinet
    shape: box
    size:
    - 0.8
    - 0.5
    - 1.2
    at:
    - 6.65
    - 0.35
    yaw: 0.0
    color:
    - 0.5
    - 0.53
    - 0.56
    storey: 1
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 8.0
    - 4.6
    yaw: 0.0
    color:
    - 0.14
    - 0.53
    - 0.22
    storey: 1
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 9.95
    - 0.4
    yaw: 0.0
    color:
    - 0.9
    - 0.94
    - 0.87
    storey: 1
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 9.85
    - 4.6
    yaw: 180.0
    color:
    - 0.9
    - 0.91
    - 0.88
    storey: 1
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 4.8
    - 4.6
    yaw: 0.0
    color:
    - 0.15
    - 0.55
    - 0.19
    storey: 1
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 8.4
    - 6.6
    yaw: 180.0
    color:
    - 0.73
    - 0.71
    - 0.86
    storey: 1
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 5.5
    - 6.9
    yaw: 90.0
    color:
    - 0.51
    - 0.34
    - 0.22
    storey: 1
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 9.9
    - 7.6
    yaw: 180.0
    color:
    - 0.73
    - 0.8
    - 0.93
    storey: 1
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 10.7
    - 7.5
    yaw: 0.0
    color:
    - 0.91
    - 0.85
    - 0.71
    storey: 1
  - category: tv
    shape: box
    size:
    - 1.0
    - 0.3
    - 1.0
    at:
    - 8.75
    - 5.15
    yaw: 0.0
    color:
    - 0.05
    - 0.1
    - 0.08
    storey: 1
agent:
  start:
    at:
    - 9.5
    - 6.05
    yaw: -120.0
task:
  kind: objectnav
  target: plant
limits:
  max_steps: 500
config:
  map:
    climb_steps: true
