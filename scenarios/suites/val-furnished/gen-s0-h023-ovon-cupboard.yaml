name: gen-s0-h023-ovon-cupboard
description: 'Generated house 23 (3 rooms). Find the cupboard (1 instance of ''cabinet''); start in the living room, geodesic 6.80 m; look-alikes present: refrigerator, counter.'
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
    - 5.7
  - name: bedroom
    type: bedroom
    min:
    - 3.4
    - 0.0
    max:
    - 7.2
    - 2.6
  - name: kitchen
    type: kitchen
    min:
    - 3.4
    - 2.6
    max:
    - 7.2
    - 5.7
  doors:
  - between:
    - living room
    - bedroom
    at:
    - 3.4
    - 1.35
    width: 0.9
  - between:
    - bedroom
    - kitchen
    at:
    - 5.7
    - 2.6
    width: 0.9
  objects:
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 2.85
    - 4.55
    yaw: -90.0
    color:
    - 0.39
    - 0.37
    - 0.52
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 0.8
    - 0.25
    yaw: 0.0
    color:
    - 0.03
    - 0.12
    - 0.11
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 1.2
    - 1.75
    yaw: 90.0
    color:
    - 0.63
    - 0.21
    - 0.18
  - category: table
    shape: box
    size:
    - 0.9
    - 0.6
    - 0.38
    at:
    - 1.55
    - 3.25
    yaw: 90.0
    color:
    - 0.51
    - 0.38
    - 0.2
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 5.4
    yaw: 0.0
    color:
    - 0.1
    - 0.59
    - 0.17
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 5.95
    - 0.4
    yaw: 0.0
    color:
    - 0.53
    - 0.4
    - 0.25
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 3.85
    - 0.1
    yaw: 0.0
    color:
    - 0.79
    - 0.9
    - 0.95
  - category: tv
    shape: box
    size:
    - 1.0
    - 0.3
    - 1.0
    at:
    - 6.95
    - 1.65
    yaw: -90.0
    color:
    - 0.1
    - 0.08
    - 0.1
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 4.7
    - 5.3
    yaw: 180.0
    color:
    - 0.72
    - 0.69
    - 0.66
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 6.5
    - 5.25
    yaw: 180.0
    color:
    - 0.91
    - 0.9
    - 0.89
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 6.85
    - 3.7
    yaw: -90.0
    color:
    - 0.76
    - 0.81
    - 0.89
  - category: table
    shape: box
    size:
    - 1.2
    - 0.8
    - 0.5
    at:
    - 4.85
    - 4.15
    yaw: 0.0
    color:
    - 0.5
    - 0.33
    - 0.26
  furniture: library
agent:
  start:
    at:
    - 0.4
    - 4.35
    yaw: 120.0
task:
  kind: objectnav
  target: cupboard
  aliases:
  - cabinet
limits:
  max_steps: 500
perception:
  detector: nanodet
