name: gen-s0-2f-h011-ovon-easy-chair
description: 'Generated two-storey house 11 (3 rooms on floor 0, 3 on floor 1; a L-shaped stair of 16 steps of 0.175 m in the hallway). Crosses floors: from floor 1 (upper floor) to floor 0 (ground floor). Find the easy chair (1 instance of ''armchair'' on floor 0, 0 on floor 1); start on floor 1 (upper floor) in the bedroom, target on floor 0 (ground floor), down the stairs, geodesic 22.25 m; look-alikes present: chair, sofa.'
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
    - 3.9
    - 0.65
    yaw: 180.0
    width: 1.0
    steps: 16
    tread: 0.25
    landing_after: 11
    turn: right
  rooms:
  - name: hallway
    type: hallway
    min:
    - 0.0
    - 0.0
    max:
    - 9.6
    - 2.7
  - name: kitchen
    type: kitchen
    min:
    - 0.0
    - 2.7
    max:
    - 4.2
    - 8.2
  - name: living room
    type: living_room
    min:
    - 4.2
    - 2.7
    max:
    - 9.6
    - 8.2
  - name: landing
    type: hallway
    min:
    - 0.0
    - 0.0
    max:
    - 5.0
    - 3.9
    storey: 1
  - name: bedroom
    type: bedroom
    min:
    - 5.0
    - 0.0
    max:
    - 9.6
    - 8.2
    storey: 1
  - name: bathroom
    type: bathroom
    min:
    - 0.0
    - 3.9
    max:
    - 5.0
    - 8.2
    storey: 1
  doors:
  - between:
    - hallway
    - living room
    at:
    - 5.3
    - 2.7
    width: 0.9
  - between:
    - hallway
    - kitchen
    at:
    - 2.6
    - 2.7
    width: 0.9
  - between:
    - landing
    - bedroom
    at:
    - 5.0
    - 2.3
    width: 0.9
  - between:
    - bedroom
    - bathroom
    at:
    - 5.0
    - 5.9
    width: 0.9
  objects:
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 9.3
    - 2.4
    yaw: 0.0
    color:
    - 0.2
    - 0.52
    - 0.24
  - category: shelf
    shape: box
    size:
    - 0.9
    - 0.3
    - 1.8
    at:
    - 9.35
    - 1.15
    yaw: -90.0
    color:
    - 0.52
    - 0.4
    - 0.2
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 3.8
    - 4.65
    yaw: -90.0
    color:
    - 0.77
    - 0.74
    - 0.64
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 3.75
    - 7.25
    yaw: -90.0
    color:
    - 0.91
    - 0.88
    - 0.86
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 1.1
    - 7.85
    yaw: 180.0
    color:
    - 0.81
    - 0.83
    - 0.8
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 2.5
    - 6.15
    yaw: 0.0
    color:
    - 0.48
    - 0.26
    - 0.13
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 5.5
    - 7.65
    yaw: 180.0
    color:
    - 0.33
    - 0.42
    - 0.55
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 9.35
    - 6.45
    yaw: -90.0
    color:
    - 0.09
    - 0.09
    - 0.08
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 8.55
    - 4.4
    yaw: 90.0
    color:
    - 0.63
    - 0.29
    - 0.16
  - category: table
    mesh: table/table.urdf
    at:
    - 6.8
    - 6.05
    yaw: 90.0
    scale: 0.6
    color:
    - 0.53
    - 0.41
    - 0.25
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 4.7
    - 0.3
    yaw: 0.0
    color:
    - 0.19
    - 0.51
    - 0.19
    storey: 1
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 4.75
    - 3.65
    yaw: 0.0
    color:
    - 0.95
    - 0.86
    - 0.6
    storey: 1
  - category: stool
    shape: cylinder
    radius: 0.18
    height: 0.5
    at:
    - 0.25
    - 3.65
    yaw: 0.0
    color:
    - 0.45
    - 0.28
    - 0.18
    storey: 1
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 7.8
    - 1.1
    yaw: 0.0
    color:
    - 0.74
    - 0.7
    - 0.88
    storey: 1
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 6.45
    - 7.8
    yaw: 180.0
    color:
    - 0.56
    - 0.35
    - 0.2
    storey: 1
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 5.2
    - 8.0
    yaw: 0.0
    color:
    - 0.99
    - 0.9
    - 0.68
    storey: 1
  - category: tv
    shape: box
    size:
    - 1.0
    - 0.3
    - 1.0
    at:
    - 8.5
    - 7.95
    yaw: 180.0
    color:
    - 0.1
    - 0.07
    - 0.07
    storey: 1
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 2.95
    - 4.3
    yaw: 0.0
    color:
    - 0.9
    - 0.95
    - 0.87
    storey: 1
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 0.3
    - 7.2
    yaw: 90.0
    color:
    - 0.85
    - 0.87
    - 0.9
    storey: 1
  - category: bathtub
    shape: box
    size:
    - 1.7
    - 0.75
    - 0.55
    at:
    - 2.95
    - 7.75
    yaw: 180.0
    color:
    - 0.99
    - 1.0
    - 0.99
    storey: 1
agent:
  start:
    at:
    - 7.95
    - 6.95
    yaw: 150.0
    z: 2.8
task:
  kind: objectnav
  target: easy chair
  aliases:
  - armchair
limits:
  max_steps: 500
config:
  map:
    climb_steps: true
