name: gen-s0-2f-h007-objnav-plant
description: 'Generated two-storey house 7 (3 rooms on floor 0, 3 on floor 1; a straight stair of 18 steps of 0.156 m in the hallway). Same floor: floor 0 (ground floor). Find the plant (2 instances of ''plant'' on floor 0, 2 on floor 1); start on floor 0 (ground floor) in the kitchen, target on floor 0 (ground floor), geodesic 6.35 m; look-alikes present: lamp.'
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
    - 1.1
    - 7.4
    yaw: 0.0
    width: 0.9
    steps: 18
    tread: 0.25
  rooms:
  - name: hallway
    type: hallway
    min:
    - 0.0
    - 5.4
    max:
    - 8.2
    - 8.0
  - name: kitchen
    type: kitchen
    min:
    - 0.0
    - 0.0
    max:
    - 3.7
    - 5.4
  - name: living room
    type: living_room
    min:
    - 3.7
    - 0.0
    max:
    - 8.2
    - 5.4
  - name: bathroom
    type: bathroom
    min:
    - 0.0
    - 0.0
    max:
    - 3.5
    - 3.3
    storey: 1
  - name: bedroom
    type: bedroom
    min:
    - 3.5
    - 0.0
    max:
    - 8.2
    - 3.3
    storey: 1
  - name: landing
    type: hallway
    min:
    - 0.0
    - 3.3
    max:
    - 8.2
    - 8.0
    storey: 1
  doors:
  - between:
    - hallway
    - living room
    at:
    - 6.75
    - 5.4
    width: 0.9
  - between:
    - kitchen
    - living room
    at:
    - 3.7
    - 1.7
    width: 0.9
  - between:
    - bathroom
    - bedroom
    at:
    - 3.5
    - 1.3
    width: 0.9
  - between:
    - bedroom
    - landing
    at:
    - 5.8
    - 3.3
    width: 0.9
  objects:
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 7.9
    - 7.7
    yaw: 0.0
    color:
    - 0.17
    - 0.54
    - 0.22
  - category: shelf
    shape: box
    size:
    - 0.9
    - 0.3
    - 1.8
    at:
    - 3.9
    - 5.65
    yaw: 0.0
    color:
    - 0.58
    - 0.36
    - 0.24
  - category: stool
    shape: cylinder
    radius: 0.18
    height: 0.5
    at:
    - 0.25
    - 5.65
    yaw: 0.0
    color:
    - 0.43
    - 0.29
    - 0.24
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 1.45
    - 0.4
    yaw: 0.0
    color:
    - 0.78
    - 0.76
    - 0.72
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 0.45
    - 4.0
    yaw: 90.0
    color:
    - 0.87
    - 0.88
    - 0.87
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 2.8
    - 5.05
    yaw: 180.0
    color:
    - 0.84
    - 0.81
    - 0.87
  - category: table
    mesh: table/table.urdf
    at:
    - 1.35
    - 2.5
    yaw: 90.0
    scale: 0.8
    color:
    - 0.51
    - 0.36
    - 0.21
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 1.7
    - 4.25
    yaw: 0.0
    color:
    - 0.49
    - 0.33
    - 0.15
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 7.65
    - 3.05
    yaw: -90.0
    color:
    - 0.32
    - 0.42
    - 0.55
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 5.25
    - 0.25
    yaw: 0.0
    color:
    - 0.05
    - 0.06
    - 0.15
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 5.6
    - 1.6
    yaw: 0.0
    color:
    - 0.56
    - 0.23
    - 0.15
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 7.9
    - 0.3
    yaw: 0.0
    color:
    - 0.16
    - 0.57
    - 0.25
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 3.95
    - 3.3
    yaw: 90.0
    color:
    - 0.54
    - 0.37
    - 0.25
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 0.4
    - 0.9
    yaw: 90.0
    color:
    - 0.91
    - 0.87
    - 0.87
    storey: 1
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 0.55
    - 3.0
    yaw: 180.0
    color:
    - 0.8
    - 0.86
    - 0.93
    storey: 1
  - category: bathtub
    shape: box
    size:
    - 1.7
    - 0.75
    - 0.55
    at:
    - 2.05
    - 2.85
    yaw: 180.0
    color:
    - 0.94
    - 0.96
    - 0.95
    storey: 1
  - category: plant
    shape: cylinder
    radius: 0.15
    height: 0.6
    at:
    - 0.25
    - 0.25
    yaw: 0.0
    color:
    - 0.16
    - 0.53
    - 0.24
    storey: 1
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 5.8
    - 1.1
    yaw: 0.0
    color:
    - 0.75
    - 0.74
    - 0.87
    storey: 1
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 7.8
    - 1.0
    yaw: -90.0
    color:
    - 0.52
    - 0.32
    - 0.18
    storey: 1
  - category: tv
    shape: box
    size:
    - 1.0
    - 0.3
    - 1.0
    at:
    - 7.95
    - 2.6
    yaw: -90.0
    color:
    - 0.07
    - 0.11
    - 0.13
    storey: 1
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 7.7
    yaw: 0.0
    color:
    - 0.11
    - 0.54
    - 0.23
    storey: 1
  - category: shelf
    shape: box
    size:
    - 0.9
    - 0.3
    - 1.8
    at:
    - 7.95
    - 6.35
    yaw: -90.0
    color:
    - 0.51
    - 0.39
    - 0.19
    storey: 1
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 7.95
    - 7.75
    yaw: 0.0
    color:
    - 0.91
    - 0.85
    - 0.63
    storey: 1
agent:
  start:
    at:
    - 1.1
    - 1.4
    yaw: -30.0
task:
  kind: objectnav
  target: plant
limits:
  max_steps: 500
config:
  map:
    climb_steps: true
