name: gen-s0-h003-rxr
description: Generated house 3 (2 rooms). RXR instruction (76 words), 14 reference waypoints, geodesic 6.35 m.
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
    - 6.45
    - 1.85
    yaw: 60.0
task:
  kind: instruction
  instruction: You are starting in the living room. Turn around and walk over to the shelf and stand next to it for a moment. From there, head towards the doorway that leads out of this room. Go through the doorway into the kitchen and turn left; you will pass the stool on your left. Keep walking through the kitchen until you reach the refrigerator, then stop right next to it. That is the end of the route.
  goal:
  - 0.75
  - 4.05
  reference_path:
  - - 6.45
    - 1.85
  - - 5.89
    - 1.51
  - - 5.33
    - 1.18
  - - 4.64
    - 1.18
  - - 3.96
    - 1.18
  - - 3.28
    - 1.18
  - - 3.13
    - 1.78
  - - 2.98
    - 2.38
  - - 2.83
    - 2.98
  - - 2.31
    - 3.21
  - - 1.79
    - 3.44
  - - 1.28
    - 3.68
  - - 0.83
    - 3.88
  - - 0.75
    - 4.05
limits:
  max_steps: 500
perception:
  detector: nanodet
