// Prompt flow: ObjectNav stop verification — identify and localise (paper prompt excerpt).
fn build(h, memory) {
    let task = h.task();
    let views = h.latest_views();
    let target = if task.target != () { task.target } else { "the instruction endpoint" };
    // The scale the harness reads this model's boxes in (planner option bbox_scale).
    let scale = if h.bbox_scale("verify") == "pixels" { "in pixels of the image" } else { "on a normalized [0,1000] scale" };
    let text = "Target category: " + target + ".\n" +
        "Verification: confirm that the target is clearly visible and belongs to the requested category; " +
        "reject look-alikes. Do not estimate distance from RGB; the depth tool measures it.\n" +
        "Localization: if confident, select the clearest view and return a tight box around the object itself " +
        scale + ". Otherwise return CONTINUE, a null view, and an empty box.\n" +
        "Reply with JSON only: {\"analysis\": \"...\", \"decision\": \"STOP\" | \"CONTINUE\", " +
        "\"target_view\": \"forward\" | null, \"bbox_2d\": [x1, y1, x2, y2]}";
    let images = [];
    for v in views { images.push(v.observation_id); }
    #{
        role: "verify",
        system: "You verify stop requests of an embodied navigation agent.",
        text: text,
        images: images,
        state: h.state(memory)         // the planner state, as for plan
    }
}
