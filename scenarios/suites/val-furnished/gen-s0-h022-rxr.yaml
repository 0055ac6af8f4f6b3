name: gen-s0-h022-rxr
description: Generated house 22 (3 rooms). RXR instruction (95 words), 11 reference waypoints, geodesic 5.38 m.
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
    - 4.1
    - 3.7
  - name: living room
    type: living_room
    min:
    - 4.1
    - 0.0
    max:
    - 6.7
    - 6.3
  - name: kitchen
    type: kitchen
    min:
    - 0.0
    - 3.7
    max:
    - 4.1
    - 6.3
  doors:
  - between:
    - bedroom
    - kitchen
    at:
    - 1.8
    - 3.7
    width: 0.9
  - between:
    - bedroom
    - living room
    at:
    - 4.1
    - 1.3
    width: 0.9
  - between:
    - living room
    - kitchen
    at:
    - 4.1
    - 5.0
    width: 0.9
  objects:
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.65
    - 1.1
    yaw: 0.0
    color:
    - 0.72
    - 0.73
    - 0.89
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 0.4
    - 3.6
    yaw: 180.0
    color:
    - 0.78
    - 0.9
    - 0.9
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 3.9
    - 3.5
    yaw: 0.0
    color:
    - 0.93
    - 0.91
    - 0.74
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 0.3
    yaw: 0.0
    color:
    - 0.13
    - 0.53
    - 0.21
  - category: tv
    shape: box
    size:
    - 1.0
    - 0.3
    - 1.0
    at:
    - 0.25
    - 2.0
    yaw: 90.0
    color:
    - 0.09
    - 0.05
    - 0.1
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 6.15
    - 4.5
    yaw: -90.0
    color:
    - 0.32
    - 0.43
    - 0.54
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 5.55
    - 0.25
    yaw: 0.0
    color:
    - 0.07
    - 0.08
    - 0.11
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 5.65
    - 2.45
    yaw: 0.0
    color:
    - 0.62
    - 0.22
    - 0.19
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 6.45
    - 6.05
    yaw: 0.0
    color:
    - 0.9
    - 0.81
    - 0.6
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.8
    at:
    - 5.45
    - 6.05
    yaw: 180.0
    color:
    - 0.52
    - 0.34
    - 0.22
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 0.4
    - 5.15
    yaw: 90.0
    color:
    - 0.75
    - 0.71
    - 0.71
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 2.25
    - 5.85
    yaw: 180.0
    color:
    - 0.95
    - 0.96
    - 0.86
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 1.3
    - 5.1
    yaw: 0.0
    color:
    - 0.51
    - 0.34
    - 0.18
  - category: stool
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 2.05
    - 5.0
    yaw: 0.0
    color:
    - 0.34
    - 0.3
    - 0.31
  furniture: library
agent:
  start:
    at:
    - 0.25
    - 3.2
    yaw: 120.0
task:
  kind: instruction
  instruction: You are starting in the bedroom. Turn around and walk over to the bed and stand next to it for a moment. From there, head towards the doorway that leads out of this room. Go through the doorway into the kitchen and continue straight; you will pass the stool on your left. Go through the doorway into the living room and continue straight; you will pass the sofa on your right. Keep walking through the living room until you reach the shelf, then stop right next to it. That is the end of the route.
  goal:
  - 4.95
  - 5.65
  reference_path:
  - - 0.25
    - 3.2
  - - 0.57
    - 2.58
  - - 0.73
    - 2.23
  - - 1.19
    - 2.79
  - - 1.66
    - 3.36
  - - 2.13
    - 3.93
  - - 2.72
    - 4.19
  - - 3.33
    - 4.46
  - - 3.93
    - 4.73
  - - 4.43
    - 5.18
  - - 4.95
    - 5.65
limits:
  max_steps: 500
perception:
  detector: nanodet
