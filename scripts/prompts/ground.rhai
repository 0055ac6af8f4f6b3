// Prompt flow: grounding — a subgoal to a view and an image region.
fn build(h, memory) {
    let goal = h.active_subgoal();
    let views = h.latest_views();
    // The scale the harness reads this model's boxes in (planner option bbox_scale).
    let scale = if h.bbox_scale("ground") == "pixels" { "in pixels of the image" } else { "on a 0..1000 scale" };
    let text = "Subgoal: " + goal.text + "\nFind the region of the current views that the subgoal refers to. " +
        "Reply with JSON only: {\"target_view\": \"forward\" | \"left\" | \"behind\" | \"right\" | null, " +
        "\"bbox_2d\": [x1, y1, x2, y2] " + scale + ", or []}";
    let images = [];
    for v in views { images.push(v.observation_id); }
    #{ role: "ground", system: "You ground navigation subgoals in images.", text: text, images: images,
       state: #{ goal: goal, views: views } }
}
