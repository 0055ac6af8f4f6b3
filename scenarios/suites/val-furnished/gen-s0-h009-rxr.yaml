name: gen-s0-h009-rxr
description: Generated house 9 (5 rooms). RXR instruction (94 words), 17 reference waypoints, geodesic 7.95 m.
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
    - 4.0
    - 3.6
  - name: living room
    type: living_room
    min:
    - 4.0
    - 0.0
    max:
    - 9.5
    - 3.5
  - name: bathroom
    type: bathroom
    min:
    - 4.0
    - 3.5
    max:
    - 6.6
    - 8.0
  - name: office
    type: office
    min:
    - 6.6
    - 3.5
    max:
    - 9.5
    - 8.0
  - name: kitchen
    type: kitchen
    min:
    - 0.0
    - 3.6
    max:
    - 4.0
    - 8.0
  doors:
  - between:
    - living room
    - office
    at:
    - 8.4
    - 3.5
    width: 0.9
  - between:
    - living room
    - bathroom
    at:
    - 5.3
    - 3.5
    width: 0.9
  - between:
    - bedroom
    - kitchen
    at:
    - 2.15
    - 3.6
    width: 0.9
  - between:
    - bedroom
    - living room
    at:
    - 4.0
    - 2.35
    width: 0.9
  - between:
    - bathroom
    - kitchen
    at:
    - 4.0
    - 6.15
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
    - 1.25
    yaw: 90.0
    color:
    - 0.72
    - 0.71
    - 0.87
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 1.45
    - 0.1
    yaw: 0.0
    color:
    - 0.71
    - 0.86
    - 0.94
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 8.95
    - 1.15
    yaw: -90.0
    color:
    - 0.34
    - 0.44
    - 0.57
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 6.3
    - 0.25
    yaw: 0.0
    color:
    - 0.1
    - 0.05
    - 0.09
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 4.3
    - 0.3
    yaw: 0.0
    color:
    - 0.18
    - 0.53
    - 0.15
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 6.2
    - 5.85
    yaw: -90.0
    color:
    - 0.92
    - 0.89
    - 0.88
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 5.8
    - 7.7
    yaw: 180.0
    color:
    - 0.82
    - 0.9
    - 0.92
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 4.1
    - 4.5
    yaw: 90.0
    color:
    - 0.71
    - 0.86
    - 0.87
  - category: plant
    shape: cylinder
    radius: 0.15
    height: 0.6
    at:
    - 4.25
    - 7.75
    yaw: 0.0
    color:
    - 0.14
    - 0.52
    - 0.23
  - category: desk
    shape: box
    size:
    - 1.4
    - 0.7
    - 0.75
    at:
    - 9.05
    - 6.2
    yaw: -90.0
    color:
    - 0.51
    - 0.38
    - 0.2
  - category: chair
    shape: box
    size:
    - 0.5
    - 0.5
    - 1.0
    at:
    - 7.9
    - 5.35
    yaw: 90.0
    color:
    - 0.12
    - 0.18
    - 0.21
  - category: shelf
    shape: box
    size:
    - 1.0
    - 0.35
    - 1.9
    at:
    - 8.7
    - 7.75
    yaw: 180.0
    color:
    - 0.52
    - 0.37
    - 0.18
  - category: cabinet
    shape: box
    size:
    - 0.8
    - 0.5
    - 1.2
    at:
    - 7.4
    - 7.65
    yaw: 180.0
    color:
    - 0.45
    - 0.51
    - 0.57
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 7.75
    - 6.35
    yaw: 0.0
    color:
    - 0.39
    - 0.43
    - 0.31
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 1.65
    - 7.6
    yaw: 180.0
    color:
    - 0.76
    - 0.71
    - 0.73
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 0.45
    - 4.45
    yaw: 90.0
    color:
    - 0.9
    - 0.89
    - 0.94
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 0.35
    - 6.05
    yaw: 90.0
    color:
    - 0.8
    - 0.87
    - 0.84
  - category: table
    shape: box
    size:
    - 1.2
    - 0.8
    - 0.5
    at:
    - 1.9
    - 5.25
    yaw: 0.0
    color:
    - 0.51
    - 0.34
    - 0.18
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 2.3
    - 6.2
    yaw: 0.0
    color:
    - 0.51
    - 0.32
    - 0.19
  furniture: library
agent:
  start:
    at:
    - 6.85
    - 0.8
    yaw: 0.0
task:
  kind: instruction
  instruction: You are starting in the living room. Turn left and walk over to the sofa and stand next to it for a moment. From there, head towards the doorway that leads out of this room. Go through the doorway into the bedroom and continue straight; you will pass the bed on your left. Go through the doorway into the kitchen and continue straight; you will pass the table on your right. Keep walking through the kitchen until you reach the sink, then stop right next to it. That is the end of the route.
  goal:
  - 0.75
  - 5.55
  reference_path:
  - - 6.85
    - 0.8
  - - 7.33
    - 1.29
  - - 7.8
    - 1.78
  - - 8.28
    - 2.28
  - - 7.54
    - 2.33
  - - 6.8
    - 2.39
  - - 6.07
    - 2.45
  - - 5.33
    - 2.5
  - - 4.6
    - 2.56
  - - 3.86
    - 2.62
  - - 3.13
    - 2.68
  - - 2.66
    - 3.17
  - - 2.19
    - 3.66
  - - 1.72
    - 4.14
  - - 1.25
    - 4.64
  - - 0.78
    - 5.13
  - - 0.75
    - 5.55
limits:
  max_steps: 500
perception:
  detector: nanodet
