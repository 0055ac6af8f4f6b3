name: gen-s0-h021-rxr
description: Generated house 21 (5 rooms). RXR instruction (112 words), 28 reference waypoints, geodesic 16.78 m.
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
    - 6.1
    - 3.2
  - name: kitchen
    type: kitchen
    min:
    - 6.1
    - 0.0
    max:
    - 10.6
    - 4.2
  - name: bedroom
    type: bedroom
    min:
    - 0.0
    - 3.2
    max:
    - 3.5
    - 6.8
  - name: bathroom
    type: bathroom
    min:
    - 3.5
    - 3.2
    max:
    - 6.1
    - 6.8
  - name: office
    type: office
    min:
    - 6.1
    - 4.2
    max:
    - 10.6
    - 6.8
  doors:
  - between:
    - kitchen
    - office
    at:
    - 9.3
    - 4.2
    width: 0.9
  - between:
    - bathroom
    - office
    at:
    - 6.1
    - 5.55
    width: 0.9
  - between:
    - living room
    - kitchen
    at:
    - 6.1
    - 1.3
    width: 0.9
  - between:
    - living room
    - bedroom
    at:
    - 1.15
    - 3.2
    width: 0.9
  objects:
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 2.05
    - 0.55
    yaw: 0.0
    color:
    - 0.36
    - 0.4
    - 0.59
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 0.25
    - 0.7
    yaw: 90.0
    color:
    - 0.09
    - 0.12
    - 0.12
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 2.95
    - 1.75
    yaw: 0.0
    color:
    - 0.61
    - 0.29
    - 0.22
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 5.8
    - 2.9
    yaw: 0.0
    color:
    - 0.16
    - 0.57
    - 0.18
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 8.9
    - 0.4
    yaw: 0.0
    color:
    - 0.77
    - 0.71
    - 0.69
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 10.15
    - 2.2
    yaw: -90.0
    color:
    - 0.94
    - 0.92
    - 0.87
  - category: table
    shape: box
    size:
    - 1.2
    - 0.8
    - 0.5
    at:
    - 8.6
    - 2.45
    yaw: 90.0
    color:
    - 0.59
    - 0.4
    - 0.19
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 7.65
    - 3.2
    yaw: 90.0
    color:
    - 0.52
    - 0.34
    - 0.19
  - category: cabinet
    shape: box
    size:
    - 1.0
    - 0.45
    - 1.9
    at:
    - 6.7
    - 3.9
    yaw: 180.0
    color:
    - 0.57
    - 0.48
    - 0.41
  - category: plant
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 10.35
    - 0.25
    yaw: 0.0
    color:
    - 0.11
    - 0.52
    - 0.23
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.95
    - 5.7
    yaw: 180.0
    color:
    - 0.79
    - 0.68
    - 0.83
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 0.4
    - 4.95
    yaw: 90.0
    color:
    - 0.58
    - 0.4
    - 0.16
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 3.4
    - 4.95
    yaw: -90.0
    color:
    - 0.76
    - 0.88
    - 0.88
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 0.2
    - 6.6
    yaw: 0.0
    color:
    - 0.97
    - 0.91
    - 0.72
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 2.35
    - 4.1
    yaw: 0.0
    color:
    - 0.26
    - 0.46
    - 0.61
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 4.2
    - 6.4
    yaw: 180.0
    color:
    - 0.87
    - 0.89
    - 0.92
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 4.85
    - 3.5
    yaw: 0.0
    color:
    - 0.86
    - 0.84
    - 0.89
  - category: desk
    shape: box
    size:
    - 1.4
    - 0.7
    - 0.75
    at:
    - 9.65
    - 6.35
    yaw: 180.0
    color:
    - 0.58
    - 0.4
    - 0.17
  - category: chair
    shape: box
    size:
    - 0.5
    - 0.5
    - 1.0
    at:
    - 7.95
    - 5.8
    yaw: 90.0
    color:
    - 0.12
    - 0.14
    - 0.22
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.9
    at:
    - 7.7
    - 6.55
    yaw: 180.0
    color:
    - 0.54
    - 0.37
    - 0.21
  furniture: library
agent:
  start:
    at:
    - 6.75
    - 5.65
    yaw: -150.0
task:
  kind: instruction
  instruction: You are starting in the office. Turn around and walk over to the shelf and stand next to it for a moment. From there, head towards the doorway that leads out of this room. Go through the doorway into the kitchen and continue straight; you will pass the table on your right. Go through the doorway into the living room and continue straight; you will pass the armchair on your left. Go through the doorway into the bedroom and turn right; you will pass the cabinet on your left. Keep walking through the bedroom until you reach the lamp, then stop right next to it. That is the end of the route.
  goal:
  - 0.35
  - 6.25
  reference_path:
  - - 6.75
    - 5.65
  - - 7.18
    - 6.13
  - - 7.38
    - 5.75
  - - 7.58
    - 5.38
  - - 8.06
    - 5.04
  - - 8.54
    - 4.71
  - - 9.03
    - 4.38
  - - 9.1
    - 3.65
  - - 9.18
    - 2.93
  - - 9.18
    - 2.33
  - - 9.18
    - 1.73
  - - 8.63
    - 1.58
  - - 7.93
    - 1.58
  - - 7.23
    - 1.58
  - - 6.53
    - 1.58
  - - 5.83
    - 1.58
  - - 5.23
    - 1.76
  - - 4.63
    - 1.95
  - - 4.03
    - 2.14
  - - 3.43
    - 2.33
  - - 2.74
    - 2.56
  - - 2.06
    - 2.79
  - - 1.38
    - 3.03
  - - 1.26
    - 3.69
  - - 1.14
    - 4.36
  - - 1.03
    - 5.03
  - - 0.83
    - 5.73
  - - 0.35
    - 6.25
limits:
  max_steps: 500
perception:
  detector: nanodet
