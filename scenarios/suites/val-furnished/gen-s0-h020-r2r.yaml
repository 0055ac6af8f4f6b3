name: gen-s0-h020-r2r
description: Generated house 20 (4 rooms). R2R instruction (32 words), 18 reference waypoints, geodesic 10.45 m.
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
    - 5.8
    - 3.5
  - name: kitchen
    type: kitchen
    min:
    - 5.8
    - 0.0
    max:
    - 9.4
    - 3.9
  - name: living room
    type: living_room
    min:
    - 0.0
    - 3.5
    max:
    - 5.8
    - 7.2
  - name: bathroom
    type: bathroom
    min:
    - 5.8
    - 3.9
    max:
    - 9.4
    - 7.2
  doors:
  - between:
    - bedroom
    - kitchen
    at:
    - 5.8
    - 1.7
    width: 0.9
  - between:
    - kitchen
    - bathroom
    at:
    - 7.95
    - 3.9
    width: 0.9
  - between:
    - living room
    - bathroom
    at:
    - 5.8
    - 6.1
    width: 0.9
  objects:
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.1
    - 2.4
    yaw: 180.0
    color:
    - 0.71
    - 0.71
    - 0.85
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 3.95
    - 3.1
    yaw: 180.0
    color:
    - 0.59
    - 0.4
    - 0.18
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 5.6
    - 3.3
    yaw: 0.0
    color:
    - 0.9
    - 0.94
    - 0.71
  - category: tv
    shape: box
    size:
    - 1.0
    - 0.3
    - 1.0
    at:
    - 0.65
    - 0.25
    yaw: 0.0
    color:
    - 0.12
    - 0.08
    - 0.07
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 7.8
    - 0.4
    yaw: 0.0
    color:
    - 0.71
    - 0.69
    - 0.63
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 8.95
    - 2.15
    yaw: -90.0
    color:
    - 0.9
    - 0.97
    - 0.86
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 6.55
    - 3.55
    yaw: 180.0
    color:
    - 0.8
    - 0.81
    - 0.86
  - category: table
    shape: box
    size:
    - 1.2
    - 0.8
    - 0.5
    at:
    - 7.4
    - 2.1
    yaw: 90.0
    color:
    - 0.57
    - 0.36
    - 0.21
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 0.55
    - 4.85
    yaw: 90.0
    color:
    - 0.32
    - 0.38
    - 0.54
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 2.7
    - 6.95
    yaw: 180.0
    color:
    - 0.11
    - 0.05
    - 0.14
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 3.8
    - 5.7
    yaw: 0.0
    color:
    - 0.63
    - 0.21
    - 0.18
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 6.9
    yaw: 0.0
    color:
    - 0.18
    - 0.51
    - 0.23
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 5.55
    - 4.5
    yaw: -90.0
    color:
    - 0.55
    - 0.41
    - 0.16
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 9.05
    - 6.8
    yaw: 180.0
    color:
    - 0.89
    - 0.93
    - 0.91
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 9.1
    - 5.85
    yaw: -90.0
    color:
    - 0.84
    - 0.91
    - 0.89
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 9.3
    - 4.65
    yaw: -90.0
    color:
    - 0.79
    - 0.85
    - 0.92
  furniture: library
agent:
  start:
    at:
    - 1.55
    - 6.3
    yaw: 90.0
task:
  kind: instruction
  instruction: Turn right and walk out of the living room past the armchair, continue straight into the bathroom, turn right into the kitchen, walking past the table and stop next to the counter.
  goal:
  - 6.7
  - 0.95
  reference_path:
  - - 1.55
    - 6.3
  - - 2.26
    - 6.29
  - - 2.96
    - 6.29
  - - 3.67
    - 6.28
  - - 4.38
    - 6.28
  - - 4.93
    - 6.13
  - - 5.48
    - 5.98
  - - 6.03
    - 5.83
  - - 6.44
    - 5.39
  - - 6.85
    - 4.95
  - - 7.26
    - 4.51
  - - 7.68
    - 4.08
  - - 7.68
    - 3.68
  - - 7.23
    - 3.2
  - - 6.78
    - 2.73
  - - 6.74
    - 2.13
  - - 6.71
    - 1.53
  - - 6.7
    - 0.95
limits:
  max_steps: 500
perception:
  detector: nanodet
