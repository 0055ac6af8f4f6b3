name: gen-s0-h003-r2r
description: Generated house 3 (2 rooms). R2R instruction (27 words), 9 reference waypoints, geodesic 4.64 m.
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
    - 4.8
  - name: living room
    type: living_room
    min:
    - 2.6
    - 0.0
    max:
    - 6.8
    - 4.8
  doors:
  - between:
    - kitchen
    - living room
    at:
    - 2.6
    - 3.25
    width: 0.9
  objects:
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 1.2
    - 0.4
    yaw: 0.0
    color:
    - 0.79
    - 0.74
    - 0.68
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 1.35
    - 4.35
    yaw: 180.0
    color:
    - 0.88
    - 0.92
    - 0.94
  - category: table
    shape: box
    size:
    - 1.2
    - 0.8
    - 0.5
    at:
    - 1.4
    - 1.6
    yaw: 0.0
    color:
    - 0.5
    - 0.41
    - 0.27
  - category: stool
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 1.1
    - 3.35
    yaw: 90.0
    color:
    - 0.29
    - 0.3
    - 0.29
  - category: plant
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 0.25
    - 4.55
    yaw: 0.0
    color:
    - 0.17
    - 0.52
    - 0.2
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 4.8
    - 0.55
    yaw: 0.0
    color:
    - 0.39
    - 0.36
    - 0.51
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 4.2
    - 4.55
    yaw: 180.0
    color:
    - 0.12
    - 0.12
    - 0.12
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 5.5
    - 3.15
    yaw: 0.0
    color:
    - 0.63
    - 0.3
    - 0.22
  - category: table
    shape: box
    size:
    - 0.9
    - 0.6
    - 0.38
    at:
    - 5.1
    - 1.9
    yaw: 90.0
    color:
    - 0.6
    - 0.38
    - 0.26
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 6.5
    - 4.5
    yaw: 0.0
    color:
    - 0.15
    - 0.57
    - 0.2
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 2.85
    - 0.7
    yaw: 90.0
    color:
    - 0.51
    - 0.37
    - 0.18
  furniture: library
agent:
  start:
    at:
    - 0.55
    - 3.9
    yaw: 90.0
task:
  kind: instruction
  instruction: Turn right and walk out of the kitchen past the stool, continue straight into the living room, walking past the armchair and stop next to the tv.
  goal:
  - 5.05
  - 4.3
  reference_path:
  - - 0.55
    - 3.9
  - - 0.96
    - 3.76
  - - 1.38
    - 3.63
  - - 2.05
    - 3.58
  - - 2.73
    - 3.53
  - - 3.3
    - 3.71
  - - 3.88
    - 3.9
  - - 4.45
    - 4.09
  - - 5.05
    - 4.3
limits:
  max_steps: 500
perception:
  detector: nanodet
