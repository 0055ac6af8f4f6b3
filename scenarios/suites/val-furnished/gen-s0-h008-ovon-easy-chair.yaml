name: gen-s0-h008-ovon-easy-chair
description: 'Generated house 8 (3 rooms). Find the easy chair (1 instance of ''armchair''); start in the kitchen, geodesic 4.29 m; look-alikes present: sofa.'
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
    - 3.9
    - 3.3
  - name: living room
    type: living_room
    min:
    - 3.9
    - 0.0
    max:
    - 6.6
    - 6.0
  - name: bedroom
    type: bedroom
    min:
    - 0.0
    - 3.3
    max:
    - 3.9
    - 6.0
  doors:
  - between:
    - kitchen
    - living room
    at:
    - 3.9
    - 2.05
    width: 0.9
  - between:
    - kitchen
    - bedroom
    at:
    - 1.6
    - 3.3
    width: 0.9
  objects:
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 1.6
    - 0.4
    yaw: 0.0
    color:
    - 0.72
    - 0.67
    - 0.63
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 3.3
    - 0.45
    yaw: 0.0
    color:
    - 0.9
    - 0.89
    - 0.91
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 0.35
    - 1.65
    yaw: 90.0
    color:
    - 0.8
    - 0.78
    - 0.86
  - category: table
    shape: box
    size:
    - 1.2
    - 0.8
    - 0.5
    at:
    - 2.15
    - 1.75
    yaw: 0.0
    color:
    - 0.52
    - 0.36
    - 0.18
  - category: stool
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 1.1
    - 1.15
    yaw: 90.0
    color:
    - 0.33
    - 0.3
    - 0.31
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 5.45
    - 5.45
    yaw: 180.0
    color:
    - 0.33
    - 0.37
    - 0.55
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 4.7
    - 0.25
    yaw: 0.0
    color:
    - 0.09
    - 0.06
    - 0.06
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 5.2
    - 3.65
    yaw: 90.0
    color:
    - 0.59
    - 0.26
    - 0.16
  - category: table
    shape: box
    size:
    - 0.9
    - 0.6
    - 0.38
    at:
    - 5.55
    - 2.25
    yaw: 0.0
    color:
    - 0.59
    - 0.37
    - 0.22
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 6.3
    - 0.3
    yaw: 0.0
    color:
    - 0.13
    - 0.56
    - 0.22
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 6.35
    - 3.4
    yaw: -90.0
    color:
    - 0.6
    - 0.32
    - 0.19
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.1
    - 5.2
    yaw: 90.0
    color:
    - 0.75
    - 0.67
    - 0.81
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 3.5
    - 4.15
    yaw: -90.0
    color:
    - 0.58
    - 0.32
    - 0.18
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 3.1
    - 5.9
    yaw: 180.0
    color:
    - 0.78
    - 0.87
    - 0.87
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 3.6
    yaw: 0.0
    color:
    - 0.1
    - 0.54
    - 0.24
  furniture: library
agent:
  start:
    at:
    - 1.3
    - 1.65
    yaw: 30.0
task:
  kind: objectnav
  target: easy chair
  aliases:
  - armchair
limits:
  max_steps: 500
perception:
  detector: nanodet
