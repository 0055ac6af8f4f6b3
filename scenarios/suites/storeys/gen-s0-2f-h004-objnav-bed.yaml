name: gen-s0-2f-h004-objnav-bed
description: 'Generated two-storey house 4 (3 rooms on floor 0, 5 on floor 1; a straight stair of 16 steps of 0.175 m in the hallway). Crosses floors: from floor 0 (ground floor) to floor 1 (upper floor). Find the bed (0 instances of ''bed'' on floor 0, 1 on floor 1); start on floor 0 (ground floor) in the hallway, target on floor 1 (upper floor), up the stairs, geodesic 25.98 m; look-alikes present: sofa.'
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
    - 7.55
    - 0.6
    yaw: 180.0
    width: 0.9
    steps: 16
    tread: 0.25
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
    - 4.8
    - 7.2
  - name: kitchen
    type: kitchen
    min:
    - 4.8
    - 2.7
    max:
    - 8.8
    - 7.2
  - name: bedroom
    type: bedroom
    min:
    - 0.0
    - 0.0
    max:
    - 2.6
    - 4.2
    storey: 1
  - name: landing
    type: hallway
    min:
    - 2.6
    - 0.0
    max:
    - 8.8
    - 4.6
    storey: 1
  - name: office
    type: office
    min:
    - 0.0
    - 4.2
    max:
    - 2.6
    - 7.2
    storey: 1
  - name: bathroom
    type: bathroom
    min:
    - 2.6
    - 4.6
    max:
    - 5.2
    - 7.2
    storey: 1
  - name: bedroom 2
    type: bedroom
    min:
    - 5.2
    - 4.6
    max:
    - 8.8
    - 7.2
    storey: 1
  doors:
  - between:
    - hallway
    - kitchen
    at:
    - 7.0
    - 2.7
    width: 0.9
  - between:
    - living room
    - kitchen
    at:
    - 4.8
    - 4.15
    width: 0.9
  - between:
    - bedroom
    - office
    at:
    - 1.35
    - 4.2
    width: 0.9
  - between:
    - office
    - bathroom
    at:
    - 2.6
    - 5.95
    width: 0.9
  - between:
    - bathroom
    - bedroom 2
    at:
    - 5.2
    - 5.65
    width: 0.9
  - between:
    - landing
    - bedroom 2
    at:
    - 7.15
    - 4.6
    width: 0.9
  objects:
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 2.4
    yaw: 0.0
    color:
    - 0.19
    - 0.58
    - 0.17
  - category: shelf
    shape: box
    size:
    - 0.9
    - 0.3
    - 1.8
    at:
    - 2.4
    - 0.25
    yaw: 0.0
    color:
    - 0.56
    - 0.34
    - 0.23
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 0.55
    - 4.2
    yaw: 90.0
    color:
    - 0.34
    - 0.41
    - 0.58
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 2.2
    - 2.95
    yaw: 0.0
    color:
    - 0.08
    - 0.11
    - 0.11
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 2.9
    - 4.95
    yaw: 0.0
    color:
    - 0.59
    - 0.3
    - 0.23
  - category: table
    mesh: table/table.urdf
    at:
    - 1.6
    - 6.1
    yaw: 90.0
    scale: 0.6
    color:
    - 0.51
    - 0.36
    - 0.21
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 4.5
    - 6.9
    yaw: 0.0
    color:
    - 0.14
    - 0.52
    - 0.19
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 6.95
    - 6.8
    yaw: 180.0
    color:
    - 0.74
    - 0.74
    - 0.71
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 8.35
    - 5.6
    yaw: -90.0
    color:
    - 0.91
    - 0.92
    - 0.94
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 8.45
    - 3.3
    yaw: -90.0
    color:
    - 0.8
    - 0.87
    - 0.86
  - category: table
    mesh: table/table.urdf
    at:
    - 6.9
    - 4.7
    yaw: 0.0
    scale: 0.8
    color:
    - 0.5
    - 0.4
    - 0.26
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 6.65
    - 6.0
    yaw: 0.0
    color:
    - 0.47
    - 0.27
    - 0.17
  - category: plant
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 8.55
    - 6.95
    yaw: 0.0
    color:
    - 0.19
    - 0.58
    - 0.18
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.65
    - 1.1
    yaw: 0.0
    color:
    - 0.71
    - 0.72
    - 0.83
    storey: 1
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 0.2
    - 0.2
    yaw: 0.0
    color:
    - 0.96
    - 0.9
    - 0.69
    storey: 1
  - category: tv
    shape: box
    size:
    - 1.0
    - 0.3
    - 1.0
    at:
    - 0.25
    - 2.65
    yaw: 90.0
    color:
    - 0.11
    - 0.05
    - 0.08
    storey: 1
  - category: shelf
    shape: box
    size:
    - 0.9
    - 0.3
    - 1.8
    at:
    - 5.05
    - 4.35
    yaw: 180.0
    color:
    - 0.5
    - 0.32
    - 0.21
    storey: 1
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 2.85
    - 4.35
    yaw: 0.0
    color:
    - 0.86
    - 0.84
    - 0.55
    storey: 1
  - category: desk
    shape: box
    size:
    - 1.4
    - 0.7
    - 0.75
    at:
    - 0.45
    - 6.3
    yaw: 90.0
    color:
    - 0.54
    - 0.31
    - 0.19
    storey: 1
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 4.2
    - 6.8
    yaw: 180.0
    color:
    - 0.97
    - 0.93
    - 0.95
    storey: 1
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 7.85
    - 6.8
    yaw: 180.0
    color:
    - 0.53
    - 0.36
    - 0.23
    storey: 1
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 5.4
    - 7.0
    yaw: 0.0
    color:
    - 0.91
    - 0.91
    - 0.71
    storey: 1
  - category: tv
    shape: box
    size:
    - 1.0
    - 0.3
    - 1.0
    at:
    - 8.55
    - 5.6
    yaw: -90.0
    color:
    - 0.11
    - 0.11
    - 0.1
    storey: 1
agent:
  start:
    at:
    - 4.4
    - 2.4
    yaw: -150.0
task:
  kind: objectnav
  target: bed
limits:
  max_steps: 500
config:
  map:
    climb_steps: true
