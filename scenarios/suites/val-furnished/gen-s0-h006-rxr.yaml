name: gen-s0-h006-rxr
description: Generated house 6 (4 rooms). RXR instruction (94 words), 17 reference waypoints, geodesic 6.18 m.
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
    - 3.1
    - 4.1
  - name: kitchen
    type: kitchen
    min:
    - 3.1
    - 0.0
    max:
    - 8.0
    - 2.6
  - name: living room
    type: living_room
    min:
    - 3.1
    - 2.6
    max:
    - 8.0
    - 6.7
  - name: bathroom
    type: bathroom
    min:
    - 0.0
    - 4.1
    max:
    - 3.1
    - 6.7
  doors:
  - between:
    - living room
    - bathroom
    at:
    - 3.1
    - 5.45
    width: 0.9
  - between:
    - bedroom
    - bathroom
    at:
    - 1.2
    - 4.1
    width: 0.9
  - between:
    - kitchen
    - living room
    at:
    - 5.65
    - 2.6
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
    - 1.65
    yaw: 90.0
    color:
    - 0.71
    - 0.71
    - 0.89
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 0.65
    - 0.1
    yaw: 0.0
    color:
    - 0.74
    - 0.84
    - 0.91
  - category: lamp
    shape: cylinder
    radius: 0.14
    height: 1.4
    at:
    - 2.9
    - 3.9
    yaw: 0.0
    color:
    - 0.95
    - 0.94
    - 0.69
  - category: tv
    shape: box
    size:
    - 1.0
    - 0.3
    - 1.0
    at:
    - 1.9
    - 0.25
    yaw: 0.0
    color:
    - 0.11
    - 0.1
    - 0.14
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 6.2
    - 0.4
    yaw: 0.0
    color:
    - 0.8
    - 0.77
    - 0.7
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 3.55
    - 0.55
    yaw: 90.0
    color:
    - 0.92
    - 0.91
    - 0.85
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 7.15
    - 2.25
    yaw: 180.0
    color:
    - 0.78
    - 0.81
    - 0.85
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 4.85
    - 1.35
    yaw: 90.0
    color:
    - 0.48
    - 0.3
    - 0.19
  - category: stool
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 5.85
    - 1.25
    yaw: 0.0
    color:
    - 0.27
    - 0.33
    - 0.35
  - category: plant
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 3.35
    - 2.35
    yaw: 0.0
    color:
    - 0.17
    - 0.54
    - 0.18
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 6.1
    - 6.15
    yaw: 180.0
    color:
    - 0.37
    - 0.36
    - 0.58
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 7.75
    - 4.1
    yaw: -90.0
    color:
    - 0.09
    - 0.04
    - 0.08
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 6.25
    - 4.55
    yaw: 0.0
    color:
    - 0.6
    - 0.27
    - 0.19
  - category: table
    shape: box
    size:
    - 0.9
    - 0.6
    - 0.38
    at:
    - 5.0
    - 4.8
    yaw: 90.0
    color:
    - 0.56
    - 0.34
    - 0.26
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 0.4
    - 5.35
    yaw: 90.0
    color:
    - 0.94
    - 0.94
    - 0.85
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 0.85
    - 6.4
    yaw: 180.0
    color:
    - 0.84
    - 0.92
    - 0.91
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 2.3
    - 6.6
    yaw: 180.0
    color:
    - 0.71
    - 0.89
    - 0.94
  furniture: library
agent:
  start:
    at:
    - 5.45
    - 2.1
    yaw: 0.0
task:
  kind: instruction
  instruction: You are starting in the kitchen. Turn around and walk over to the plant and stand next to it for a moment. From there, head towards the doorway that leads out of this room. Go through the doorway into the living room and turn left; you will pass the table on your right. Go through the doorway into the bathroom and continue straight; you will pass the sink on your right. Keep walking through the bathroom until you reach the toilet, then stop right next to it. That is the end of the route.
  goal:
  - 1.0
  - 5.2
  reference_path:
  - - 5.45
    - 2.1
  - - 4.78
    - 2.04
  - - 4.1
    - 1.98
  - - 3.43
    - 1.93
  - - 4.08
    - 2.08
  - - 4.72
    - 2.23
  - - 5.38
    - 2.38
  - - 5.38
    - 2.83
  - - 4.96
    - 3.3
  - - 4.54
    - 3.77
  - - 4.12
    - 4.24
  - - 3.7
    - 4.71
  - - 3.28
    - 5.18
  - - 2.7
    - 5.18
  - - 2.13
    - 5.18
  - - 1.55
    - 5.18
  - - 1.0
    - 5.2
limits:
  max_steps: 500
perception:
  detector: nanodet
