name: gen-s0-2f-h001-objnav-tv
description: 'Generated two-storey house 1 (3 rooms on floor 0, 3 on floor 1; a L-shaped stair of 17 steps of 0.165 m in the hallway). Same floor: floor 0 (ground floor). Find the tv (1 instance of ''tv'' on floor 0, 0 on floor 1); start on floor 0 (ground floor) in the kitchen, target on floor 0 (ground floor), geodesic 6.55 m; look-alikes present: mirror.'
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
    - 4.65
    - 6.3
    yaw: 180.0
    width: 0.9
    steps: 17
    tread: 0.3
    landing_after: 12
    turn: left
  rooms:
  - name: hallway
    type: hallway
    min:
    - 0.0
    - 4.2
    max:
    - 9.8
    - 6.9
  - name: living room
    type: living_room
    min:
    - 0.0
    - 0.0
    max:
    - 5.8
    - 4.2
  - name: kitchen
    type: kitchen
    min:
    - 5.8
    - 0.0
    max:
    - 9.8
    - 4.2
  - name: bathroom
    type: bathroom
    min:
    - 0.0
    - 0.0
    max:
    - 4.9
    - 3.4
    storey: 1
  - name: bedroom
    type: bedroom
    min:
    - 4.9
    - 0.0
    max:
    - 9.8
    - 6.9
    storey: 1
  - name: landing
    type: hallway
    min:
    - 0.0
    - 3.4
    max:
    - 4.9
    - 6.9
    storey: 1
  doors:
  - between:
    - hallway
    - living room
    at:
    - 4.55
    - 4.2
    width: 0.9
  - between:
    - living room
    - kitchen
    at:
    - 5.8
    - 1.4
    width: 0.9
  - between:
    - bathroom
    - bedroom
    at:
    - 4.9
    - 2.0
    width: 0.9
  - between:
    - bedroom
    - landing
    at:
    - 4.9
    - 4.55
    width: 0.9
  objects:
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 9.55
    - 4.45
    yaw: 0.0
    color:
    - 0.86
    - 0.87
    - 0.58
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 0.55
    - 2.35
    yaw: 90.0
    color:
    - 0.38
    - 0.37
    - 0.55
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 2.1
    - 3.95
    yaw: 180.0
    color:
    - 0.11
    - 0.08
    - 0.07
  - category: table
    mesh: table/table.urdf
    at:
    - 3.85
    - 1.1
    yaw: 0.0
    scale: 0.6
    color:
    - 0.56
    - 0.35
    - 0.18
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 0.3
    yaw: 0.0
    color:
    - 0.19
    - 0.52
    - 0.2
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 2.6
    - 0.25
    yaw: 0.0
    color:
    - 0.58
    - 0.33
    - 0.23
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 9.4
    - 1.95
    yaw: -90.0
    color:
    - 0.75
    - 0.68
    - 0.67
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 8.5
    - 3.75
    yaw: 180.0
    color:
    - 0.91
    - 0.9
    - 0.86
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 6.9
    - 0.35
    yaw: 0.0
    color:
    - 0.81
    - 0.77
    - 0.84
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 7.55
    - 2.25
    yaw: 90.0
    color:
    - 0.46
    - 0.33
    - 0.17
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 0.4
    - 0.7
    yaw: 90.0
    color:
    - 0.93
    - 0.94
    - 0.94
    storey: 1
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 0.3
    - 2.45
    yaw: 90.0
    color:
    - 0.9
    - 0.88
    - 0.86
    storey: 1
  - category: bathtub
    shape: box
    size:
    - 1.7
    - 0.75
    - 0.55
    at:
    - 3.05
    - 2.95
    yaw: 180.0
    color:
    - 0.98
    - 0.93
    - 0.98
    storey: 1
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 8.35
    - 5.8
    yaw: 180.0
    color:
    - 0.77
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
    - 9.4
    - 1.35
    yaw: -90.0
    color:
    - 0.53
    - 0.36
    - 0.22
    storey: 1
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 5.45
    - 6.8
    yaw: 180.0
    color:
    - 0.7
    - 0.8
    - 0.89
    storey: 1
agent:
  start:
    at:
    - 7.35
    - 3.8
    yaw: 0.0
task:
  kind: objectnav
  target: tv
limits:
  max_steps: 500
config:
  map:
    climb_steps: true
