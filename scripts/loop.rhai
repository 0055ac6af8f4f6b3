// The decision loop of the paper's Algorithm 1, one decision per call.
// The engine calls init(h) once, then decide(h) until the harness state is terminal.
// Every h.* call goes through the engine, which records it and enforces the invariants:
// a proposal reaches dispatch only through validate (a checked proposal runs once, against
// the state it was checked on), update applies only what dispatch returned, and STOP exists
// only in request_stop.

fn init(h) {
    let context = h.prompt("init", #{});
    let reply = h.plan("init", context);
    h.init_todos(reply);
}

fn decide(h) {
    if h.observation_stale() {
        h.invoke("observe", #{});           // config.observe.views: novel unless set
    }
    h.record_event();                        // event memory
    h.consolidate_graph();                   // ST graph
    let goal = h.active_subgoal();           // progress memory
    let memory = h.retrieve(goal);           // retrieval set R_t
    let context = h.prompt("plan", memory);  // prompt flow (scripts/prompts/plan.rhai)
    // Near the step cap the harness asks for the stop itself; it is checked like any other.
    let proposal = if h.budget_auto_stop() {
        #{ todo_updates: [], action: "request_stop", stop: true }
    } else {
        h.plan("plan", context)              // LLM, heuristic.rhai or replay: same JSON
    };
    if type_of(proposal) == "map" && proposal.stop == true {
        // Stop verification (prompts/verify.rhai): identify and localise before asking.
        let verify = h.plan("verify", h.prompt("verify", memory));
        if verify.decision == "STOP" {
            proposal.bbox_2d = verify.bbox_2d;
            proposal.target_view = verify.target_view;
        } else {
            proposal = #{ todo_updates: proposal.todo_updates, action: "observe", stop: false };
        }
    }
    h.update_progress(proposal);             // TODO updates first (paper: progress before acting)
    let checked = h.validate(proposal);      // reason-coded accept / reject
    let feedback = h.dispatch(checked);      // tool call through the registry
    h.update(feedback);                      // state, memory, graph, failure annotations
}
