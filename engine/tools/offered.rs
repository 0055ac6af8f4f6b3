//! The actions the harness offers the planner this decision, named so a planner can pick
//! one by id (the prompt lists them).

use serde_json::json;

use super::registry::ToolRegistry;
use crate::harness::{Harness, stairs_direction};
use crate::state::ObserveViews;
use crate::tool_api::ToolName;
use crate::validate::OfferedAction;

/// Most frontiers and graph neighbours offered by id.
pub const OFFERED_FRONTIERS: usize = 6;
const OFFERED_NEIGHBOURS: usize = 4;

fn offer(
    id: impl Into<String>,
    tool: ToolName,
    args: serde_json::Value,
    description: impl Into<String>,
) -> OfferedAction {
    OfferedAction {
        id: id.into(),
        tool: tool.as_str().into(),
        args,
        description: description.into(),
    }
}

/// Looking around as the scenario's `config.observe.views` does it: a novel observation
/// where the agent has already looked takes all four views in 9 turns (it does not turn
/// back), a fixed one always 12.
fn observe_offer(h: &Harness) -> OfferedAction {
    match h.cfg().observe.views {
        ObserveViews::Four => offer(
            "observe",
            ToolName::Observe,
            json!({"views": "four"}),
            "look around (4 views, 12 steps)",
        ),
        ObserveViews::Novel if h.observation_stale() => offer(
            "observe",
            ToolName::Observe,
            json!({"views": "novel"}),
            "look around (forward and the side views not seen yet, up to 9 steps)",
        ),
        ObserveViews::Novel => offer(
            "observe",
            ToolName::Observe,
            json!({"views": "novel"}),
            "look around again (4 views, 9 steps)",
        ),
    }
}

/// The pixel-target form, with the first current view that has its depth: an id alone names
/// no pixel, so the planner completes it as an explicit call (engine/tools/pixel_target.rs).
fn pixel_offer(h: &Harness) -> Option<OfferedAction> {
    let (ob, frame) = h
        .views()
        .latest()
        .iter()
        .find_map(|id| h.views().frame(id).map(|f| (id, f)))?;
    let (w, ht) = (frame.width, frame.height);
    let (sw, sh) = crate::jpeg::fit_within(w, ht, h.cfg().context.image_max_side_px);
    Some(offer(
        "navigate to pixel",
        ToolName::NavigateTo,
        json!({"observation_id": ob}),
        format!(
            "walk to the floor point under a pixel of a current view: answer \"action\": {{\"tool\": \"navigate_to\", \"args\": {{\"observation_id\": \"{ob}\", \"pixel\": [u, v]}}}} with u right, v down in the view's {w} x {ht} pixels (its picture is sent at {sw} x {sh}); a pixel on a wall, without depth or outside the image is refused with what was measured"
        ),
    ))
}

pub fn offered_actions(h: &Harness, registry: &ToolRegistry) -> Vec<OfferedAction> {
    let mut out = vec![
        observe_offer(h),
        offer(
            "observe_panorama",
            ToolName::ObservePanorama,
            json!({}),
            "12-view panorama (12 steps)",
        ),
    ];
    if let Some(t) = &h.task().target {
        out.push(offer(
            "ground_target",
            ToolName::GroundTarget,
            json!({"query": t}),
            format!("look for the {t} in the current views"),
        ));
    }
    for dir in ["forward", "left", "right", "behind"] {
        out.push(offer(
            format!("navigate to {dir}"),
            ToolName::NavigateTo,
            json!({"direction": dir}),
            format!("walk about 2 m {dir} along free space"),
        ));
    }
    if let Some(pixel) = pixel_offer(h) {
        out.push(pixel);
    }
    let pose = h.pose();
    for (i, f) in h.frontiers().iter().enumerate().take(OFFERED_FRONTIERS) {
        out.push(offer(
            format!("explore frontier-{i}"),
            ToolName::NavigateTo,
            json!({"frontier": i}),
            format!(
                "explore the frontier at ({:.1}, {:.1}), {} cells, {:.1} m away{}",
                f.xy[0],
                f.xy[1],
                f.cells,
                pose.dist_to(f.xy),
                stairs_note(f.rise_m)
            ),
        ));
    }
    for (i, s) in h.stairs().iter().enumerate().take(OFFERED_FRONTIERS) {
        let dir = if s.rise_m > 0.0 { "up" } else { "down" };
        out.push(offer(
            format!("take stairs-{i}"),
            ToolName::NavigateTo,
            json!({"stairs": i}),
            format!(
                "take the stairs {dir}, on to the next floor (their end seen at ({:.1}, {:.1}), {:.1} m {}, {:.1} m away)",
                s.xy[0],
                s.xy[1],
                s.rise_m.abs(),
                if s.rise_m > 0.0 { "above this floor" } else { "below this floor" },
                pose.dist_to(s.xy)
            ),
        ));
    }
    if let Some(g) = h.targets().grounding()
        && let Some(xy) = g.projected_xy
    {
        out.push(offer(
            "approach target",
            ToolName::NavigateTo,
            json!({"target": xy, "standoff_m": 0.6}),
            format!(
                "approach the grounded {} at ({:.1}, {:.1})",
                g.query, xy[0], xy[1]
            ),
        ));
    }
    if h.switches().graph
        && let Some(here) = h.current_place()
    {
        for p in h
            .graph()
            .neighbors(here)
            .into_iter()
            .take(OFFERED_NEIGHBOURS)
        {
            let floor = h.graph().place_by_id(p).map(|pl| pl.floor);
            let text = match floor.filter(|&f| h.floors().elsewhere(f)) {
                Some(f) => format!("return to place {p} on floor {f} (by the stairs)"),
                None => format!("return to place {p}"),
            };
            out.push(offer(
                format!("backtrack {p}"),
                ToolName::Backtrack,
                json!({"place_id": p}),
                text,
            ));
        }
    }
    // User tools are offered by name when their defaults are valid arguments; any tool can
    // also be called as {tool, args}.
    for t in registry.user_tools() {
        if registry.check_args(&t.spec.name, &json!({})).is_ok() {
            out.push(OfferedAction {
                id: t.spec.name.clone(),
                tool: t.spec.name.clone(),
                args: json!({}),
                description: t.spec.description.clone(),
            });
        }
    }
    if h.map_image_mode() == crate::planner::MapImageMode::OnRequest {
        out.push(offer(
            "show_map",
            ToolName::ShowMap,
            json!({}),
            "show a labelled top-down map of the explored area in the next prompt (no steps)",
        ));
    }
    out.push(offer(
        "request_stop",
        ToolName::RequestStop,
        json!({}),
        "ask the harness to stop here (validated)",
    ));
    out
}

/// A frontier up or down a staircase says so (only maps that climb steps measure it).
fn stairs_note(rise_m: Option<f64>) -> String {
    match (stairs_direction(rise_m), rise_m) {
        (Some(dir), Some(r)) => format!(", {dir} stairs ({:.1} m from this floor)", r.abs()),
        _ => String::new(),
    }
}
