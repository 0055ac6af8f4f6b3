name: gen-s0-h019-objnav-sofa
description: 'Generated house 19 (3 rooms). Find the sofa (1 instance of ''sofa''); start in the kitchen, geodesic 5.26 m; look-alikes present: armchair, bed.'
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
    - 2.6
    - 6.4
  - name: bedroom
    type: bedroom
    min:
    - 2.6
    - 0.0
    max:
    - 6.4
    - 2.6
  - name: kitchen
    type: kitchen
    min:
    - 2.6
    - 2.6
    max:
    - 6.4
    - 6.4
  doors:
  - between:
    - living room
    - kitchen
    at:
    - 2.6
    - 3.95
    width: 0.9
  - between:
    - living room
    - bedroom
    at:
    - 2.6
    - 1.05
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
    - 4.1
    yaw: 90.0
    color:
    - 0.32
    - 0.37
    - 0.55
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 0.25
    - 1.0
    yaw: 90.0
    color:
    - 0.07
    - 0.08
    - 0.1
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 1.15
    - 2.1
    yaw: 0.0
    color:
    - 0.59
    - 0.24
    - 0.22
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 6.1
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
    - 1.45
    - 6.15
    yaw: 180.0
    color:
    - 0.51
    - 0.4
    - 0.22
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 5.3
    - 1.45
    yaw: -90.0
    color:
    - 0.78
    - 0.74
    - 0.84
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 4.85
    - 0.1
    yaw: 0.0
    color:
    - 0.75
    - 0.84
    - 0.86
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 6.2
    - 0.2
    yaw: 0.0
    color:
    - 1.0
    - 0.87
    - 0.71
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 4.55
    - 3.0
    yaw: 0.0
    color:
    - 0.7
    - 0.69
    - 0.71
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 3.05
    - 5.55
    yaw: 90.0
    color:
    - 0.91
    - 0.95
    - 0.93
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 5.7
    - 6.05
    yaw: 180.0
    color:
    - 0.84
    - 0.78
    - 0.88
  - category: table
    shape: box
    size:
    - 1.2
    - 0.8
    - 0.5
    at:
    - 4.7
    - 4.8
    yaw: 90.0
    color:
    - 0.53
    - 0.33
    - 0.22
  - category: cabinet
    shape: box
    size:
    - 1.0
    - 0.45
    - 1.9
    at:
    - 4.45
    - 6.1
    yaw: 180.0
    color:
    - 0.57
    - 0.48
    - 0.44
  - category: plant
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 6.15
    - 2.85
    yaw: 0.0
    color:
    - 0.17
    - 0.55
    - 0.19
  furniture: library
agent:
  start:
    at:
    - 6.0
    - 5.2
    yaw: 0.0
task:
  kind: objectnav
  target: sofa
limits:
  max_steps: 500
perception:
  detector: nanodet
