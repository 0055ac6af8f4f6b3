name: gen-s0-h000-ovon-bar-stool
description: 'Generated house 0 (2 rooms). Find the bar stool (1 instance of ''stool''); start in the living room, geodesic 4.14 m; look-alikes present: chair, table.'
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
    - 2.6
    - 4.0
  - name: living room
    type: living_room
    min:
    - 2.6
    - 0.0
    max:
    - 6.1
    - 4.0
  doors:
  - between:
    - kitchen
    - living room
    at:
    - 2.6
    - 2.0
    width: 0.9
  objects:
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 1.3
    - 0.4
    yaw: 0.0
    color:
    - 0.72
    - 0.76
    - 0.67
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 2.05
    - 3.55
    yaw: 180.0
    color:
    - 0.88
    - 0.94
    - 0.85
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 0.9
    - 2.95
    yaw: 0.0
    color:
    - 0.54
    - 0.28
    - 0.18
  - category: stool
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 0.9
    - 1.9
    yaw: 90.0
    color:
    - 0.3
    - 0.34
    - 0.34
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 4.3
    - 3.45
    yaw: 180.0
    color:
    - 0.35
    - 0.37
    - 0.54
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 5.85
    - 3.2
    yaw: -90.0
    color:
    - 0.12
    - 0.07
    - 0.14
  - category: table
    shape: box
    size:
    - 0.9
    - 0.6
    - 0.38
    at:
    - 4.75
    - 2.15
    yaw: 0.0
    color:
    - 0.52
    - 0.35
    - 0.26
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 5.8
    - 0.3
    yaw: 0.0
    color:
    - 0.14
    - 0.58
    - 0.17
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 2.85
    - 0.25
    yaw: 0.0
    color:
    - 0.92
    - 0.8
    - 0.61
  furniture: library
agent:
  start:
    at:
    - 5.9
    - 1.75
    yaw: 120.0
task:
  kind: objectnav
  target: bar stool
  aliases:
  - stool
limits:
  max_steps: 500
perception:
  detector: nanodet
