name: gen-s0-h015-objnav-chair
description: 'Generated house 15 (3 rooms). Find the chair (1 instance of ''chair''); start in the living room, geodesic 5.00 m; look-alikes present: armchair, sofa.'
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
    - 3.9
    - 5.4
  - name: bedroom
    type: bedroom
    min:
    - 3.9
    - 0.0
    max:
    - 8.1
    - 2.6
  - name: kitchen
    type: kitchen
    min:
    - 3.9
    - 2.6
    max:
    - 8.1
    - 5.4
  doors:
  - between:
    - bedroom
    - kitchen
    at:
    - 6.65
    - 2.6
    width: 0.9
  - between:
    - living room
    - bedroom
    at:
    - 3.9
    - 1.3
    width: 0.9
  objects:
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 3.35
    - 3.8
    yaw: -90.0
    color:
    - 0.34
    - 0.45
    - 0.56
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 1.2
    - 5.15
    yaw: 180.0
    color:
    - 0.1
    - 0.07
    - 0.09
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 1.7
    - 3.25
    yaw: 0.0
    color:
    - 0.56
    - 0.24
    - 0.22
  - category: table
    shape: box
    size:
    - 0.9
    - 0.6
    - 0.38
    at:
    - 1.3
    - 1.65
    yaw: 0.0
    color:
    - 0.57
    - 0.41
    - 0.24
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
    - 0.57
    - 0.21
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 7.0
    - 0.8
    yaw: -90.0
    color:
    - 0.7
    - 0.71
    - 0.86
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 6.9
    - 5.0
    yaw: 180.0
    color:
    - 0.77
    - 0.68
    - 0.68
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 4.6
    - 3.05
    yaw: 0.0
    color:
    - 0.92
    - 0.89
    - 0.89
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 5.1
    - 5.05
    yaw: 180.0
    color:
    - 0.82
    - 0.86
    - 0.81
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 5.15
    - 4.0
    yaw: 0.0
    color:
    - 0.45
    - 0.27
    - 0.13
  furniture: library
agent:
  start:
    at:
    - 3.05
    - 1.5
    yaw: 90.0
task:
  kind: objectnav
  target: chair
limits:
  max_steps: 500
perception:
  detector: nanodet
