name: gen-s0-h001-objnav-chair
description: 'Generated house 1 (2 rooms). Find the chair (1 instance of ''chair''); start in the living room, geodesic 4.67 m; look-alikes present: stool, sofa.'
world:
  wall:
    height: 2.5
    thickness: 0.1
    color:
    - 0.85
    - 0.85
    - 0.8
  rooms:
  - name: kitchen
    type: kitchen
    min:
    - 0.0
    - 0.0
    max:
    - 3.2
    - 4.9
  - name: living room
    type: living_room
    min:
    - 3.2
    - 0.0
    max:
    - 6.5
    - 4.9
  doors:
  - between:
    - kitchen
    - living room
    at:
    - 3.2
    - 3.35
    width: 0.9
  objects:
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 1.25
    - 4.5
    yaw: 180.0
    color:
    - 0.75
    - 0.74
    - 0.7
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 2.3
    - 0.45
    yaw: 0.0
    color:
    - 0.89
    - 0.87
    - 0.85
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 0.6
    - 0.35
    yaw: 0.0
    color:
    - 0.8
    - 0.84
    - 0.81
  - category: table
    shape: box
    size:
    - 1.2
    - 0.8
    - 0.5
    at:
    - 1.45
    - 2.15
    yaw: 90.0
    color:
    - 0.51
    - 0.39
    - 0.26
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 1.15
    - 3.45
    yaw: 90.0
    color:
    - 0.5
    - 0.32
    - 0.17
  - category: stool
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 2.3
    - 1.9
    yaw: 90.0
    color:
    - 0.35
    - 0.29
    - 0.31
  - category: cabinet
    shape: box
    size:
    - 1.0
    - 0.45
    - 1.9
    at:
    - 0.3
    - 1.85
    yaw: 90.0
    color:
    - 0.58
    - 0.47
    - 0.42
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 4.9
    - 0.55
    yaw: 0.0
    color:
    - 0.36
    - 0.45
    - 0.5
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 4.65
    - 4.65
    yaw: 180.0
    color:
    - 0.04
    - 0.09
    - 0.09
  - category: table
    shape: box
    size:
    - 0.9
    - 0.6
    - 0.38
    at:
    - 5.05
    - 1.8
    yaw: 0.0
    color:
    - 0.55
    - 0.36
    - 0.21
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 3.45
    - 4.65
    yaw: 0.0
    color:
    - 0.86
    - 0.81
    - 0.55
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 6.25
    - 1.9
    yaw: -90.0
    color:
    - 0.53
    - 0.34
    - 0.23
  furniture: library
agent:
  start:
    at:
    - 5.7
    - 1.65
    yaw: 0.0
task:
  kind: objectnav
  target: chair
limits:
  max_steps: 500
perception:
  detector: nanodet
