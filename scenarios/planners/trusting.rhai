// A planner that trusts its own approach, as the MLLM of the paper's HM3D-OVON 1297 case
// did: once an approach has arrived it asks to stop on whatever box the next grounding
// gives, near or far. Scenarios use it to show the harness refusing such a stop on fresh
// evidence (the offline planner checks that the box is the point it approached). After a
// refusal it steps back a metre, grounds again and approaches what it sees.

fn plan(role, ctx) {
    if role == "init" { return #{ todos: [] }; }
    if role == "ground" { return #{ target_view: (), bbox_2d: [] }; }
    if role == "recover" { return #{ action: "observe", reason: "look again after a failure" }; }
    let s = ctx.state;
    let g = s.grounding;
    let fresh = g != () && g.fresh;
    if role == "verify" {
        if fresh {
            return #{ analysis: "grounded on the fresh view", decision: "STOP",
                      target_view: g.view, bbox_2d: g.bbox_2d };
        }
        return #{ analysis: "nothing grounded", decision: "CONTINUE", target_view: (), bbox_2d: [] };
    }
    let last = if s.last_feedback == () { "" } else { s.last_feedback.tool };
    if last == "request_stop" && s.last_feedback.status != "ok" {
        return act("navigate_to", #{ direction: "behind", distance_m: 1.0 });
    }
    if last != "ground_target" { return act("ground_target", #{ query: s.task.target }); }
    if fresh && arrived(s) {
        return #{ todo_updates: [], action: "request_stop", stop: true,
                  bbox_2d: g.bbox_2d, target_view: g.view };
    }
    if fresh && g.projected_xy != () {
        return act("navigate_to", #{ target: g.projected_xy, standoff_m: 0.6 });
    }
    if s.frontiers.len() > 0 { return act("navigate_to", #{ frontier: s.frontiers[0].index }); }
    act("observe", #{ views: "four" })
}

fn act(tool, args) { #{ todo_updates: [], action: #{ tool: tool, args: args }, stop: false } }

// The latest approach arrived and no stop was asked for since.
fn arrived(s) {
    let n = s.recent.len();
    for i in 0..n {
        let f = s.recent[n - 1 - i];
        if f.tool == "request_stop" { return false; }
        if f.tool == "navigate_to" {
            return f.feedback.status == "ok" && f.feedback.measurements.standoff_m != ();
        }
    }
    false
}
