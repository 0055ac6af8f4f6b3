// Prompt flow: navigation planning — update progress first, then one offered action.
// Follows the paper's prompt excerpt; the heuristic planner reads `state`, an MLLM reads
// `text` and `images`. Both come from one planner state, h.state(memory) (the harness's
// typed view, engine/episode/planner_state.rs), so what the text says and what the offline
// planner decides from cannot drift apart.
fn build(h, memory) {
    let s = h.state(memory);
    let task = s.task;

    // Stable first (task, instructions), then what changes every step, so a provider's
    // prompt cache covers the prefix; the host puts history images between `text` and
    // `tail` and the labelled current views last.
    let text = "Task: " + task_line(task) + "\n";
    text += "\nProgress update: review all TODO items by their stable todo_id. Keep at most one item active. " +
        "Mark an item completed only when supported by a concrete observed result and its evidence ids " +
        "(the ids in the image labels, such as ob-000001, or a tool result id); give a reason for any blocked item. " +
        "Revisit earlier items when later subgoals have already been completed. You may also edit the list: " +
        "{\"op\": \"add\", \"after\": \"todo-2\", \"text\": \"...\"} inserts a pending item, " +
        "{\"op\": \"remove\", \"todo_id\": \"todo-3\", \"reason\": \"...\"} drops one that no longer applies, " +
        "{\"op\": \"rewrite\", \"todo_id\": \"todo-3\", \"text\": \"...\"} rewords one. Completed items stay as they are.\n" +
        "Action selection: update progress first, then select one offered action by its id. Set stop to true " +
        "when the endpoint has been reached; pending TODOs do not prevent a stop request.\n" +
        "Reply with JSON only: {\"progress_analysis\": \"what the views show about each TODO\", " +
        "\"todo_updates\": [{\"todo_id\": \"todo-1\", \"status\": \"completed\", " +
        "\"result\": \"...\", \"evidence_ids\": [\"ob-000001\"]}], \"reasoning_todo\": \"why these updates\", " +
        "\"place_summary\": \"one line describing this place\", \"reasoning_action\": \"why this action\", " +
        "\"action\": \"<offered action id>\", \"stop\": false}\n";
    // Pictures beyond the current views; the offline planner reads none (map mode off).
    if h.map_image_mode() != "off" {
        text += "To see a past view again, call recall as the action: {\"action\": {\"tool\": \"recall\", " +
            "\"args\": {\"observation_id\": \"ob-000001\"}}} (or {\"place_id\": ...} / {\"entity_id\": ...} for " +
            "the best view of a place or entity); it comes back as an image in the next prompt.\n";
    }

    let tail = "Step " + s.steps + " of " + h.max_steps() + ".\n";
    // Maps that climb steps keep one map per floor: say which one this is.
    if s.floor != () && (s.floor.changes > 0 || s.stairs != ()) {
        tail += "You are on " + s.floor.label + "; floors walked: " + s.floor.known_z_m.len() +
            ". Stairs seen: " + (if s.stairs == () { 0 } else { s.stairs.len() }) +
            " (offered as take stairs-i).\n";
    }
    tail += "\nTODO list (address items by todo_id, not position):\n";
    for t in s.todos {
        tail += "- " + t.todo_id + " [" + t.status + "] " + t.text;
        if t.result != () { tail += " — result: " + t.result; }
        tail += "\n";
    }
    let refused = h.todo_rejections();
    if refused.len() > 0 {
        tail += "\nYour last TODO updates that were refused (fix them or leave them):\n";
        for r in refused {
            let who = if r.todo_id != () { r.todo_id } else { "entry " + r.index };
            tail += "- " + who + ": " + r.code + " — " + r.reason + "\n";
        }
    }
    if memory.text != () && memory.text != "" {
        tail += "\nRetrieved memory:\n" + memory.text + "\n";
    }
    if s.last_feedback != () {
        tail += "\nLast tool feedback: " + h.lean_json(s.last_feedback) + "\n";
    }
    if s.not_targets.len() > 0 {
        tail += "\nObjects already checked and refused as not the target (do not go back to them):\n";
        for n in s.not_targets {
            tail += "- a " + n.query + " look-alike at (" + round2(n.position[0]) + ", " +
                round2(n.position[1]) + "), step " + n.step + "\n";
        }
    }
    if s.vanished.len() > 0 {
        tail += "\nTarget hypotheses approached and not found again on arrival (boxes seen there again are likely false detections):\n";
        for v in s.vanished {
            tail += "- a " + v.query + " at (" + round2(v.position[0]) + ", " +
                round2(v.position[1]) + "), step " + v.step + "\n";
        }
    }
    let failures = h.failures();
    if failures.len() > 0 {
        tail += "\nRecent failures:\n";
        for f in failures { tail += "- " + f.event_id + " " + f.kind + ": " + f.detail + "\n"; }
    }
    tail += "\nAvailable actions:\n";
    let actions = [];
    for a in s.offered {
        tail += "- \"" + a.id + "\": " + a.description + "\n";
        actions.push(a.id);
    }
    tail += "\nCurrent views (labelled images follow):\n";
    for v in s.views { tail += "- " + v.observation_id + " (" + v.view + ")\n"; }

    let images = [];
    for v in s.views { images.push(v.observation_id); }
    let map = h.map_image();
    if map != () {
        tail += "\nMap image [" + map.observation_id + "] (labelled ids: " + map.labels.len() + ") follows the views.\n";
        images.push(#{ observation_id: map.observation_id, caption: map.caption });
    }
    for r in h.recalled_views() {
        tail += "Recalled view [" + r.observation_id + "] (" + r.view + ", step " + r.step + ") follows.\n";
        images.push(#{ observation_id: r.observation_id, caption: r.caption });
    }

    #{
        role: "plan",
        system: "You are the planner of an embodied navigation agent. The harness validates every proposal before it runs and only stops on evidence.",
        text: text,
        tail: tail,
        images: images,
        actions: actions,              // the ids a reply's action is one of (strict schema enum)
        history: true,                 // the host adds forward-view history for an MLLM
        state: s                       // what the offline planner reads
    }
}

fn task_line(task) {
    if task.instruction != () && task.target != () {
        return task.instruction + " Then find a " + task.target + ".";
    }
    if task.instruction != () { return task.instruction; }
    "Find a " + task.target + "."
}

fn round2(x) { (x * 100.0).round() / 100.0 }
