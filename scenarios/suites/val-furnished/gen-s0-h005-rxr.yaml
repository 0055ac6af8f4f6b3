name: gen-s0-h005-rxr
description: Generated house 5 (3 rooms). RXR instruction (94 words), 19 reference waypoints, geodesic 6.23 m.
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
    - 4.1
    - 4.3
    yaw: -90.0
task:
  kind: instruction
  instruction: You are starting in the kitchen. Turn right and walk over to the counter and stand next to it for a moment. From there, head towards the doorway that leads out of this room. Go through the doorway into the living room and turn right; you will pass the table on your left. Go through the doorway into the bedroom and turn right; you will pass the mirror on your right. Keep walking through the bedroom until you reach the bed, then stop right next to it. That is the end of the route.
  goal:
  - 1.75
  - 2.25
  reference_path:
  - - 4.1
    - 4.3
  - - 3.58
    - 4.31
  - - 3.05
    - 4.32
  - - 2.53
    - 4.33
  - - 2.38
    - 4.48
  - - 3.08
    - 4.24
  - - 3.78
    - 4.01
  - - 4.48
    - 3.78
  - - 4.83
    - 3.78
  - - 4.83
    - 3.09
  - - 4.83
    - 2.41
  - - 4.83
    - 1.73
  - - 4.4
    - 1.75
  - - 3.98
    - 1.78
  - - 3.43
    - 2.28
  - - 2.89
    - 2.28
  - - 2.36
    - 2.28
  - - 1.83
    - 2.28
  - - 1.75
    - 2.25
limits:
  max_steps: 500
perception:
  detector: nanodet
