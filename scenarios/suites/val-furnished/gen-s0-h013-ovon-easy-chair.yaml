name: gen-s0-h013-ovon-easy-chair
description: 'Generated house 13 (2 rooms). Find the easy chair (1 instance of ''armchair''); start in the kitchen, geodesic 5.23 m; look-alikes present: chair, sofa.'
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
    - 3.4
    - 4.7
  - name: kitchen
    type: kitchen
    min:
    - 3.4
    - 0.0
    max:
    - 6.1
    - 4.7
  doors:
  - between:
    - living room
    - kitchen
    at:
    - 3.4
    - 1.65
    width: 0.9
  objects:
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 1.6
    - 4.15
    yaw: 180.0
    color:
    - 0.38
    - 0.43
    - 0.54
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
    - 0.11
    - 0.05
    - 0.07
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 1.5
    - 1.85
    yaw: 90.0
    color:
    - 0.57
    - 0.27
    - 0.25
  - category: table
    shape: box
    size:
    - 0.9
    - 0.6
    - 0.38
    at:
    - 2.35
    - 2.95
    yaw: 0.0
    color:
    - 0.53
    - 0.35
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
    - 0.19
    - 0.52
    - 0.15
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 0.25
    - 2.65
    yaw: 90.0
    color:
    - 0.55
    - 0.33
    - 0.18
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 5.0
    - 0.4
    yaw: 0.0
    color:
    - 0.71
    - 0.76
    - 0.73
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 4.5
    - 4.25
    yaw: 180.0
    color:
    - 0.93
    - 0.9
    - 0.94
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 5.75
    - 2.0
    yaw: -90.0
    color:
    - 0.78
    - 0.81
    - 0.87
  - category: table
    shape: box
    size:
    - 1.2
    - 0.8
    - 0.5
    at:
    - 4.85
    - 3.2
    yaw: 0.0
    color:
    - 0.54
    - 0.39
    - 0.23
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 4.85
    - 2.15
    yaw: 90.0
    color:
    - 0.5
    - 0.33
    - 0.17
  furniture: library
agent:
  start:
    at:
    - 5.6
    - 4.35
    yaw: -180.0
task:
  kind: objectnav
  target: easy chair
  aliases:
  - armchair
limits:
  max_steps: 500
perception:
  detector: nanodet
