# yaml-language-server: $schema=../scenario.schema.json
# A stair the agent cannot climb: the house of objectnav-bed-upstairs with its flight rebuilt
# as 8 risers of 0.35 m (the agent climbs at most 0.2 m, sim.max_climb_m). The map sees the
# treads but no climbable step onto them, so no staircase is offered; a planner that insists
# (stair-insister.rhai asks for the flight's middle tread) is refused with `step_too_high`
# and the height that stops it, and the bed upstairs is never reached.
name: storeys-steep-stairs-refused
description: A flight of 0.35 m risers is refused as a step too high; the bed upstairs stays out of reach.
world:
  wall: {height: 2.5}
  storeys:
    - {z: 0.0}
    - {z: 2.8}
  rooms:
    - {name: hall, type: hallway, min: [0, 0], max: [6, 4]}
    - {name: kitchen, type: kitchen, min: [6, 0], max: [10, 4]}
    - {name: landing, type: hallway, min: [0, 0], max: [6, 4], storey: 1}
    - {name: bedroom, type: bedroom, min: [6, 0], max: [10, 4], storey: 1}
  doors:
    - {between: [hall, kitchen], at: [6, 2], width: 0.9}
    - {between: [landing, bedroom], at: [6, 3], width: 0.9}
  stairs:
    - {storey: 0, shape: straight, at: [0.5, 0.65], yaw: 0, width: 1.0, steps: 8, tread: 0.5}
  objects:
    - {category: bed, shape: box, size: [2.0, 1.6, 0.6], at: [8.5, 1.2], storey: 1}
agent:
  start: {at: [1.0, 3.0], yaw: -60}
task: {kind: objectnav, target: bed}
limits: {max_steps: 300}
planner: {script: ../planners/stair-insister.rhai}
perception: {profile: clean}
config: {map: {climb_steps: true}}
expect:
  success: false
  events:
    - {kind: proposal_rejected, reason: step_too_high}
