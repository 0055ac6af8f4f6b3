name: gen-s0-h012-rxr
description: Generated house 12 (2 rooms). RXR instruction (76 words), 16 reference waypoints, geodesic 6.65 m.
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
    - 3.9
    - 5.0
  - name: kitchen
    type: kitchen
    min:
    - 3.9
    - 0.0
    max:
    - 6.5
    - 5.0
  doors:
  - between:
    - living room
    - kitchen
    at:
    - 3.9
    - 3.6
    width: 0.9
  objects:
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 1.8
    - 4.45
    yaw: 180.0
    color:
    - 0.32
    - 0.37
    - 0.59
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 0.25
    - 0.95
    yaw: 90.0
    color:
    - 0.05
    - 0.03
    - 0.06
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 2.8
    - 2.05
    yaw: 90.0
    color:
    - 0.56
    - 0.23
    - 0.19
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 3.6
    - 0.3
    yaw: 0.0
    color:
    - 0.16
    - 0.51
    - 0.23
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 6.1
    - 1.9
    yaw: -90.0
    color:
    - 0.78
    - 0.68
    - 0.69
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 6.05
    - 4.5
    yaw: -90.0
    color:
    - 0.88
    - 0.93
    - 0.85
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 4.25
    - 1.85
    yaw: 90.0
    color:
    - 0.78
    - 0.85
    - 0.84
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 5.3
    - 1.65
    yaw: 90.0
    color:
    - 0.5
    - 0.26
    - 0.17
  - category: cabinet
    shape: box
    size:
    - 1.0
    - 0.45
    - 1.9
    at:
    - 4.95
    - 0.3
    yaw: 0.0
    color:
    - 0.59
    - 0.51
    - 0.35
  furniture: library
agent:
  start:
    at:
    - 1.4
    - 1.45
    yaw: 120.0
task:
  kind: instruction
  instruction: You are starting in the living room. Turn around and walk over to the plant and stand next to it for a moment. From there, head towards the doorway that leads out of this room. Go through the doorway into the kitchen and turn right; you will pass the sink on your right. Keep walking through the kitchen until you reach the counter, then stop right next to it. That is the end of the route.
  goal:
  - 5.7
  - 0.7
  reference_path:
  - - 1.4
    - 1.45
  - - 2.03
    - 1.18
  - - 2.65
    - 0.9
  - - 3.28
    - 0.63
  - - 3.33
    - 1.2
  - - 3.38
    - 1.78
  - - 3.48
    - 2.29
  - - 3.58
    - 2.81
  - - 3.68
    - 3.33
  - - 4.13
    - 3.33
  - - 4.4
    - 2.78
  - - 4.68
    - 2.23
  - - 4.8
    - 1.75
  - - 4.93
    - 1.28
  - - 5.3
    - 0.98
  - - 5.7
    - 0.7
limits:
  max_steps: 500
perception:
  detector: nanodet
