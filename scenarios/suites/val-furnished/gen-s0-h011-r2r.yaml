name: gen-s0-h011-r2r
description: Generated house 11 (2 rooms). R2R instruction (27 words), 7 reference waypoints, geodesic 3.83 m.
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
    - 2.6
    - 5.5
  - name: living room
    type: living_room
    min:
    - 2.6
    - 0.0
    max:
    - 6.0
    - 5.5
  doors:
  - between:
    - bedroom
    - living room
    at:
    - 2.6
    - 3.2
    width: 0.9
  objects:
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.4
    - 1.1
    yaw: 0.0
    color:
    - 0.76
    - 0.67
    - 0.88
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 2.5
    - 0.65
    yaw: -90.0
    color:
    - 0.75
    - 0.81
    - 0.88
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 0.2
    - 0.2
    yaw: 0.0
    color:
    - 0.96
    - 0.91
    - 0.73
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 1.05
    - 3.4
    yaw: 90.0
    color:
    - 0.26
    - 0.45
    - 0.57
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 5.45
    - 1.6
    yaw: -90.0
    color:
    - 0.34
    - 0.39
    - 0.51
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 3.95
    - 0.25
    yaw: 0.0
    color:
    - 0.08
    - 0.11
    - 0.1
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 4.05
    - 2.15
    yaw: 90.0
    color:
    - 0.59
    - 0.24
    - 0.16
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 2.9
    - 5.2
    yaw: 0.0
    color:
    - 0.18
    - 0.53
    - 0.19
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 5.15
    - 5.25
    yaw: 180.0
    color:
    - 0.52
    - 0.41
    - 0.24
  furniture: library
agent:
  start:
    at:
    - 3.4
    - 1.7
    yaw: -90.0
task:
  kind: instruction
  instruction: Turn around and walk out of the living room past the armchair, turn left into the bedroom, walking past the chair and stop next to the bed.
  goal:
  - 0.5
  - 2.25
  reference_path:
  - - 3.4
    - 1.7
  - - 3.11
    - 2.31
  - - 2.83
    - 2.93
  - - 2.38
    - 2.93
  - - 1.74
    - 2.69
  - - 1.11
    - 2.46
  - - 0.5
    - 2.25
limits:
  max_steps: 500
perception:
  detector: nanodet
