// A planner that takes one flight and comes straight back: from the start's floor it takes
// the first stairs it is offered (exploring the nearest frontier until it sees some), looks
// around on the floor it reaches, then asks to backtrack to the first place it remembers,
// which memory files under the start's floor, and stops there (after a navigate_to the
// place, which the stop check measures from). While the backtrack is
// refused (no stairs back seen yet) it explores the nearest frontier and asks again.
// Scenarios use it to show a backtrack across floors: validation plans onto the stairs, the
// run walks the flight and then drives to the place on its floor's map.

fn plan(role, ctx) {
    if role == "init" { return #{ todos: [] }; }
    if role == "ground" { return #{ target_view: (), bbox_2d: [] }; }
    // Asked only once the planner has decided to stop: back at the start.
    if role == "verify" { return #{ analysis: "back at the first place", decision: "STOP", target_view: (), bbox_2d: [] }; }
    if role == "recover" { return #{ action: "observe", reason: "look again after a failure" }; }
    let s = ctx.state;
    let fb = s.last_feedback;
    let last = if fb == () { "" } else { fb.tool };
    let home = s.floor.changes > 0 && !s.floor.on_stairs && s.floor.number == 0;
    if home && s.backtracked != () && s.backtracked.contains("pl-0001") {
        // The stop check measures from the last navigation's target: aim at the place.
        if last != "navigate_to" { return act("navigate_to", #{ place_id: "pl-0001" }); }
        return #{ todo_updates: [], action: "request_stop", stop: true };
    }
    if last == "navigate_to" || last == "" { return act("observe", #{ views: "four" }); }
    let away = s.floor.changes > 0 && !s.floor.on_stairs && s.floor.number != 0;
    if !away {
        if s.stairs != () && s.stairs.len() > 0 { return act("navigate_to", #{ stairs: s.stairs[0].index }); }
        return explore(s);
    }
    if last == "backtrack" && fb.status == "rejected" { return explore(s); }
    act("backtrack", #{ place_id: "pl-0001" })
}

fn explore(s) {
    let near = ();
    for f in s.frontiers {
        if near == () || f.dist_m < near.dist_m { near = f; }
    }
    if near == () { return act("observe", #{ views: "four" }); }
    act("navigate_to", #{ frontier: near.index })
}

fn act(tool, args) { #{ todo_updates: [], action: #{ tool: tool, args: args }, stop: false } }
