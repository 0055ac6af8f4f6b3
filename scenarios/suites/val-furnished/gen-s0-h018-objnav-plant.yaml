name: gen-s0-h018-objnav-plant
description: 'Generated house 18 (3 rooms). Find the plant (1 instance of ''plant''); start in the kitchen, geodesic 6.57 m; look-alikes present: lamp.'
world:
  wall:
    height: 2.5
    thickness: 0.1
    color:
    - 0.85
    - 0.85
    - 0.8
  rooms:
  - name: living room
    type: living_room
    min:
    - 0.0
    - 0.0
    max:
    - 3.2
    - 6.0
  - name: bedroom
    type: bedroom
    min:
    - 3.2
    - 0.0
    max:
    - 6.5
    - 3.3
  - name: kitchen
    type: kitchen
    min:
    - 3.2
    - 3.3
    max:
    - 6.5
    - 6.0
  doors:
  - between:
    - bedroom
    - kitchen
    at:
    - 4.95
    - 3.3
    width: 0.9
  - between:
    - living room
    - kitchen
    at:
    - 3.2
    - 4.5
    width: 0.9
  objects:
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 2.1
    - 0.55
    yaw: 0.0
    color:
    - 0.32
    - 0.4
    - 0.52
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 2.3
    - 5.75
    yaw: 180.0
    color:
    - 0.07
    - 0.08
    - 0.14
  - category: table
    shape: box
    size:
    - 0.9
    - 0.6
    - 0.38
    at:
    - 1.2
    - 3.3
    yaw: 90.0
    color:
    - 0.51
    - 0.36
    - 0.26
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
    - 0.16
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 0.25
    - 5.75
    yaw: 0.0
    color:
    - 0.91
    - 0.86
    - 0.57
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 0.25
    - 3.0
    yaw: 90.0
    color:
    - 0.52
    - 0.39
    - 0.18
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 5.35
    - 1.1
    yaw: 0.0
    color:
    - 0.77
    - 0.68
    - 0.87
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 3.6
    - 1.85
    yaw: 90.0
    color:
    - 0.55
    - 0.31
    - 0.25
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 6.3
    - 3.1
    yaw: 0.0
    color:
    - 0.92
    - 0.91
    - 0.75
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 5.35
    - 5.6
    yaw: 180.0
    color:
    - 0.7
    - 0.69
    - 0.66
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 6.05
    - 4.55
    yaw: -90.0
    color:
    - 0.87
    - 0.93
    - 0.94
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 5.1
    - 4.75
    yaw: 90.0
    color:
    - 0.48
    - 0.26
    - 0.16
  furniture: library
agent:
  start:
    at:
    - 5.5
    - 4.25
    yaw: 0.0
task:
  kind: objectnav
  target: plant
limits:
  max_steps: 500
perception:
  detector: nanodet
