// Prompt flow: initialisation (instruction or target -> TODO list).
fn build(h, memory) {
    let task = h.task();
    let text = "Task: " + describe(task) + "\n" +
        "Decompose the task into an ordered TODO list of concrete subgoals (route segments, " +
        "landmarks to reach, the object to find). Reply with JSON only: " +
        "{\"todos\": [{\"text\": \"...\", \"kind\": \"route\" | \"object\"}]}";
    #{
        role: "init",
        system: "You are the task initialiser of an embodied navigation agent.",
        text: text,
        images: [],
        state: h.state()               // the planner state (no retrieval set yet)
    }
}

fn describe(task) {
    if task.instruction != () && task.target != () {
        return task.instruction + " Then find a " + task.target + ".";
    }
    if task.instruction != () { return task.instruction; }
    "Find a " + task.target + "."
}
