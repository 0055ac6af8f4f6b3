name: gen-s0-2f-h008-rxr
description: 'Generated two-storey house 8 (4 rooms on floor 0, 3 on floor 1; a straight stair of 16 steps of 0.175 m in the hallway). Same floor: floor 0 (ground floor). RXR instruction (90 words), 23 reference waypoints, geodesic 6.39 m.'
world:
  wall:
    height: 2.5
    thickness: 0.1
    color:
    - 0.85
    - 0.85
    - 0.8
  storeys:
  - z: 0.0
  - z: 2.8
  stairs:
  - storey: 0
    shape: straight
    at:
    - 5.45
    - 5.75
    yaw: 180.0
    width: 1.0
    steps: 16
    tread: 0.25
  rooms:
  - name: hallway
    type: hallway
    min:
    - 0.0
    - 3.5
    max:
    - 9.6
    - 6.4
  - name: living room
    type: living_room
    min:
    - 0.0
    - 0.0
    max:
    - 3.4
    - 3.5
  - name: bathroom
    type: bathroom
    min:
    - 3.4
    - 0.0
    max:
    - 6.2
    - 3.5
  - name: kitchen
    type: kitchen
    min:
    - 6.2
    - 0.0
    max:
    - 9.6
    - 3.5
  - name: bathroom 2
    type: bathroom
    min:
    - 0.0
    - 0.0
    max:
    - 5.7
    - 3.3
    storey: 1
  - name: bedroom
    type: bedroom
    min:
    - 5.7
    - 0.0
    max:
    - 9.6
    - 6.4
    storey: 1
  - name: landing
    type: hallway
    min:
    - 0.0
    - 3.3
    max:
    - 5.7
    - 6.4
    storey: 1
  doors:
  - between:
    - hallway
    - bathroom
    at:
    - 4.65
    - 3.5
    width: 0.9
  - between:
    - living room
    - bathroom
    at:
    - 3.4
    - 1.8
    width: 0.9
  - between:
    - hallway
    - kitchen
    at:
    - 7.8
    - 3.5
    width: 0.9
  - between:
    - bathroom
    - kitchen
    at:
    - 6.2
    - 1.15
    width: 0.9
  - between:
    - bathroom 2
    - landing
    at:
    - 2.45
    - 3.3
    width: 0.9
  - between:
    - bathroom 2
    - bedroom
    at:
    - 5.7
    - 2.2
    width: 0.9
  objects:
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 3.8
    yaw: 0.0
    color:
    - 0.19
    - 0.52
    - 0.2
  - category: shelf
    shape: box
    size:
    - 0.9
    - 0.3
    - 1.8
    at:
    - 0.25
    - 5.8
    yaw: 90.0
    color:
    - 0.59
    - 0.31
    - 0.17
  - category: sofa
    shape: box
    size:
    - 2.0
    - 0.9
    - 0.85
    at:
    - 1.15
    - 0.55
    yaw: 0.0
    color:
    - 0.32
    - 0.39
    - 0.56
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 1.95
    - 3.25
    yaw: 180.0
    color:
    - 0.12
    - 0.06
    - 0.06
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 1.05
    - 2.1
    yaw: 90.0
    color:
    - 0.64
    - 0.21
    - 0.16
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 3.1
    - 3.2
    yaw: 0.0
    color:
    - 0.16
    - 0.56
    - 0.18
  - category: lamp
    shape: cylinder
    radius: 0.15
    height: 1.6
    at:
    - 3.15
    - 0.25
    yaw: 0.0
    color:
    - 0.91
    - 0.85
    - 0.65
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 4.6
    - 0.4
    yaw: 0.0
    color:
    - 0.92
    - 0.91
    - 0.91
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 5.9
    - 2.55
    yaw: -90.0
    color:
    - 0.85
    - 0.89
    - 0.86
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 9.2
    - 2.4
    yaw: -90.0
    color:
    - 0.72
    - 0.75
    - 0.67
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 9.15
    - 0.6
    yaw: -90.0
    color:
    - 0.94
    - 0.92
    - 0.93
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 8.0
    - 0.35
    yaw: 0.0
    color:
    - 0.76
    - 0.78
    - 0.87
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 7.95
    - 2.15
    yaw: 90.0
    color:
    - 0.53
    - 0.3
    - 0.2
  - category: plant
    shape: cylinder
    radius: 0.18
    height: 0.7
    at:
    - 6.45
    - 3.25
    yaw: 0.0
    color:
    - 0.16
    - 0.55
    - 0.21
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 3.05
    - 0.4
    yaw: 0.0
    color:
    - 0.94
    - 0.91
    - 0.87
    storey: 1
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 0.3
    - 1.15
    yaw: 90.0
    color:
    - 0.83
    - 0.87
    - 0.93
    storey: 1
  - category: bathtub
    shape: box
    size:
    - 1.7
    - 0.75
    - 0.55
    at:
    - 4.45
    - 0.45
    yaw: 0.0
    color:
    - 0.95
    - 0.94
    - 0.93
    storey: 1
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 0.1
    - 2.45
    yaw: 90.0
    color:
    - 0.72
    - 0.85
    - 0.88
    storey: 1
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 8.25
    - 5.3
    yaw: 180.0
    color:
    - 0.8
    - 0.71
    - 0.88
    storey: 1
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 6.65
    - 6.0
    yaw: 180.0
    color:
    - 0.59
    - 0.4
    - 0.19
    storey: 1
  - category: mirror
    shape: box
    size:
    - 0.6
    - 0.06
    - 1.6
    at:
    - 9.5
    - 5.9
    yaw: -90.0
    color:
    - 0.78
    - 0.87
    - 0.93
    storey: 1
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 8.35
    - 2.8
    yaw: 0.0
    color:
    - 0.35
    - 0.48
    - 0.61
    storey: 1
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 9.3
    - 0.3
    yaw: 0.0
    color:
    - 0.15
    - 0.51
    - 0.25
    storey: 1
  - category: tv
    shape: box
    size:
    - 1.0
    - 0.3
    - 1.0
    at:
    - 9.35
    - 1.8
    yaw: -90.0
    color:
    - 0.05
    - 0.11
    - 0.14
    storey: 1
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 5.4
    - 3.6
    yaw: 0.0
    color:
    - 0.18
    - 0.57
    - 0.17
    storey: 1
  - category: shelf
    shape: box
    size:
    - 0.9
    - 0.3
    - 1.8
    at:
    - 0.25
    - 3.9
    yaw: 90.0
    color:
    - 0.59
    - 0.4
    - 0.16
    storey: 1
agent:
  start:
    at:
    - 7.65
    - 5.25
    yaw: -180.0
task:
  kind: instruction
  instruction: You are starting in the hallway of the house. Walk over to the brown shelf and stand next to it for a moment. From there, head towards the doorway that leads out of this room. Go through the doorway into the bathroom and turn right. Go through the doorway into the living room and turn right; you will pass the black tv on your left. Keep walking through the living room until you reach the green plant, then stop right next to it. That is the end of the route.
  goal:
  - 2.95
  - 2.8
  goal_z: 0.0
  reference_path:
  - - 7.65
    - 5.25
  - - 7.06
    - 5.21
  - - 6.46
    - 5.16
  - - 5.87
    - 5.12
  - - 5.28
    - 5.08
  - - 4.62
    - 5.08
  - - 3.96
    - 5.08
  - - 3.3
    - 5.08
  - - 2.64
    - 5.08
  - - 1.98
    - 5.08
  - - 1.33
    - 5.08
  - - 0.63
    - 5.23
  - - 1.25
    - 4.98
  - - 1.88
    - 4.73
  - - 2.5
    - 4.48
  - - 3.13
    - 4.23
  - - 3.75
    - 3.98
  - - 4.38
    - 3.73
  - - 4.38
    - 3.28
  - - 3.98
    - 2.68
  - - 3.58
    - 2.08
  - - 3.18
    - 2.08
  - - 2.95
    - 2.8
limits:
  max_steps: 500
config:
  map:
    climb_steps: true
