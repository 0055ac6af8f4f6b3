name: gen-s0-h005-ovon-coffee-table
description: 'Generated house 5 (3 rooms). Find the coffee table (1 instance of ''table''); start in the bedroom, geodesic 5.95 m; look-alikes present: counter.'
world:
  wall:
    height: 2.5
    thickness: 0.1
    color:
    - 0.85
    - 0.85
    - 0.8
  rooms:
  - name: bedroom
    type: bedroom
    min:
    - 0.0
    - 0.0
    max:
    - 4.6
    - 2.7
  - name: living room
    type: living_room
    min:
    - 4.6
    - 0.0
    max:
    - 7.7
    - 5.3
  - name: kitchen
    type: kitchen
    min:
    - 0.0
    - 2.7
    max:
    - 4.6
    - 5.3
  doors:
  - between:
    - bedroom
    - living room
    at:
    - 4.6
    - 1.45
    width: 0.9
  - between:
    - living room
    - kitchen
    at:
    - 4.6
    - 4.05
    width: 0.9
  objects:
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 2.65
    - 1.1
    yaw: 0.0
    color:
    - 0.79
    - 0.7
    - 0.8
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 2.25
    - 2.6
    yaw: 180.0
    color:
    - 0.79
    - 0.86
    - 0.93
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 1.15
    - 1.8
    yaw: 0.0
    color:
    - 0.31
    - 0.5
    - 0.63
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 7.15
    - 3.45
    yaw: -90.0
    color:
    - 0.39
    - 0.41
    - 0.54
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 5.75
    - 0.25
    yaw: 0.0
    color:
    - 0.04
    - 0.05
    - 0.05
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 6.35
    - 1.45
    yaw: 90.0
    color:
    - 0.55
    - 0.21
    - 0.18
  - category: table
    shape: box
    size:
    - 0.9
    - 0.6
    - 0.38
    at:
    - 5.75
    - 2.85
    yaw: 0.0
    color:
    - 0.57
    - 0.34
    - 0.26
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 7.4
    - 5.0
    yaw: 0.0
    color:
    - 0.14
    - 0.58
    - 0.17
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 1.15
    - 4.9
    yaw: 180.0
    color:
    - 0.74
    - 0.7
    - 0.68
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 3.2
    - 4.85
    yaw: 180.0
    color:
    - 0.9
    - 0.88
    - 0.94
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 3.2
    - 3.05
    yaw: 0.0
    color:
    - 0.77
    - 0.86
    - 0.83
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 1.45
    - 3.75
    yaw: 90.0
    color:
    - 0.52
    - 0.34
    - 0.13
  - category: cabinet
    shape: box
    size:
    - 1.0
    - 0.45
    - 1.9
    at:
    - 0.95
    - 3.0
    yaw: 0.0
    color:
    - 0.59
    - 0.54
    - 0.37
  furniture: library
agent:
  start:
    at:
    - 1.6
    - 0.25
    yaw: 120.0
task:
  kind: objectnav
  target: coffee table
  aliases:
  - table
limits:
  max_steps: 500
perception:
  detector: nanodet
