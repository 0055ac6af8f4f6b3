name: gen-s0-h017-rxr
description: Generated house 17 (3 rooms). RXR instruction (94 words), 11 reference waypoints, geodesic 4.69 m.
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
    - 3.1
    - 5.8
  - name: bedroom
    type: bedroom
    min:
    - 3.1
    - 0.0
    max:
    - 6.4
    - 3.2
  - name: kitchen
    type: kitchen
    min:
    - 3.1
    - 3.2
    max:
    - 6.4
    - 5.8
  doors:
  - between:
    - living room
    - kitchen
    at:
    - 3.1
    - 4.25
    width: 0.9
  - between:
    - living room
    - bedroom
    at:
    - 3.1
    - 1.6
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
    - 2.85
    yaw: 90.0
    color:
    - 0.35
    - 0.44
    - 0.53
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 0.25
    - 4.75
    yaw: 90.0
    color:
    - 0.07
    - 0.05
    - 0.08
  - category: table
    shape: box
    size:
    - 0.9
    - 0.6
    - 0.38
    at:
    - 1.6
    - 2.3
    yaw: 90.0
    color:
    - 0.5
    - 0.39
    - 0.19
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 2.8
    - 0.3
    yaw: 0.0
    color:
    - 0.12
    - 0.52
    - 0.19
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 0.25
    - 0.25
    yaw: 0.0
    color:
    - 0.86
    - 0.88
    - 0.62
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 4.95
    - 1.1
    yaw: 0.0
    color:
    - 0.74
    - 0.66
    - 0.82
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 5.25
    - 2.8
    yaw: 180.0
    color:
    - 0.56
    - 0.39
    - 0.18
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 6.2
    - 0.2
    yaw: 0.0
    color:
    - 0.95
    - 0.85
    - 0.71
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 4.9
    - 5.4
    yaw: 180.0
    color:
    - 0.79
    - 0.67
    - 0.66
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 5.95
    - 3.95
    yaw: -90.0
    color:
    - 0.89
    - 0.88
    - 0.91
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 4.45
    - 4.55
    yaw: 90.0
    color:
    - 0.51
    - 0.32
    - 0.18
  - category: plant
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 3.35
    - 5.55
    yaw: 0.0
    color:
    - 0.13
    - 0.57
    - 0.18
  furniture: library
agent:
  start:
    at:
    - 4.0
    - 2.3
    yaw: -60.0
task:
  kind: instruction
  instruction: You are starting in the bedroom. Turn left and walk over to the cabinet and stand next to it for a moment. From there, head towards the doorway that leads out of this room. Go through the doorway into the living room and turn right; you will pass the table on your left. Go through the doorway into the kitchen and continue straight; you will pass the counter on your right. Keep walking through the kitchen until you reach the plant, then stop right next to it. That is the end of the route.
  goal:
  - 3.45
  - 5.15
  reference_path:
  - - 4.0
    - 2.3
  - - 4.43
    - 2.38
  - - 4.08
    - 2.23
  - - 3.68
    - 2.05
  - - 3.28
    - 1.88
  - - 2.88
    - 1.88
  - - 2.88
    - 2.61
  - - 2.88
    - 3.34
  - - 2.88
    - 4.08
  - - 3.38
    - 4.63
  - - 3.45
    - 5.15
limits:
  max_steps: 500
perception:
  detector: nanodet
