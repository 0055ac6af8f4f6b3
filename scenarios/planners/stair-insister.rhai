// A planner that insists on climbing a flight its map shows no way up: after one look
// around it asks to walk onto a tread of the flight at `target` below, and
// once refused it asks to stop. Scenarios use it to show a step too high refused with its
// reason.

fn plan(role, ctx) {
    if role == "init" { return #{ todos: [] }; }
    if role == "ground" { return #{ target_view: (), bbox_2d: [] }; }
    if role == "verify" { return #{ analysis: "giving up", decision: "STOP", target_view: (), bbox_2d: [] }; }
    if role == "recover" { return #{ action: "observe", reason: "look again after a failure" }; }
    let s = ctx.state;
    let fb = s.last_feedback;
    let last = if fb == () { "" } else { fb.tool };
    if last == "" { return act("observe", #{ views: "four" }); }
    if last == "navigate_to" { return #{ todo_updates: [], action: "request_stop", stop: true }; }
    // A tread (1.05 m up) of the steep flight of scenarios/storeys/steep-stairs-refused.yaml.
    act("navigate_to", #{ target: [1.6, 0.65] })
}

fn act(tool, args) { #{ todo_updates: [], action: #{ tool: tool, args: args }, stop: false } }
