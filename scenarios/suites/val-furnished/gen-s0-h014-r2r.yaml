name: gen-s0-h014-r2r
description: Generated house 14 (3 rooms). R2R instruction (24 words), 14 reference waypoints, geodesic 6.95 m.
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
    - 2.8
    - 5.7
  - name: bedroom
    type: bedroom
    min:
    - 2.8
    - 0.0
    max:
    - 6.2
    - 2.7
  - name: kitchen
    type: kitchen
    min:
    - 2.8
    - 2.7
    max:
    - 6.2
    - 5.7
  doors:
  - between:
    - living room
    - kitchen
    at:
    - 2.8
    - 4.3
    width: 0.9
  - between:
    - living room
    - bedroom
    at:
    - 2.8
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
    - 0.55
    - 2.9
    yaw: 90.0
    color:
    - 0.34
    - 0.41
    - 0.59
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 0.75
    - 0.25
    yaw: 0.0
    color:
    - 0.06
    - 0.09
    - 0.11
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 1.2
    - 1.15
    yaw: 90.0
    color:
    - 0.61
    - 0.24
    - 0.17
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 2.5
    - 0.3
    yaw: 0.0
    color:
    - 0.19
    - 0.51
    - 0.16
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 0.25
    - 5.45
    yaw: 0.0
    color:
    - 0.93
    - 0.85
    - 0.55
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 4.7
    - 1.1
    yaw: 0.0
    color:
    - 0.77
    - 0.66
    - 0.82
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 6.0
    - 0.2
    yaw: 0.0
    color:
    - 0.91
    - 0.88
    - 0.7
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 5.9
    - 2.4
    yaw: 0.0
    color:
    - 0.19
    - 0.57
    - 0.23
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 5.8
    - 4.2
    yaw: -90.0
    color:
    - 0.71
    - 0.74
    - 0.69
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 4.55
    - 5.25
    yaw: 180.0
    color:
    - 0.93
    - 0.9
    - 0.95
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 4.2
    - 3.05
    yaw: 0.0
    color:
    - 0.79
    - 0.78
    - 0.87
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 4.55
    - 4.4
    yaw: 90.0
    color:
    - 0.5
    - 0.26
    - 0.18
  furniture: library
agent:
  start:
    at:
    - 5.55
    - 3.05
    yaw: -150.0
task:
  kind: instruction
  instruction: Walk out of the kitchen past the counter, turn left into the living room, walking past the armchair and stop next to the tv.
  goal:
  - 1.6
  - 0.55
  reference_path:
  - - 5.55
    - 3.05
  - - 4.98
    - 3.13
  - - 4.58
    - 3.48
  - - 4.03
    - 3.66
  - - 3.48
    - 3.84
  - - 2.93
    - 4.03
  - - 2.58
    - 4.03
  - - 2.43
    - 3.36
  - - 2.28
    - 2.69
  - - 2.13
    - 2.02
  - - 1.98
    - 1.34
  - - 1.83
    - 0.68
  - - 1.68
    - 0.53
  - - 1.6
    - 0.55
limits:
  max_steps: 500
perception:
  detector: nanodet
