name: gen-s0-h007-ovon-refrigerator
description: Generated house 7 (3 rooms). Find the refrigerator (1 instance of 'refrigerator'); start in the living room, geodesic 5.18 m.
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
    - 4.0
    - 3.4
  - name: living room
    type: living_room
    min:
    - 4.0
    - 0.0
    max:
    - 7.5
    - 6.0
  - name: bedroom
    type: bedroom
    min:
    - 0.0
    - 3.4
    max:
    - 4.0
    - 6.0
  doors:
  - between:
    - living room
    - bedroom
    at:
    - 4.0
    - 4.75
    width: 0.9
  - between:
    - kitchen
    - living room
    at:
    - 4.0
    - 2.3
    width: 0.9
  objects:
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 2.9
    - 0.4
    yaw: 0.0
    color:
    - 0.8
    - 0.72
    - 0.65
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 0.45
    - 1.4
    yaw: 90.0
    color:
    - 0.93
    - 0.91
    - 0.9
  - category: table
    shape: box
    size:
    - 1.2
    - 0.8
    - 0.5
    at:
    - 2.0
    - 2.0
    yaw: 0.0
    color:
    - 0.57
    - 0.4
    - 0.25
  - category: plant
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 0.25
    - 0.25
    yaw: 0.0
    color:
    - 0.13
    - 0.52
    - 0.23
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 6.4
    - 0.55
    yaw: 0.0
    color:
    - 0.37
    - 0.41
    - 0.52
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 5.35
    - 5.75
    yaw: 180.0
    color:
    - 0.05
    - 0.13
    - 0.08
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 5.75
    - 2.2
    yaw: 0.0
    color:
    - 0.6
    - 0.24
    - 0.21
  - category: table
    shape: box
    size:
    - 0.9
    - 0.6
    - 0.38
    at:
    - 5.75
    - 3.55
    yaw: 0.0
    color:
    - 0.52
    - 0.36
    - 0.23
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 7.25
    - 1.9
    yaw: -90.0
    color:
    - 0.59
    - 0.31
    - 0.15
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.1
    - 4.65
    yaw: 90.0
    color:
    - 0.72
    - 0.74
    - 0.81
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 0.6
    - 5.9
    yaw: 180.0
    color:
    - 0.72
    - 0.8
    - 0.89
  furniture: library
agent:
  start:
    at:
    - 6.1
    - 1.6
    yaw: 0.0
task:
  kind: objectnav
  target: refrigerator
limits:
  max_steps: 500
perception:
  detector: nanodet
