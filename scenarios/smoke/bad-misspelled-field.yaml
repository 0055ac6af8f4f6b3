# EXPECTED TO FAIL TO LOAD: `task.targte` is a misspelling of `task.target`.
# tests/scenario_load.rs asserts the loader reports this file, line 17, column 3, the field
# path `task.targte` and the valid field names. Every other scenario named bad-* is skipped
# by the "all scenarios load" test for the same reason.
name: bad-misspelled-field
description: Same as objectnav-in-view, with a typo in the task.
world:
  rooms:
    - {name: living room, type: living_room, min: [0, 0], max: [6, 5]}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [3.5, 2.5], color: [0.6, 0.3, 0.1]}
agent:
  start: {at: [1.0, 2.5], yaw: 0}
task:
  kind: objectnav
  # the typo:
  targte: chair
