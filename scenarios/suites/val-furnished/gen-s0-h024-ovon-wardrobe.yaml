name: gen-s0-h024-ovon-wardrobe
description: 'Generated house 24 (4 rooms). Find the wardrobe (1 instance of ''cabinet''); start in the bathroom, geodesic 5.35 m; look-alikes present: refrigerator, counter.'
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
    - 5.1
    - 3.1
  - name: bathroom
    type: bathroom
    min:
    - 5.1
    - 0.0
    max:
    - 8.8
    - 2.6
  - name: kitchen
    type: kitchen
    min:
    - 5.1
    - 2.6
    max:
    - 8.8
    - 5.8
  - name: bedroom
    type: bedroom
    min:
    - 0.0
    - 3.1
    max:
    - 5.1
    - 5.8
  doors:
  - between:
    - bathroom
    - kitchen
    at:
    - 7.6
    - 2.6
    width: 0.9
  - between:
    - living room
    - bedroom
    at:
    - 2.4
    - 3.1
    width: 0.9
  - between:
    - kitchen
    - bedroom
    at:
    - 5.1
    - 4.65
    width: 0.9
  - between:
    - living room
    - bathroom
    at:
    - 5.1
    - 1.5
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
    - 1.45
    yaw: 90.0
    color:
    - 0.36
    - 0.38
    - 0.54
  - category: tv
    shape: box
    size:
    - 1.2
    - 0.3
    - 1.05
    at:
    - 2.8
    - 0.25
    yaw: 0.0
    color:
    - 0.1
    - 0.1
    - 0.1
  - category: armchair
    shape: box
    size:
    - 0.85
    - 0.85
    - 0.95
    at:
    - 2.25
    - 1.25
    yaw: 90.0
    color:
    - 0.57
    - 0.22
    - 0.2
  - category: table
    shape: box
    size:
    - 0.9
    - 0.6
    - 0.38
    at:
    - 3.65
    - 1.85
    yaw: 90.0
    color:
    - 0.51
    - 0.33
    - 0.25
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 4.8
    - 2.8
    yaw: 0.0
    color:
    - 0.13
    - 0.58
    - 0.24
  - category: toilet
    shape: box
    size:
    - 0.4
    - 0.65
    - 0.75
    at:
    - 6.3
    - 0.4
    yaw: 0.0
    color:
    - 0.9
    - 0.9
    - 0.93
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.45
    - 0.85
    at:
    - 8.5
    - 0.6
    yaw: -90.0
    color:
    - 0.85
    - 0.87
    - 0.89
  - category: counter
    shape: box
    size:
    - 2.0
    - 0.6
    - 0.9
    at:
    - 7.25
    - 5.4
    yaw: 180.0
    color:
    - 0.7
    - 0.73
    - 0.65
  - category: refrigerator
    shape: box
    size:
    - 0.75
    - 0.7
    - 1.8
    at:
    - 8.35
    - 4.45
    yaw: -90.0
    color:
    - 0.96
    - 0.88
    - 0.94
  - category: sink
    shape: box
    size:
    - 0.6
    - 0.5
    - 0.9
    at:
    - 5.95
    - 2.95
    yaw: 0.0
    color:
    - 0.77
    - 0.79
    - 0.84
  - category: table
    shape: box
    size:
    - 1.2
    - 0.8
    - 0.5
    at:
    - 6.9
    - 4.1
    yaw: 0.0
    color:
    - 0.58
    - 0.4
    - 0.19
  - category: bed
    shape: box
    size:
    - 1.4
    - 2.0
    - 0.55
    at:
    - 1.1
    - 4.9
    yaw: 90.0
    color:
    - 0.74
    - 0.67
    - 0.86
  - category: cabinet
    shape: box
    size:
    - 1.2
    - 0.6
    - 2.0
    at:
    - 3.0
    - 5.4
    yaw: 180.0
    color:
    - 0.56
    - 0.33
    - 0.19
  - category: chair
    shape: box
    size:
    - 0.45
    - 0.45
    - 0.9
    at:
    - 3.3
    - 4.3
    yaw: 0.0
    color:
    - 0.25
    - 0.48
    - 0.61
  - category: plant
    shape: cylinder
    radius: 0.2
    height: 0.9
    at:
    - 0.3
    - 3.4
    yaw: 0.0
    color:
    - 0.17
    - 0.6
    - 0.21
  furniture: library
agent:
  start:
    at:
    - 7.4
    - 1.95
    yaw: 60.0
task:
  kind: objectnav
  target: wardrobe
  aliases:
  - cabinet
limits:
  max_steps: 500
perception:
  detector: nanodet
