name: gen-s0-h024-rxr
description: Generated house 24 (4 rooms). RXR instruction (94 words), 20 reference waypoints, geodesic 4.92 m.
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
    - 5.1
    - 3.1
  - name: bathroom
    type: bathroom
    min:
    - 5.1
    - 0.0
    max:
    - 8.8
    - 2.6
  - name: kitchen
    type: kitchen
    min:
    - 5.1
    - 2.6
    max:
    - 8.8
    - 5.8
  - name: bedroom
    type: bedroom
    min:
    - 0.0
    - 3.1
    max:
    - 5.1
    - 5.8
  doors:
  - between:
    - bathroom
    - kitchen
    at:
    - 7.6
    - 2.6
    width: 0.9
  - between:
    - living room
    - bedroom
    at:
    - 2.4
    - 3.1
    width: 0.9
  - between:
    - kitchen
    - bedroom
    at:
    - 5.1
    - 4.65
    width: 0.9
  - between:
    - living room
    - bathroom
    at:
    - 5.1
    - 1.5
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
    - 1.45
    yaw: 90.0
    color:
    - 0.36
    - 0.38
    - 0.54
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 2.8
    - 0.25
    yaw: 0.0
    color:
    - 0.1
    - 0.1
    - 0.1
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 2.25
    - 1.25
    yaw: 90.0
    color:
    - 0.57
    - 0.22
    - 0.2
  - category: table
    shape: box
    size:
    - 0.9
    - 0.6
    - 0.38
    at:
    - 3.65
    - 1.85
    yaw: 90.0
    color:
    - 0.51
    - 0.33
    - 0.25
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 4.8
    - 2.8
    yaw: 0.0
    color:
    - 0.13
    - 0.58
    - 0.24
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 6.3
    - 0.4
    yaw: 0.0
    color:
    - 0.9
    - 0.9
    - 0.93
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 8.5
    - 0.6
    yaw: -90.0
    color:
    - 0.85
    - 0.87
    - 0.89
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 7.25
    - 5.4
    yaw: 180.0
    color:
    - 0.7
    - 0.73
    - 0.65
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 8.35
    - 4.45
    yaw: -90.0
    color:
    - 0.96
    - 0.88
    - 0.94
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 5.95
    - 2.95
    yaw: 0.0
    color:
    - 0.77
    - 0.79
    - 0.84
  - category: table
    shape: box
    size:
    - 1.2
    - 0.8
    - 0.5
    at:
    - 6.9
    - 4.1
    yaw: 0.0
    color:
    - 0.58
    - 0.4
    - 0.19
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.1
    - 4.9
    yaw: 90.0
    color:
    - 0.74
    - 0.67
    - 0.86
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 3.0
    - 5.4
    yaw: 180.0
    color:
    - 0.56
    - 0.33
    - 0.19
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 3.3
    - 4.3
    yaw: 0.0
    color:
    - 0.25
    - 0.48
    - 0.61
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 3.4
    yaw: 0.0
    color:
    - 0.17
    - 0.6
    - 0.21
  furniture: library
agent:
  start:
    at:
    - 1.95
    - 2.65
    yaw: 0.0
task:
  kind: instruction
  instruction: You are starting in the living room. Turn right and walk over to the sofa and stand next to it for a moment. From there, head towards the doorway that leads out of this room. Go through the doorway into the bedroom and continue straight; you will pass the chair on your left. Go through the doorway into the kitchen and turn right; you will pass the table on your left. Keep walking through the kitchen until you reach the sink, then stop right next to it. That is the end of the route.
  goal:
  - 5.45
  - 3.35
  reference_path:
  - - 1.95
    - 2.65
  - - 1.79
    - 2.17
  - - 1.63
    - 1.7
  - - 1.48
    - 1.23
  - - 1.3
    - 0.73
  - - 1.13
    - 0.23
  - - 1.18
    - 0.48
  - - 1.39
    - 1.03
  - - 1.6
    - 1.58
  - - 1.81
    - 2.13
  - - 2.03
    - 2.68
  - - 2.38
    - 3.0
  - - 2.73
    - 3.33
  - - 3.28
    - 3.59
  - - 3.83
    - 3.85
  - - 4.38
    - 4.11
  - - 4.93
    - 4.38
  - - 5.33
    - 4.38
  - - 5.38
    - 3.85
  - - 5.45
    - 3.35
limits:
  max_steps: 500
perception:
  detector: nanodet
