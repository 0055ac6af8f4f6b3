# yaml-language-server: $schema=../scenario.schema.json
# Two navigations in a row fail (injected: the executor finds no way through, as at the
# end of a blind corridor). With the ST graph on, the agent does not keep proposing frontiers
# from the dead end: it returns (`backtrack`) to a remembered place without failures — the
# branch point — and explores from there; the chair in the kitchen is still found.
name: dead-end-backtrack
description: After navigations fail in a row the agent backtracks to a remembered place and still finds the target.
world:
  rooms:
    - {name: living room, type: living_room, min: [0, 0], max: [5, 4]}
    - {name: kitchen, type: kitchen, min: [5, 0], max: [9, 4]}
  doors:
    - {between: [living room, kitchen], at: [5, 2], width: 0.9}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [7.5, 3.0], color: [0.6, 0.3, 0.1]}
    - {category: plant, shape: cylinder, radius: 0.2, height: 0.8, at: [1, 3.5], color: [0.1, 0.6, 0.2]}
agent:
  start: {at: [1.0, 1.0], yaw: 180}
task: {kind: objectnav, target: chair}
faults:
  - {tool: navigate_to, call: 2, inject: unreachable}
  - {tool: navigate_to, call: 3, inject: unreachable}
expect:
  success: true
  events:
    - {kind: unreachable}
    - {kind: backtracked, reason: arrived}
    - {kind: stop_accepted}
