name: gen-s0-h002-ovon-bookshelf
description: 'Generated house 2 (2 rooms). Find the bookshelf (1 instance of ''shelf''); start in the kitchen, geodesic 6.14 m; look-alikes present: cabinet.'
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
    - 4.7
  - name: kitchen
    type: kitchen
    min:
    - 3.7
    - 0.0
    max:
    - 6.3
    - 4.7
  doors:
  - between:
    - living room
    - kitchen
    at:
    - 3.7
    - 3.65
    width: 0.9
  objects:
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 0.55
    - 1.25
    yaw: 90.0
    color:
    - 0.39
    - 0.41
    - 0.54
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 2.4
    - 1.5
    yaw: 0.0
    color:
    - 0.64
    - 0.21
    - 0.24
  - category: table
    shape: box
    size:
    - 0.9
    - 0.6
    - 0.38
    at:
    - 2.1
    - 3.5
    yaw: 0.0
    color:
    - 0.58
    - 0.4
    - 0.21
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 4.4
    yaw: 0.0
    color:
    - 0.18
    - 0.58
    - 0.2
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 2.95
    - 0.25
    yaw: 0.0
    color:
    - 0.54
    - 0.37
    - 0.16
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 5.9
    - 1.1
    yaw: -90.0
    color:
    - 0.77
    - 0.67
    - 0.64
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 5.85
    - 3.05
    yaw: -90.0
    color:
    - 0.93
    - 0.88
    - 0.95
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 4.3
    - 0.35
    yaw: 0.0
    color:
    - 0.75
    - 0.78
    - 0.9
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 5.1
    - 1.7
    yaw: 0.0
    color:
    - 0.51
    - 0.26
    - 0.17
  - category: stool
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 4.95
    - 2.8
    yaw: 90.0
    color:
    - 0.28
    - 0.27
    - 0.3
  - category: cabinet
    shape: box
    size:
    - 1.0
    - 0.45
    - 1.9
    at:
    - 5.65
    - 4.4
    yaw: 180.0
    color:
    - 0.59
    - 0.45
    - 0.45
  furniture: library
agent:
  start:
    at:
    - 5.3
    - 0.65
    yaw: -120.0
task:
  kind: objectnav
  target: bookshelf
  aliases:
  - shelf
limits:
  max_steps: 500
perception:
  detector: nanodet
