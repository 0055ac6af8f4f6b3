name: gen-s0-2f-h005-objnav-toilet
description: 'Generated two-storey house 5 (4 rooms on floor 0, 4 on floor 1; a straight stair of 16 steps of 0.175 m in the hallway). Same floor: floor 1 (upper floor). Find the toilet (0 instances of ''toilet'' on floor 0, 1 on floor 1); start on floor 1 (upper floor) in the landing, target on floor 1 (upper floor), geodesic 6.47 m; look-alikes present: sink.'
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
    - 6.6
    - 6.25
    yaw: 180.0
    width: 1.0
    steps: 16
    tread: 0.3
  rooms:
  - name: hallway
    type: hallway
    min:
    - 0.0
    - 4.3
    max:
    - 10.8
    - 6.9
  - name: living room
    type: living_room
    min:
    - 0.0
    - 0.0
    max:
    - 4.1
    - 4.3
  - name: office
    type: office
    min:
    - 4.1
    - 0.0
    max:
    - 7.1
    - 4.3
  - name: kitchen
    type: kitchen
    min:
    - 7.1
    - 0.0
    max:
    - 10.8
    - 4.3
  - name: bedroom
    type: bedroom
    min:
    - 0.0
    - 0.0
    max:
    - 6.8
    - 2.7
    storey: 1
  - name: bathroom
    type: bathroom
    min:
    - 6.8
    - 0.0
    max:
    - 10.8
    - 2.6
    storey: 1
  - name: bedroom 2
    type: bedroom
    min:
    - 6.8
    - 2.6
    max:
    - 10.8
    - 6.9
    storey: 1
  - name: landing
    type: hallway
    min:
    - 0.0
    - 2.7
    max:
    - 6.8
    - 6.9
    storey: 1
  doors:
  - between:
    - office
    - kitchen
    at:
    - 7.1
    - 2.85
    width: 0.9
  - between:
    - hallway
    - office
    at:
    - 5.85
    - 4.3
    width: 0.9
  - between:
    - living room
    - office
    at:
    - 4.1
    - 2.65
    width: 0.9
  - between:
    - hallway
    - kitchen
    at:
    - 9.5
    - 4.3
    width: 0.9
  - between:
    - bedroom 2
    - landing
    at:
    - 6.8
    - 4.1
    width: 0.9
  - between:
    - bedroom
    - bathroom
    at:
    - 6.8
    - 1.5
    width: 0.9
  - between:
    - bedroom
    - landing
    at:
    - 4.75
    - 2.7
    width: 0.9
  objects:
  - category: shelf
    shape: box
    size:
    - 0.9
    - 0.3
    - 1.8
    at:
    - 0.25
    - 4.85
    yaw: 90.0
    color:
    - 0.59
    - 0.35
    - 0.23
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 10.55
    - 6.65
    yaw: 0.0
    color:
    - 0.87
    - 0.89
    - 0.61
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 0.55
    - 2.85
    yaw: 90.0
    color:
    - 0.33
    - 0.37
    - 0.52
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 1.45
    - 0.25
    yaw: 0.0
    color:
    - 0.08
    - 0.12
    - 0.14
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 2.65
    - 1.6
    yaw: 0.0
    color:
    - 0.56
    - 0.22
    - 0.18
  - category: table
    mesh: table/table.urdf
    at:
    - 1.7
    - 3.25
    yaw: 90.0
    scale: 0.6
    color:
    - 0.55
    - 0.39
    - 0.25
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 3.8
    - 4.0
    yaw: 0.0
    color:
    - 0.15
    - 0.6
    - 0.23
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 0.25
    - 0.25
    yaw: 0.0
    color:
    - 0.85
    - 0.81
    - 0.56
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 2.85
    - 0.25
    yaw: 0.0
    color:
    - 0.54
    - 0.36
    - 0.23
  - category: desk
    shape: box
    size:
    - 1.4
    - 0.7
    - 0.75
    at:
    - 5.4
    - 0.45
    yaw: 0.0
    color:
    - 0.57
    - 0.4
    - 0.16
  - category: chair
    shape: box
    size:
    - 0.5
    - 0.5
    - 1.0
    at:
    - 6.1
    - 1.65
    yaw: 0.0
    color:
    - 0.2
    - 0.18
    - 0.23
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.9
    at:
    - 6.85
    - 0.9
    yaw: -90.0
    color:
    - 0.55
    - 0.35
    - 0.22
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 8.55
    - 0.4
    yaw: 0.0
    color:
    - 0.76
    - 0.72
    - 0.64
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 10.35
    - 2.85
    yaw: -90.0
    color:
    - 0.94
    - 0.89
    - 0.94
  - category: table
    mesh: table/table.urdf
    at:
    - 9.05
    - 2.4
    yaw: 0.0
    scale: 0.8
    color:
    - 0.53
    - 0.35
    - 0.23
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 8.8
    - 1.4
    yaw: 90.0
    color:
    - 0.54
    - 0.34
    - 0.2
  - category: stool
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 9.95
    - 1.4
    yaw: 0.0
    color:
    - 0.25
    - 0.31
    - 0.32
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.1
    - 0.85
    yaw: 90.0
    color:
    - 0.75
    - 0.74
    - 0.82
    storey: 1
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 1.9
    - 2.3
    yaw: 180.0
    color:
    - 0.55
    - 0.38
    - 0.23
    storey: 1
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 0.55
    - 2.6
    yaw: 180.0
    color:
    - 0.75
    - 0.89
    - 0.92
    storey: 1
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 9.65
    - 0.4
    yaw: 0.0
    color:
    - 0.97
    - 0.93
    - 0.9
    storey: 1
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 8.45
    - 0.3
    yaw: 0.0
    color:
    - 0.86
    - 0.91
    - 0.89
    storey: 1
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 10.7
    - 1.15
    yaw: -90.0
    color:
    - 0.78
    - 0.84
    - 0.9
    storey: 1
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 9.9
    - 5.8
    yaw: 180.0
    color:
    - 0.78
    - 0.66
    - 0.9
    storey: 1
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 8.2
    - 3.0
    yaw: 0.0
    color:
    - 0.55
    - 0.38
    - 0.21
    storey: 1
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 8.5
    - 5.6
    yaw: 90.0
    color:
    - 0.3
    - 0.55
    - 0.56
    storey: 1
  - category: tv
    shape: box
    size:
    - 1.0
    - 0.3
    - 1.0
    at:
    - 8.25
    - 6.65
    yaw: 180.0
    color:
    - 0.12
    - 0.05
    - 0.1
    storey: 1
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 6.6
    yaw: 0.0
    color:
    - 0.13
    - 0.52
    - 0.24
    storey: 1
agent:
  start:
    at:
    - 5.15
    - 4.4
    yaw: -90.0
    z: 2.8
task:
  kind: objectnav
  target: toilet
limits:
  max_steps: 500
config:
  map:
    climb_steps: true
