# yaml-language-server: $schema=../scenario.schema.json
# A furnished house and the real detector: the tv (a Sweet Home 3D model NanoDet knows)
# is in the next room, through the door on the right; the stop is verified on a close-up.
name: furnished-objectnav-tv
description: Find the tv in the next room of a furnished house, with NanoDet on the pixels.
world:
  furniture: library
  rooms:
    - {name: hall, type: hallway, min: [0, 0], max: [5, 4]}
    - {name: room, type: living_room, min: [5, 0], max: [9, 4]}
  doors:
    - {between: [hall, room], at: [5, 2], width: 0.9}
  objects:
    - {category: tv, model: BlendSwap-CC-0/led_tv, at: [8.6, 2.0], yaw: -90}
    - {category: lamp, shape: cylinder, radius: 0.15, height: 1.6, at: [0.4, 3.6]}
    - {category: shelf, shape: box, size: [1.0, 0.35, 1.8], at: [2.5, 3.7], yaw: 180}
agent:
  start: {at: [1.0, 1.0], yaw: 0}
task:
  kind: objectnav
  target: tv
limits: {max_steps: 500}
planner: {kind: heuristic}
perception: {profile: clean, detector: nanodet}
expect:
  success: true
