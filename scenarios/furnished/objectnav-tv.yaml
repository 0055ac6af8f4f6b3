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
# Measured, kept as the record of a real detector failure the harness does not yet survive:
# NanoDet finds the TV from 2-3 m (0.42-0.44) but not from the 0.6-0.9 m the offline planner
# approaches to (0.21 at 1.5 m, under its 0.25 threshold): each arrival finds nothing, the
# hypothesis is dropped as vanished, and the episode runs out of steps.
# When the planner or the detector gets better this test fails: update the expectation.
expect:
  success: false
  failure_category: step_budget
