// The offline planner (the embedded default, no API key). It answers every role with the
// same JSON an MLLM would, so its proposals go through the same validation.
//   ObjectNav: look around, ground the target, approach it, request a stop; explore frontiers
//   otherwise.
//   Instruction following: a rule-based parser turns the instruction into TODO subgoals
//   (motion, turns, rooms, landmarks), each followed and completed with evidence.

// `ctx.state` is the planner state every prompt flow hands on (h.state(), see
// engine/episode/planner_state.rs): the harness's constants (`cooldowns`) and the shared
// vocabulary (`vocabulary`, python_tools/vocabulary.json) come with it, not as copies here.
fn plan(role, ctx) {
    if role == "init" { return init_reply(ctx.state); }
    if role == "verify" { return verify_reply(ctx.state); }
    if role == "ground" { return #{ target_view: (), bbox_2d: [] }; }
    if role == "recover" { return #{ action: "observe", reason: "look again after a failure" }; }
    plan_reply(ctx.state)
}

// ---------------------------------------------------------------- init: task -> TODOs

fn init_reply(state) {
    let task = state.task;
    let todos = [];
    if task.instruction != () {
        for seg in split_instruction(task.instruction, state.vocabulary.landmarks) {
            todos.push(#{ text: seg, kind: "route" });
        }
    }
    if task.target != () {
        todos.push(#{ text: "find a " + task.target, kind: "object" });
    }
    #{ todos: todos }
}

// Split on the connectives route instructions use between segments.
fn split_instruction(text, landmarks) {
    let t = " " + text.to_lower() + " ";
    for sep in [" and then ", ", then ", " then ", ". ", "; ", ", and ", ", ", " and "] {
        t.replace(sep, "|");
    }
    t.replace(".", "");
    let out = [];
    for part in t.split("|") {
        let p = part;
        p.trim();  // Rhai trims in place
        if p.len() > 0 && asks_to_move(p, landmarks) { out.push(p); }
    }
    out
}

// Long (RxR-style) instructions narrate: "you are starting in the kitchen", "that is the end
// of the route", "stand there for a moment". Only segments that ask for motion become TODOs.
fn asks_to_move(seg, landmarks) {
    if landmark_of(seg, landmarks) != "" || stairs_of(seg) != "" { return true; }
    // "..., then stop right next to it": the stop belongs to the previous segment.
    if seg.starts_with("stop") { return false; }
    for verb in ["walk", "go ", "head", "turn", "continue", "keep", "move", "enter", "exit",
                 "leave", "pass", "through", "forward", "straight", "left", "right", "meter"] {
        if seg.contains(verb) { return true; }
    }
    false
}

// ---------------------------------------------------------------- verify

fn verify_reply(state) {
    if state.task.target == () && state.task.instruction != () && route_done(state) {
        return #{ analysis: "every route segment is done", decision: "STOP", target_view: (),
                  bbox_2d: [] };
    }
    let g = state.grounding;
    if g != () && g.fresh {
        return #{ analysis: "the " + g.query + " is grounded on the fresh " + g.view + " view",
                  decision: "STOP", target_view: g.view, bbox_2d: g.bbox_2d };
    }
    #{ analysis: "no fresh grounding of the target", decision: "CONTINUE", target_view: (), bbox_2d: [] }
}

fn route_done(state) {
    for t in state.todos {
        if t.kind == "route" && t.status != "completed" && t.status != "blocked" { return false; }
    }
    true
}

// ---------------------------------------------------------------- plan

fn plan_reply(s) {
    let active = s.active;
    if active.kind == "route" { return route_step(s, active); }
    // Every route segment is done or given up: the route ends here.
    if s.task.target == () {
        if feedback_tool(s) == "request_stop" && last_failed(s) {
            // F_progress refused the stop because the final segment was given up: take it
            // up again rather than asking from the same place until the budget ends.
            let last_route = last_route_todo(s);
            if s.last_feedback.failure.type == "stop_progress_failed" && last_route != () {
                return reply([#{ todo_id: last_route, status: "active" }], "observe");
            }
            return reply([], "observe");
        }
        return #{ todo_updates: [], action: "request_stop", stop: true };
    }
    object_step(s, s.task.target)
}

fn action(tool, args) { #{ tool: tool, args: args } }

fn reply(updates, act) { #{ todo_updates: updates, action: act, stop: false } }

fn feedback_tool(s) {
    if s.last_feedback == () { return ""; }
    s.last_feedback.tool
}

fn activate_if_pending(s) {
    let a = s.active;
    if a.todo_id != "task" && a.status == "pending" {
        return [#{ todo_id: a.todo_id, status: "active" }];
    }
    []
}

// ObjectNav policy.
fn object_step(s, target) {
    let updates = activate_if_pending(s);
    let g = s.grounding;
    let fb = s.last_feedback;
    let last = feedback_tool(s);
    // A box where an approach arrived before and found nothing is not walked to again (the
    // same walk gives the same answer); close enough, the stop check judges it.
    let have_fresh = g != () && g.fresh && g.query == target
        && (g.vanished_before != true || (g.depth_m != () && g.depth_m <= 0.9));
    // Back at a remembered place: look around first (the return observed forward only).
    if last == "backtrack" && fb.status == "ok" {
        // Revisiting with the whole house explored: the target was missed from afar, so
        // look all around (four views) rather than only where the map has not seen.
        if usable_frontiers(s) == 0 {
            return reply(updates, action("observe", #{ views: "four" }));
        }
        return reply(updates, "observe");
    }

    // A fresh grounding of the target: stop when close, else approach it. Within the
    // cooldown after a refused stop the same evidence would be refused again: get closer or
    // look from elsewhere first.
    if have_fresh && last != "request_stop" {
        let close = g.depth_m != () && g.depth_m <= 0.9;
        let arrived = last == "ground_target" && arrived_at_grounding(s, g);
        let refused = stop_refused_recently(s);
        if refused {
            // Approach once; already there (or the approach failed): look from elsewhere.
            let approached = last == "navigate_to";
            if g.projected_xy != () && !approached {
                return reply(updates, approach(s, g.projected_xy, 0.4));
            }
            return explore(s, updates);
        }
        if close || arrived {
            if s.active.todo_id != "task" {
                updates.push(#{ todo_id: s.active.todo_id, status: "completed",
                                result: "the " + target + " is in view on " + g.view,
                                evidence_ids: [g.observation_id] });
            }
            return #{ todo_updates: updates, action: "request_stop", stop: true,
                      bbox_2d: g.bbox_2d, target_view: g.view };
        }
        if g.projected_xy != () && !(last_failed(s) && feedback_tool(s) == "navigate_to") {
            return reply(updates, approach(s, g.projected_xy, 0.6));
        }
    }
    // Views are fresh but not yet searched for the target (or a stop was just refused).
    if last != "ground_target" && !(last == "navigate_to" && last_failed(s) && have_fresh) {
        return reply(updates, action("ground_target", #{ query: target }));
    }
    // A remembered hypothesis that is not in view any more: go back to it, unless looking
    // for it there kept finding nothing (the same views give the same answer: explore).
    if s.target != () && fb.measurements.found == false && last_nav_failed(s) == false
       && misses_in_recent(s, target) < 3 && !vanished_at(s, s.target.position) {
        return reply(updates, approach(s, s.target.position, 0.6));
    }
    // ST graph: another candidate grounded earlier (say before a look-alike was refused at
    // stop time): return to the place it was seen from instead of re-exploring.
    let c = graph_candidate(s, target);
    if c != () {
        return reply(updates, action("backtrack", #{ place_id: c.place_id }));
    }
    explore(s, updates)
}

// The retrieved place holding the most confident candidate of `target` that is neither
// refused as not the target nor where the agent stands, at a place with no failure
// annotated for this subgoal, and not returned to already. () without the graph.
fn graph_candidate(s, target) {
    if s.retrieved == () { return (); }
    if backtrack_refused_here(s) { return (); }
    let best = ();
    for p in s.retrieved {
        if p.failures.len() > 0 || backtracked_to(s, p.place_id) { continue; }
        if p.distance_m != () && p.distance_m < 1.0 { continue; }
        for e in p.entities {
            if e.category != target || refused(s, e) || distance(s.pose, e.position) < 1.5 {
                continue;
            }
            if best == () || e.confidence > best.confidence {
                best = #{ place_id: p.place_id, confidence: e.confidence };
            }
        }
    }
    best
}

// The entity, or one within 0.6 m of it, was refused by the stop verifier, or an approach
// to it arrived and found nothing there.
fn refused(s, e) {
    if s.not_targets != () {
        for n in s.not_targets {
            if n.entity_id == e.entity_id || distance_xy(n.position, e.position) < 0.6 { return true; }
        }
    }
    vanished_at(s, e.position)
}

// An approach arrived near `xy` before and the target was not found from there.
fn vanished_at(s, xy) {
    if s.vanished == () { return false; }
    for v in s.vanished {
        if distance_xy(v.position, xy) < 0.75 { return true; }
    }
    false
}

fn distance_xy(a, b) {
    let dx = a[0] - b[0];
    let dy = a[1] - b[1];
    (dx * dx + dy * dy).sqrt()
}

// A backtrack was refused since the agent last moved (say the place carries a failure the
// readout did not show): do not propose returning again from here.
fn backtrack_refused_here(s) {
    let n = s.recent.len();
    for i in 0..n {
        let f = s.recent[n - 1 - i];
        if f.tool != "navigate_to" && f.tool != "backtrack" { continue; }
        if moved(f) { return false; }
        if f.tool == "backtrack" && f.feedback.status != "ok" { return true; }
    }
    false
}

// Returned to this episode already (the whole episode when the state carries it; working
// memory alone forgets, and a candidate re-grounded there would draw the agent back again).
fn backtracked_to(s, place_id) {
    if s.backtracked != () { return s.backtracked.contains(place_id); }
    for f in s.recent {
        if f.tool == "backtrack" && f.feedback.measurements.place_id == place_id { return true; }
    }
    false
}

// A dead end (navigations failing in a row): go back to the most relevant remembered place
// without failures for this subgoal, the branch point to explore from. () without the graph.
fn branch_point(s) {
    if s.retrieved == () || failed_navs_since_a_move(s) < 2 { return (); }
    if backtrack_refused_here(s) { return (); }
    for p in s.retrieved {
        if p.failures.len() > 0 || backtracked_to(s, p.place_id) { continue; }
        if p.distance_m != () && p.distance_m < 1.5 { continue; }
        return p.place_id;
    }
    ()
}

// A stop was refused within the harness's cooldown (config stop.cooldown_steps): asking
// again from the same evidence is refused unmeasured.
fn stop_refused_recently(s) {
    for f in s.recent {
        if f.tool == "request_stop" && f.feedback.status != "ok"
           && s.steps - f.step < s.cooldowns.stop_steps {
            return true;
        }
    }
    false
}

// The most recent navigate_to or backtrack feedback in working memory, or ().
fn last_movement(s) {
    let n = s.recent.len();
    for i in 0..n {
        let f = s.recent[n - 1 - i];
        if f.tool == "navigate_to" || f.tool == "backtrack" { return f.feedback; }
    }
    ()
}

// How many recent groundings of `query` found nothing.
fn misses_in_recent(s, query) {
    let count = 0;
    for f in s.recent {
        if f.tool == "ground_target" && f.feedback.status == "ok"
           && f.feedback.measurements.query == query
           && f.feedback.measurements.found == false { count += 1; }
    }
    count
}

// How many of the latest feedbacks in a row are refused or failed navigations.
fn failed_navs_in_a_row(s) {
    let n = s.recent.len();
    let count = 0;
    for i in 0..n {
        let f = s.recent[n - 1 - i];
        if f.tool != "navigate_to" || f.feedback.status == "ok" { break; }
        count += 1;
    }
    count
}

// Failed or refused navigations since the last one that moved the agent (groundings and
// observations in between do not count as progress).
fn failed_navs_since_a_move(s) {
    let n = s.recent.len();
    let count = 0;
    for i in 0..n {
        let f = s.recent[n - 1 - i];
        if f.tool != "navigate_to" && f.tool != "backtrack" { continue; }
        if moved(f) { break; }
        // An ok navigation that spent no step (already at its goal) is neither.
        if f.feedback.status != "ok" { count += 1; }
    }
    count
}

// A navigation that succeeded and spent steps (one already at its goal arrives in none).
fn moved(f) {
    f.feedback.status == "ok" && f.feedback.steps_used != () && f.feedback.steps_used > 0
}

// The last navigation was an approach made for the active subgoal, it arrived, and the
// fresh grounding is the point it approached, within a metre (the anchor of a big object
// shifts as less of it is in view); another box seen from there is a new hypothesis to
// approach, not an arrival.
fn arrived_at_grounding(s, g) {
    let nav = last_movement(s);
    if nav == () || nav.tool != "navigate_to" || nav.status != "ok"
       || nav.measurements.standoff_m == () { return false; }
    let subgoal = if nav.measurements.todo_id == () { "task" } else { nav.measurements.todo_id };
    if subgoal != s.active.todo_id || g.projected_xy == () { return false; }
    distance_xy(nav.measurements.requested_xy, g.projected_xy) <= 1.0
}

// Approach a grounded point for the active subgoal (the harness checks the todo_id).
fn approach(s, xy, standoff) {
    let args = #{ target: xy, standoff_m: standoff };
    if s.active.todo_id != "task" { args.todo_id = s.active.todo_id; }
    action("navigate_to", args)
}

// The last proposal was refused or its navigation failed: do not repeat it.
fn last_failed(s) {
    s.last_feedback != () && s.last_feedback.status != "ok"
}

fn last_nav_failed(s) {
    s.last_feedback != () && s.last_feedback.tool == "navigate_to" && s.last_feedback.status != "ok"
}

fn distance(pose, xy) {
    let dx = pose.x - xy[0];
    let dy = pose.y - xy[1];
    (dx * dx + dy * dy).sqrt()
}

// What stairs to an unvisited floor are worth to an object search, in frontier cells (a
// room's frontier is 100-300 cells).
fn stairs_cells() { 150.0 }

// Frontier exploration: the largest frontier not too close, weighted by distance.
// After failed navigations the next-ranked frontier is tried, so an unreachable one is not
// proposed again and again.
fn explore(s, updates) {
    let back = branch_point(s);
    if back != () {
        return reply(updates, action("backtrack", #{ place_id: back }));
    }
    // Looking for an object, stairs to a floor not walked yet lead to a whole floor of
    // unexplored space: they rank as a frontier of at least STAIRS_CELLS cells.
    let object_search = s.task.target != () && s.active.kind != "route";
    let ranked = [];
    for f in s.frontiers {
        if f.dist_m < 0.6 { continue; }
        let cells = f.cells.to_float();
        if object_search && f.stairs != () && leads_to_new_floor(s, f.stairs) && cells < stairs_cells() {
            cells = stairs_cells();
        }
        ranked.push(#{ args: #{ frontier: f.index }, score: cells / (1.0 + f.dist_m) });
    }
    if object_search {
        for o in stair_options(s, "") {
            if leads_to_new_floor(s, o.direction) {
                ranked.push(#{ args: o.args, score: stairs_cells() / (1.0 + o.dist_m) });
            }
        }
        // A floor walked before with frontiers left ranks like one frontier of them, as far
        // away as the stairs plus the flight and back out.
        let back = unfinished_floor(s);
        if back != () {
            let cells = if back.cells > 300 { 300.0 } else { back.cells.to_float() };
            let way = back.ways[0];
            ranked.push(#{ args: way.args, score: cells / (1.0 + way.dist_m + flight_m()) });
        }
    }
    ranked.sort(|a, b| if a.score > b.score { -1 } else if a.score < b.score { 1 } else { 0 });
    // Each frontier is tried once since the agent last moved; when all failed, they are
    // out of reach from here.
    let fails = failed_navs_since_a_move(s);
    if ranked.len() > 0 && fails < ranked.len() {
        return reply(updates, action("navigate_to", ranked[fails].args));
    }

    // No frontier: walk along the widest free direction, turning away from repeated failures;
    // boxed in (the walks fail), look all around again instead of asking for free moves.
    if failed_navs_since_a_move(s) >= 2 && feedback_tool(s) != "observe" {
        return reply(updates, action("observe", #{ views: "four" }));
    }
    let dirs = ["forward", "left", "right", "behind"];
    let k = s.decision % 4;
    reply(updates, action("navigate_to", #{ direction: dirs[k] }))
}

fn usable_frontiers(s) {
    let n = 0;
    for f in s.frontiers { if f.dist_m >= 0.6 { n += 1; } }
    n
}

// Instruction following: one route segment at a time.
fn route_step(s, active) {
    let updates = activate_if_pending(s);
    let seg = active.text;
    let landmark = landmark_of(seg, s.vocabulary.landmarks);
    let fb = s.last_feedback;
    let last = feedback_tool(s);
    let final_segment = is_last_route(s, active);

    // "Go up the stairs": only a map that climbs steps (s.floor) knows stairs and floors.
    let stairs = stairs_of(seg);
    if stairs != "" && s.floor != () {
        return stairs_step(s, active, stairs, updates, final_segment);
    }

    // Landmark segments: ground the landmark, approach it, complete with the observation.
    // The final one stays active until the stop is accepted: a refused stop (a look-alike,
    // a hallucinated box) leaves it open, and the next grounding skips what was refused.
    if landmark != "" {
        let g = s.grounding;
        if final_segment && last == "request_stop" && last_failed(s) {
            return reply(updates, action("ground_target", #{ query: landmark }));
        }
        if g != () && g.fresh && g.query == landmark {
            let near = g.depth_m != () && g.depth_m <= 1.5;
            if near && final_segment {
                // Within the cooldown the same evidence is refused unmeasured: get closer
                // once, else look from elsewhere.
                if stop_refused_recently(s) {
                    if g.projected_xy != () && last != "navigate_to" {
                        return reply(updates, approach(s, g.projected_xy, 0.4));
                    }
                    return explore(s, updates);
                }
                return #{ todo_updates: updates, action: "request_stop", stop: true,
                          bbox_2d: g.bbox_2d, target_view: g.view };
            }
            if near {
                updates.push(#{ todo_id: active.todo_id, status: "completed",
                                result: "reached the " + landmark,
                                evidence_ids: [g.observation_id] });
                return reply(updates, "observe");
            }
            // The approach was refused or failed: grounding the same landmark again would
            // propose the same approach; explore instead.
            if last == "navigate_to" && last_failed(s) {
                return explore(s, updates);
            }
            if g.projected_xy != () && last != "navigate_to" {
                return reply(updates, approach(s, g.projected_xy, 0.8));
            }
        }
        if last != "ground_target" {
            return reply(updates, action("ground_target", #{ query: landmark }));
        }
        // A landmark passed on the way that cannot be found after looking around several
        // times is given up; the final one is searched for until the budget says otherwise.
        if !final_segment && misses_in_recent(s, landmark) >= 3 {
            updates.push(#{ todo_id: active.todo_id, status: "blocked",
                            reason: "the " + landmark + " was not found" });
            return reply(updates, "observe");
        }
        return explore(s, updates);
    }
    // Motion and turn segments: one executor call, completed with the arrival's evidence.
    if last == "navigate_to" && fb.status == "ok" && s.views.len() > 0 {
        let done = #{ todo_id: active.todo_id, status: "completed", result: "did: " + seg,
                      evidence_ids: [s.views[0].observation_id] };
        updates.push(done);
        if final_segment {
            return #{ todo_updates: updates, action: "request_stop", stop: true };
        }
        return reply(updates, "observe");
    }
    // A refused or failed move is not repeated: a doorway or a blocked direction is found by
    // exploring; when that fails too the segment is given up with the reason, and the route's
    // next segment (usually a landmark) re-anchors the agent.
    if last == "navigate_to" && fb.status != "ok" {
        if failed_navs_in_a_row(s) >= 2 || s.frontiers.len() == 0 {
            updates.push(#{ todo_id: active.todo_id, status: "blocked",
                            reason: "could not " + seg + ": " + fb.failure.type });
            return reply(updates, "observe");
        }
        return explore(s, updates);
    }
    if seg.contains("door") {
        return explore(s, updates);
    }
    let dir = direction_of(seg);
    let dist = distance_of(seg);
    reply(updates, action("navigate_to", #{ direction: dir, distance_m: dist }))
}

fn last_route_todo(s) {
    let id = ();
    for t in s.todos { if t.kind == "route" { id = t.todo_id; } }
    id
}

fn is_last_route(s, active) {
    let seen = false;
    let last_route = "";
    for t in s.todos { if t.kind == "route" { last_route = t.todo_id; } }
    last_route == active.todo_id && s.task.target == ()
}

fn direction_of(seg) {
    if seg.contains("left") { return "left"; }
    if seg.contains("right") { return "right"; }
    if seg.contains("turn around") || seg.contains("back") { return "behind"; }
    "forward"
}

// "walk forward 3 meters" -> 3.0; otherwise a default step along the corridor.
fn distance_of(seg) {
    let words = seg.split(" ");
    for i in 0..words.len() {
        let w = words[i];
        let n = parse_float(w);
        if n > 0.0 && n < 20.0 { return n; }
    }
    if seg.contains("corridor") || seg.contains("hallway") || seg.contains("straight") { return 4.0; }
    2.0
}

fn parse_float(w) {
    let digits = "0123456789.";
    if w.len() == 0 { return -1.0; }
    for c in w.chars() { if !digits.contains(c) { return -1.0; } }
    parse_float_checked(w)
}

fn parse_float_checked(w) {
    let v = -1.0;
    try { v = w.parse_float(); } catch { v = -1.0; }
    v
}

// The landmark a segment refers to, from the shared vocabulary's landmark names
// (`state.vocabulary.landmarks`). Whole words only ("cabinet" is not a "bin", "armchair"
// is not a "chair").
fn landmark_of(seg, words) {
    let t = " " + seg + " ";
    for p in [",", ";", ":", "."] { t.replace(p, " "); }
    let found = "";
    let pos = -1;
    for w in words {
        let i = t.index_of(" " + w + " ");
        // The last landmark named is where the segment ends ("past the sofa to the plant");
        // at the same place the longer name wins ("teddy bear" over "teddy").
        if i >= 0 && (i > pos || (i == pos && w.len() > found.len())) { found = w; pos = i; }
    }
    found
}

// ---------------------------------------------------------------- stairs

// "up", "down" or "any" when a route segment takes the stairs ("go up the stairs", "climb
// the 18 steps of the staircase"); "" otherwise.
fn stairs_of(seg) {
    if !seg.contains("stair") { return ""; }
    if seg.contains("down") || seg.contains("descend") { return "down"; }
    if seg.contains(" up") || seg.contains("upstairs") || seg.contains("climb")
       || seg.contains("ascend") { return "up"; }
    "any"
}

// A floor's rank among the floors walked (0 = lowest).
fn floor_level(floor, z) {
    let n = 0;
    for k in floor.known_z_m { if k < z - 0.5 { n += 1; } }
    n
}

// Floors up (+) or down (-) from the start once the route's stair segments up to and
// including `todo_id` are done.
fn floors_wanted(s, todo_id) {
    let off = 0;
    for t in s.todos {
        if t.kind != "route" { continue; }
        let d = stairs_of(t.text);
        if d == "up" { off += 1; }
        if d == "down" { off -= 1; }
        if t.todo_id == todo_id { break; }
    }
    off
}

// Stairs up or down (`dir`) from here lead to a floor not walked yet.
fn leads_to_new_floor(s, dir) {
    if s.floor == () { return false; }
    for k in s.floor.known_z_m {
        if dir == "up" && k > s.floor.z_m + 1.0 { return false; }
        if dir == "down" && k < s.floor.z_m - 1.0 { return false; }
    }
    true
}

// Frontier cells a floor left behind needs for a search to go back to it (a corner's
// leftovers are not worth a flight of stairs).
fn unfinished_floor_cells() { 60 }

// What taking a flight and walking out of the stairwell costs a search, metres.
fn flight_m() { 10.0 }

// The floor walked before with the most frontier cells left (at least
// unfinished_floor_cells(), and twice this floor's), and the ways onto stairs towards it,
// nearest first; () on maps that do not climb, on the stairs, when no floor has that many
// left or no stairs lead there.
fn unfinished_floor(s) {
    if s.floor == () || s.floor.on_stairs { return (); }
    let best = ();
    for p in s.floor.parked {
        if p.frontier_cells >= unfinished_floor_cells()
           && (best == () || p.frontier_cells > best.frontier_cells) { best = p; }
    }
    // Not while this floor has half as many left: a search would go back and forth.
    let here = 0;
    for f in s.frontiers { here += f.cells; }
    if best == () || best.frontier_cells < 2 * here { return (); }
    let ways = stair_options(s, if best.z_m > s.floor.z_m { "up" } else { "down" });
    if ways.len() == 0 { return (); }
    #{ cells: best.frontier_cells, ways: ways }
}

// Ways onto stairs going `want` ("up", "down"; "" either), nearest first: a staircase's far
// end seen (s.stairs) or a frontier on one.
fn stair_options(s, want) {
    let out = [];
    if s.stairs != () {
        for st in s.stairs {
            if (want != "" && st.direction != want) || st.dist_m < 0.5 { continue; }
            out.push(#{ args: #{ stairs: st.index }, dist_m: st.dist_m, direction: st.direction });
        }
    }
    for fr in s.frontiers {
        if fr.stairs == () || (want != "" && fr.stairs != want) || fr.dist_m < 0.5 { continue; }
        out.push(#{ args: #{ frontier: fr.index }, dist_m: fr.dist_m, direction: fr.stairs });
    }
    out.sort(|a, b| if a.dist_m < b.dist_m { -1 } else if a.dist_m > b.dist_m { 1 } else { 0 });
    out
}

// A stair segment: walk to the stairs' frontier in the wanted direction and on up (or down)
// until the body stands on the floor the route wants; complete it with the view from there.
fn stairs_step(s, active, dir, updates, final_segment) {
    let f = s.floor;
    let level = floor_level(f, f.z_m) - floor_level(f, f.start_z_m);
    let wanted = floors_wanted(s, active.todo_id);
    let arrived = if dir == "any" { f.changes > 0 && level != 0 } else { level == wanted };
    if !f.on_stairs && arrived {
        if s.views.len() == 0 { return reply(updates, "observe"); }
        updates.push(#{ todo_id: active.todo_id, status: "completed",
                        result: "took the stairs " + dir + " to " + f.label,
                        evidence_ids: [s.views[0].observation_id] });
        if final_segment { return #{ todo_updates: updates, action: "request_stop", stop: true }; }
        return reply(updates, "observe");
    }
    // On the stairs the way on is whichever stair frontier continues the climb; below the
    // wanted floor it is up, above it down.
    let want = if dir == "any" { "" } else if level < wanted { "up" } else { "down" };
    let ranked = stair_options(s, want);
    let fails = failed_navs_since_a_move(s);
    if fails < ranked.len() {
        let args = ranked[fails].args;
        if active.todo_id != "task" { args.todo_id = active.todo_id; }
        return reply(updates, action("navigate_to", args));
    }
    if ranked.len() > 0 && fails >= 3 {
        updates.push(#{ todo_id: active.todo_id, status: "blocked",
                        reason: "could not reach the stairs " + dir });
        return reply(updates, "observe");
    }
    // No stairs in sight: look all around once, then explore for them.
    if feedback_tool(s) != "observe" { return reply(updates, action("observe", #{ views: "four" })); }
    explore(s, updates)
}
