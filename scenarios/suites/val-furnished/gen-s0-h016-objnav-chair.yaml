name: gen-s0-h016-objnav-chair
description: 'Generated house 16 (3 rooms). Find the chair (1 instance of ''chair''); start in the living room, geodesic 6.95 m; look-alikes present: armchair, sofa.'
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
    - 5.2
    - 2.9
  - name: living room
    type: living_room
    min:
    - 5.2
    - 0.0
    max:
    - 8.7
    - 5.8
  - name: bedroom
    type: bedroom
    min:
    - 0.0
    - 2.9
    max:
    - 5.2
    - 5.8
  doors:
  - between:
    - kitchen
    - living room
    at:
    - 5.2
    - 1.6
    width: 0.9
  - between:
    - kitchen
    - bedroom
    at:
    - 3.65
    - 2.9
    width: 0.9
  objects:
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 2.4
    - 0.4
    yaw: 0.0
    color:
    - 0.77
    - 0.69
    - 0.72
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 0.45
    - 1.8
    yaw: 90.0
    color:
    - 0.92
    - 0.97
    - 0.86
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 1.5
    - 2.55
    yaw: 180.0
    color:
    - 0.79
    - 0.84
    - 0.82
  - category: table
    shape: box
    size:
    - 1.2
    - 0.8
    - 0.5
    at:
    - 3.0
    - 1.4
    yaw: 0.0
    color:
    - 0.58
    - 0.38
    - 0.18
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 1.9
    - 1.3
    yaw: 90.0
    color:
    - 0.52
    - 0.33
    - 0.14
  - category: cabinet
    shape: box
    size:
    - 1.0
    - 0.45
    - 1.9
    at:
    - 0.3
    - 0.65
    yaw: 90.0
    color:
    - 0.6
    - 0.55
    - 0.45
  - category: plant
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 4.95
    - 0.25
    yaw: 0.0
    color:
    - 0.14
    - 0.54
    - 0.2
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 8.15
    - 4.0
    yaw: -90.0
    color:
    - 0.32
    - 0.39
    - 0.59
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 6.1
    - 5.55
    yaw: 180.0
    color:
    - 0.06
    - 0.07
    - 0.11
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 6.7
    - 3.0
    yaw: 0.0
    color:
    - 0.58
    - 0.24
    - 0.22
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 8.45
    - 0.25
    yaw: 0.0
    color:
    - 0.92
    - 0.9
    - 0.56
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 5.45
    - 4.35
    yaw: 90.0
    color:
    - 0.56
    - 0.38
    - 0.21
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.1
    - 4.7
    yaw: 90.0
    color:
    - 0.76
    - 0.71
    - 0.86
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 3.65
    - 5.4
    yaw: 180.0
    color:
    - 0.55
    - 0.37
    - 0.21
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 0.1
    - 3.4
    yaw: 90.0
    color:
    - 0.77
    - 0.83
    - 0.9
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 5.0
    - 3.1
    yaw: 0.0
    color:
    - 0.96
    - 0.95
    - 0.68
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 4.9
    - 5.5
    yaw: 0.0
    color:
    - 0.1
    - 0.5
    - 0.18
  furniture: library
agent:
  start:
    at:
    - 7.4
    - 5.05
    yaw: -120.0
task:
  kind: objectnav
  target: chair
limits:
  max_steps: 500
perception:
  detector: nanodet
