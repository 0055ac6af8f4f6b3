# yaml-language-server: $schema=../scenario.schema.json
# The first grounding call raises inside Python: `failed` feedback with the traceback in
# the event log, and the episode goes on to succeed.
name: python-exception
description: An exception in a Python perception tool is a recorded, recoverable failure.
world:
  rooms:
    - {name: room, type: living_room, min: [0, 0], max: [6, 5]}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [3.5, 2.5], color: [0.6, 0.3, 0.1]}
agent:
  start: {at: [1.0, 2.5], yaw: 0}
task: {kind: objectnav, target: chair}
faults:
  - {tool: ground_target, call: 1, inject: python_exception}
expect:
  success: true
  events:
    - {kind: tool_failed}
    - {kind: python_exception}
