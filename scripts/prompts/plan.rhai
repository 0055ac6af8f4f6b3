// Prompt flow: navigation planning — update progress first, then one offered action.
// Follows the paper's prompt excerpt; the heuristic planner reads `state`, an MLLM reads
// `text` and `images`.
fn build(h, memory) {
    let task = h.task();
    let todos = h.todos();
    let offered = h.offered_actions();
    let views = h.latest_views();
    let feedback = h.last_feedback();
    let grounding = h.last_grounding();

    let text = "Task: " + task_line(task) + "\n";
    text += "Step " + h.steps() + " of " + h.max_steps() + ".\n";
    text += "\nTODO list (address items by todo_id, not position):\n";
    for t in todos {
        text += "- " + t.todo_id + " [" + t.status + "] " + t.text;
        if t.result != () { text += " — result: " + t.result; }
        text += "\n";
    }
    text += "\nCurrent views:\n";
    for v in views { text += "- " + v.observation_id + " (" + v.view + ")\n"; }
    if memory.text != () && memory.text != "" {
        text += "\nRetrieved memory:\n" + memory.text + "\n";
    }
    if feedback != () {
        text += "\nLast tool feedback: " + feedback.to_json() + "\n";
    }
    let failures = h.failures();
    if failures.len() > 0 {
        text += "\nRecent failures:\n";
        for f in failures { text += "- " + f.event_id + " " + f.kind + ": " + f.detail + "\n"; }
    }
    text += "\nAvailable actions:\n";
    for a in offered { text += "- \"" + a.id + "\": " + a.description + "\n"; }
    text += "\nProgress update: review all TODO items by their stable todo_id. Keep at most one item active. " +
        "Mark an item completed only when supported by a concrete observed result and its evidence ids " +
        "(observation ids such as ob-000001); give a reason for any blocked item. Revisit earlier items when " +
        "later subgoals have already been completed.\n" +
        "Action selection: update progress first, then select one offered action by its id. Set stop to true " +
        "when the endpoint has been reached; pending TODOs do not prevent a stop request.\n" +
        "Reply with JSON only: {\"todo_updates\": [{\"todo_id\": \"todo-1\", \"status\": \"completed\", " +
        "\"result\": \"...\", \"evidence_ids\": [\"ob-000001\"]}], \"action\": \"<offered action id>\", \"stop\": false}";

    let images = [];
    for v in views { images.push(v.observation_id); }

    #{
        role: "plan",
        system: "You are the planner of an embodied navigation agent. The harness validates every proposal before it runs and only stops on evidence.",
        text: text,
        images: images,
        state: #{
            task: task,
            pose: h.pose(),
            steps: h.steps(),
            budget_left: h.budget_left(),
            todos: todos,
            active: h.active_subgoal(),
            offered: offered,
            frontiers: h.frontiers(),
            grounding: grounding,
            target: h.target_hypothesis(),
            last_feedback: feedback,
            recent: h.recent_feedback(),
            views: views,
            places: memory.place_ids,
            decision: h.decision()
        }
    }
}

fn task_line(task) {
    if task.instruction != () && task.target != () {
        return task.instruction + " Then find a " + task.target + ".";
    }
    if task.instruction != () { return task.instruction; }
    "Find a " + task.target + "."
}
