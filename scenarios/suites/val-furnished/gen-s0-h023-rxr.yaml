name: gen-s0-h023-rxr
description: Generated house 23 (3 rooms). RXR instruction (94 words), 15 reference waypoints, geodesic 8.06 m.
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
    - 1.75
    - 4.2
    yaw: 90.0
task:
  kind: instruction
  instruction: You are starting in the living room. Turn around and walk over to the sofa and stand next to it for a moment. From there, head towards the doorway that leads out of this room. Go through the doorway into the bedroom and turn left; you will pass the cabinet on your right. Go through the doorway into the kitchen and continue straight; you will pass the table on your left. Keep walking through the kitchen until you reach the refrigerator, then stop right next to it. That is the end of the route.
  goal:
  - 5.9
  - 4.95
  reference_path:
  - - 1.75
    - 4.2
  - - 2.08
    - 3.68
  - - 2.28
    - 3.33
  - - 2.58
    - 2.76
  - - 2.88
    - 2.19
  - - 3.18
    - 1.63
  - - 3.69
    - 1.64
  - - 4.21
    - 1.66
  - - 4.73
    - 1.68
  - - 5.08
    - 2.05
  - - 5.43
    - 2.43
  - - 5.53
    - 3.13
  - - 5.63
    - 3.83
  - - 5.75
    - 4.38
  - - 5.9
    - 4.95
limits:
  max_steps: 500
perception:
  detector: nanodet
