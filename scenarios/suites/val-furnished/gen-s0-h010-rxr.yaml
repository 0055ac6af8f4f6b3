name: gen-s0-h010-rxr
description: Generated house 10 (2 rooms). RXR instruction (76 words), 13 reference waypoints, geodesic 6.16 m.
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
    - 3.3
    - 4.8
  - name: living room
    type: living_room
    min:
    - 3.3
    - 0.0
    max:
    - 6.9
    - 4.8
  doors:
  - between:
    - bedroom
    - living room
    at:
    - 3.3
    - 3.7
    width: 0.9
  objects:
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.15
    - 1.1
    yaw: 0.0
    color:
    - 0.73
    - 0.7
    - 0.86
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 0.4
    - 3.25
    yaw: 90.0
    color:
    - 0.55
    - 0.31
    - 0.21
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 2.45
    - 4.7
    yaw: 180.0
    color:
    - 0.77
    - 0.81
    - 0.92
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 1.6
    - 3.15
    yaw: 90.0
    color:
    - 0.32
    - 0.5
    - 0.62
  - category: tv
    shape: box
    size:
    - 1.0
    - 0.3
    - 1.0
    at:
    - 3.05
    - 0.9
    yaw: -90.0
    color:
    - 0.04
    - 0.04
    - 0.1
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 6.35
    - 1.6
    yaw: -90.0
    color:
    - 0.3
    - 0.45
    - 0.57
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 4.2
    - 0.25
    yaw: 0.0
    color:
    - 0.07
    - 0.04
    - 0.09
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 4.5
    - 1.15
    yaw: 90.0
    color:
    - 0.59
    - 0.2
    - 0.16
  - category: table
    shape: box
    size:
    - 0.9
    - 0.6
    - 0.38
    at:
    - 4.7
    - 3.2
    yaw: 90.0
    color:
    - 0.59
    - 0.37
    - 0.27
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 6.6
    - 4.5
    yaw: 0.0
    color:
    - 0.18
    - 0.56
    - 0.2
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 4.75
    - 4.55
    yaw: 180.0
    color:
    - 0.56
    - 0.33
    - 0.17
  furniture: library
agent:
  start:
    at:
    - 5.5
    - 0.6
    yaw: 30.0
task:
  kind: instruction
  instruction: You are starting in the living room. Turn left and walk over to the sofa and stand next to it for a moment. From there, head towards the doorway that leads out of this room. Go through the doorway into the bedroom and turn left; you will pass the cabinet on your left. Keep walking through the bedroom until you reach the chair, then stop right next to it. That is the end of the route.
  goal:
  - 1.15
  - 2.95
  reference_path:
  - - 5.5
    - 0.6
  - - 5.56
    - 1.31
  - - 5.62
    - 2.02
  - - 5.68
    - 2.73
  - - 5.03
    - 2.58
  - - 4.28
    - 2.58
  - - 3.88
    - 3.0
  - - 3.48
    - 3.43
  - - 3.08
    - 3.43
  - - 2.45
    - 3.08
  - - 1.83
    - 2.73
  - - 1.28
    - 2.73
  - - 1.15
    - 2.95
limits:
  max_steps: 500
perception:
  detector: nanodet
