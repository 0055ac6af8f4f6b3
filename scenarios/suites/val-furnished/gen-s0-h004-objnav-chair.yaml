name: gen-s0-h004-objnav-chair
description: 'Generated house 4 (3 rooms). Find the chair (1 instance of ''chair''); start in the living room, geodesic 5.17 m; look-alikes present: armchair, sofa.'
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
    - 3.7
    - 5.9
  - name: kitchen
    type: kitchen
    min:
    - 3.7
    - 0.0
    max:
    - 7.6
    - 2.8
  - name: bedroom
    type: bedroom
    min:
    - 3.7
    - 2.8
    max:
    - 7.6
    - 5.9
  doors:
  - between:
    - living room
    - bedroom
    at:
    - 3.7
    - 3.9
    width: 0.9
  - between:
    - living room
    - kitchen
    at:
    - 3.7
    - 1.6
    width: 0.9
  - between:
    - kitchen
    - bedroom
    at:
    - 5.35
    - 2.8
    width: 0.9
  objects:
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 1.9
    - 5.35
    yaw: 180.0
    color:
    - 0.4
    - 0.39
    - 0.59
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 0.25
    - 4.2
    yaw: 90.0
    color:
    - 0.11
    - 0.08
    - 0.09
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 1.2
    - 2.1
    yaw: 0.0
    color:
    - 0.65
    - 0.28
    - 0.18
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 3.4
    - 0.3
    yaw: 0.0
    color:
    - 0.12
    - 0.53
    - 0.24
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 0.25
    - 1.25
    yaw: 90.0
    color:
    - 0.58
    - 0.36
    - 0.23
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 5.35
    - 0.4
    yaw: 0.0
    color:
    - 0.78
    - 0.72
    - 0.65
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 7.15
    - 1.4
    yaw: -90.0
    color:
    - 0.94
    - 0.96
    - 0.87
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 5.7
    - 1.4
    yaw: 0.0
    color:
    - 0.48
    - 0.32
    - 0.17
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 6.5
    - 5.05
    yaw: -90.0
    color:
    - 0.74
    - 0.73
    - 0.84
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 7.15
    - 2.9
    yaw: 0.0
    color:
    - 0.74
    - 0.88
    - 0.95
  furniture: library
agent:
  start:
    at:
    - 0.25
    - 2.4
    yaw: 0.0
task:
  kind: objectnav
  target: chair
limits:
  max_steps: 500
perception:
  detector: nanodet
