//! Taking views by turning in place: the work of observe, observe_panorama, and of the
//! fresh views backtrack and request_stop take.

use serde_json::json;

use super::view_plan::{NovelPlan, plan_novel};
use crate::harness::{Harness, HarnessError};
use crate::state::{Action, ViewLabel};
use crate::tool_api::{Feedback, ToolName};

/// The four views of a set, in the order they are listed.
const SET_ORDER: [ViewLabel; 4] = [
    ViewLabel::Forward,
    ViewLabel::Left,
    ViewLabel::Behind,
    ViewLabel::Right,
];

/// Which headings an observation covers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ViewSet {
    Forward,
    Four,
    /// The forward view and the side views that would show something new
    /// (engine/tools/view_plan.rs).
    Novel,
    Panorama,
}

impl ViewSet {
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "forward" | "one" => Some(Self::Forward),
            "four" | "4" => Some(Self::Four),
            "novel" => Some(Self::Novel),
            "panorama" | "pano" | "twelve" => Some(Self::Panorama),
            _ => None,
        }
    }
}

/// Take views at relative headings by turning in place. Every 30-degree turn is an
/// environment step. A fixed set ends facing where it started; a novel set ends facing its
/// last view.
pub fn observe_views(h: &mut Harness, set: ViewSet) -> Result<Feedback, HarnessError> {
    if set == ViewSet::Novel {
        return observe_novel(h);
    }
    let tool = if set == ViewSet::Panorama {
        ToolName::ObservePanorama
    } else {
        ToolName::Observe
    }
    .as_str();
    let start_pose = h.pose();
    let turns_per_view = match set {
        ViewSet::Forward => 0,
        ViewSet::Four | ViewSet::Novel => (90.0 / h.cfg().sim.turn_deg).round() as u32,
        ViewSet::Panorama => 1,
    };
    let labels: Vec<ViewLabel> = match set {
        ViewSet::Forward => vec![ViewLabel::Forward],
        ViewSet::Four | ViewSet::Novel => SET_ORDER.to_vec(),
        ViewSet::Panorama => (0..12).map(ViewLabel::Pano).collect(),
    };
    let needed = turns_per_view * labels.len() as u32;
    if needed > h.budget_left() {
        return Ok(short_of_budget(h, tool, needed));
    }
    let steps_before = h.steps();
    let mut ids = Vec::new();
    for (i, label) in labels.iter().enumerate() {
        if i > 0 {
            for _ in 0..turns_per_view {
                h.env_step(Action::TurnLeft, true)?;
            }
        }
        let obs = h.capture(*label, start_pose, true)?;
        ids.push(obs.id);
    }
    for _ in 0..turns_per_view {
        h.env_step(Action::TurnLeft, true)?;
    }
    h.views_taken(&ids, start_pose, set != ViewSet::Forward);
    let views: Vec<String> = labels.iter().map(|l| l.name()).collect();
    Ok(taken(h, tool, &views, &ids, steps_before))
}

/// The forward view and the side views worth their turns, relative to the reference heading
/// (where the agent faced when it arrived here), or on a second look the views the current
/// set lacks; the agent ends facing the last one taken.
fn observe_novel(h: &mut Harness) -> Result<Feedback, HarnessError> {
    let tool = ToolName::Observe.as_str();
    let plan: NovelPlan = plan_novel(h);
    if plan.turns() > h.budget_left() {
        return Ok(short_of_budget(h, tool, plan.turns()));
    }
    let steps_before = h.steps();
    let mut taken_views = plan.kept.clone();
    for v in &plan.views {
        let action = if v.turns > 0 {
            Action::TurnLeft
        } else {
            Action::TurnRight
        };
        for _ in 0..v.turns.unsigned_abs() {
            h.env_step(action, true)?;
        }
        let obs = h.capture(v.label, plan.reference, true)?;
        taken_views.push((v.label, obs.id));
    }
    // The current views are listed forward first, then left, behind, right, whatever order
    // they were taken in (consumers read the first as the forward view).
    taken_views.sort_by_key(|(label, _)| SET_ORDER.iter().position(|l| l == label));
    let (labels, ids): (Vec<ViewLabel>, Vec<String>) = taken_views.into_iter().unzip();
    h.views_taken(&ids, plan.reference, ids.len() > 1);
    let views: Vec<String> = labels.iter().map(|l| l.name()).collect();
    let mut fb = taken(h, tool, &views, &ids, steps_before);
    if !plan.kept.is_empty() {
        let kept: Vec<&String> = plan.kept.iter().map(|(_, id)| id).collect();
        fb = fb.with("kept_observation_ids", json!(kept));
    }
    if !plan.sides.is_empty() {
        let sides: serde_json::Map<String, serde_json::Value> = plan
            .sides
            .iter()
            .map(|s| {
                (
                    s.label.name(),
                    json!({
                        "cells": s.novelty.cells,
                        "unseen_cells": s.novelty.unseen,
                        "target_in_view": s.target_in_view,
                        "taken": s.taken,
                    }),
                )
            })
            .collect();
        fb = fb.with("side_views", serde_json::Value::Object(sides));
    }
    Ok(fb)
}

fn short_of_budget(h: &Harness, tool: &str, needed: u32) -> Feedback {
    Feedback::failed(
        tool,
        "step_budget",
        format!("{needed} rotation steps needed, {} left", h.budget_left()),
    )
}

fn taken(h: &Harness, tool: &str, views: &[String], ids: &[String], steps_before: u32) -> Feedback {
    let mut fb = Feedback::ok(tool)
        .with("views", json!(views))
        .with("observation_ids", json!(ids))
        .with("explored_cells", h.map().explored_cells())
        .steps(h.steps() - steps_before);
    for id in ids {
        fb = fb.evidence(id.clone());
    }
    fb
}
