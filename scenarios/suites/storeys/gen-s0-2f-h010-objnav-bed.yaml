name: gen-s0-2f-h010-objnav-bed
description: 'Generated two-storey house 10 (4 rooms on floor 0, 4 on floor 1; a L-shaped stair of 16 steps of 0.175 m in the hallway). Crosses floors: from floor 0 (ground floor) to floor 1 (upper floor). Find the bed (0 instances of ''bed'' on floor 0, 2 on floor 1); start on floor 0 (ground floor) in the hallway, target on floor 1 (upper floor), up the stairs, geodesic 19.10 m; look-alikes present: sofa.'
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
    - 6.28
    - 0.65
    yaw: 0.0
    width: 1.0
    steps: 16
    tread: 0.27
    landing_after: 11
    turn: left
  rooms:
  - name: hallway
    type: hallway
    min:
    - 0.0
    - 0.0
    max:
    - 10.4
    - 2.8
  - name: living room
    type: living_room
    min:
    - 0.0
    - 2.8
    max:
    - 4.1
    - 6.4
  - name: kitchen
    type: kitchen
    min:
    - 4.1
    - 2.8
    max:
    - 7.4
    - 6.4
  - name: office
    type: office
    min:
    - 7.4
    - 2.8
    max:
    - 10.4
    - 6.4
  - name: bedroom
    type: bedroom
    min:
    - 0.0
    - 0.0
    max:
    - 5.9
    - 3.5
    storey: 1
  - name: landing
    type: hallway
    min:
    - 5.9
    - 0.0
    max:
    - 10.4
    - 3.4
    storey: 1
  - name: bathroom
    type: bathroom
    min:
    - 5.9
    - 3.4
    max:
    - 10.4
    - 6.4
    storey: 1
  - name: bedroom 2
    type: bedroom
    min:
    - 0.0
    - 3.5
    max:
    - 5.9
    - 6.4
    storey: 1
  doors:
  - between:
    - kitchen
    - office
    at:
    - 7.4
    - 5.2
    width: 0.9
  - between:
    - hallway
    - living room
    at:
    - 1.85
    - 2.8
    width: 0.9
  - between:
    - living room
    - kitchen
    at:
    - 4.1
    - 4.75
    width: 0.9
  - between:
    - hallway
    - kitchen
    at:
    - 6.25
    - 2.8
    width: 0.9
  - between:
    - landing
    - bathroom
    at:
    - 8.3
    - 3.4
    width: 0.9
  - between:
    - bathroom
    - bedroom 2
    at:
    - 5.9
    - 4.65
    width: 0.9
  - between:
    - bedroom
    - bedroom 2
    at:
    - 3.15
    - 3.5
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
    - 0.14
    - 0.59
    - 0.17
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 0.25
    - 2.55
    yaw: 0.0
    color:
    - 0.95
    - 0.81
    - 0.65
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 0.55
    - 4.5
    yaw: 90.0
    color:
    - 0.31
    - 0.36
    - 0.56
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 2.95
    - 6.15
    yaw: 180.0
    color:
    - 0.07
    - 0.08
    - 0.14
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 2.0
    - 5.15
    yaw: 90.0
    color:
    - 0.55
    - 0.21
    - 0.25
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 3.8
    - 3.1
    yaw: 0.0
    color:
    - 0.15
    - 0.58
    - 0.23
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 0.25
    - 6.15
    yaw: 0.0
    color:
    - 0.88
    - 0.82
    - 0.59
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 5.8
    - 5.95
    yaw: 180.0
    color:
    - 0.89
    - 0.94
    - 0.88
  - category: stool
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 6.0
    - 4.15
    yaw: 0.0
    color:
    - 0.31
    - 0.35
    - 0.31
  - category: desk
    shape: box
    size:
    - 1.4
    - 0.7
    - 0.75
    at:
    - 9.95
    - 4.3
    yaw: -90.0
    color:
    - 0.59
    - 0.41
    - 0.18
  - category: chair
    shape: box
    size:
    - 0.5
    - 0.5
    - 1.0
    at:
    - 8.95
    - 5.35
    yaw: 90.0
    color:
    - 0.14
    - 0.14
    - 0.17
  - category: cabinet
    shape: box
    size:
    - 0.8
    - 0.5
    - 1.2
    at:
    - 7.95
    - 3.15
    yaw: 0.0
    color:
    - 0.52
    - 0.52
    - 0.53
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 10.1
    - 6.1
    yaw: 0.0
    color:
    - 0.14
    - 0.51
    - 0.21
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.1
    - 0.95
    yaw: 90.0
    color:
    - 0.74
    - 0.69
    - 0.89
    storey: 1
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 5.5
    - 2.8
    yaw: -90.0
    color:
    - 0.58
    - 0.41
    - 0.25
    storey: 1
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 0.1
    - 2.85
    yaw: 90.0
    color:
    - 0.71
    - 0.84
    - 0.89
    storey: 1
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 3.05
    - 1.5
    yaw: 0.0
    color:
    - 0.29
    - 0.5
    - 0.62
    storey: 1
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 9.9
    - 6.0
    yaw: 180.0
    color:
    - 0.92
    - 0.94
    - 0.85
    storey: 1
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 10.1
    - 4.4
    yaw: -90.0
    color:
    - 0.83
    - 0.89
    - 0.87
    storey: 1
  - category: bathtub
    shape: box
    size:
    - 1.7
    - 0.75
    - 0.55
    at:
    - 8.0
    - 5.95
    yaw: 180.0
    color:
    - 0.98
    - 0.94
    - 1.0
    storey: 1
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.1
    - 4.75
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
    - 3.55
    - 6.0
    yaw: 180.0
    color:
    - 0.58
    - 0.38
    - 0.24
    storey: 1
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 0.2
    - 6.2
    yaw: 0.0
    color:
    - 0.98
    - 0.92
    - 0.71
    storey: 1
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 2.75
    - 4.95
    yaw: 90.0
    color:
    - 0.32
    - 0.48
    - 0.57
    storey: 1
  - category: tv
    shape: box
    size:
    - 1.0
    - 0.3
    - 1.0
    at:
    - 1.75
    - 6.15
    yaw: 180.0
    color:
    - 0.1
    - 0.1
    - 0.1
    storey: 1
agent:
  start:
    at:
    - 3.2
    - 1.0
    yaw: 90.0
task:
  kind: objectnav
  target: bed
limits:
  max_steps: 500
config:
  map:
    climb_steps: true
