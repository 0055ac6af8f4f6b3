//! Taking views by turning in place: the work of observe, observe_panorama, and of the
//! fresh views backtrack and request_stop take.

use serde_json::json;

use crate::harness::{Harness, HarnessError};
use crate::state::{Action, ViewLabel};
use crate::tool_api::{Feedback, ToolName};

/// Which headings an observation covers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ViewSet {
    Forward,
    Four,
    Panorama,
}

impl ViewSet {
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "forward" | "one" => Some(Self::Forward),
            "four" | "4" => Some(Self::Four),
            "panorama" | "pano" | "twelve" => Some(Self::Panorama),
            _ => None,
        }
    }
}

/// Take views at relative headings by turning in place. Every 30-degree turn is an
/// environment step and the agent ends facing where it started.
pub fn observe_views(h: &mut Harness, set: ViewSet) -> Result<Feedback, HarnessError> {
    let tool = if set == ViewSet::Panorama {
        ToolName::ObservePanorama
    } else {
        ToolName::Observe
    }
    .as_str();
    let start_pose = h.pose();
    let turns_per_view = match set {
        ViewSet::Forward => 0,
        ViewSet::Four => (90.0 / h.cfg().sim.turn_deg).round() as u32,
        ViewSet::Panorama => 1,
    };
    let labels: Vec<ViewLabel> = match set {
        ViewSet::Forward => vec![ViewLabel::Forward],
        ViewSet::Four => vec![
            ViewLabel::Forward,
            ViewLabel::Left,
            ViewLabel::Behind,
            ViewLabel::Right,
        ],
        ViewSet::Panorama => (0..12).map(ViewLabel::Pano).collect(),
    };
    let needed = turns_per_view * labels.len() as u32;
    if needed > h.budget_left() {
        return Ok(Feedback::failed(
            tool,
            "step_budget",
            format!("{needed} rotation steps needed, {} left", h.budget_left()),
        ));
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
    let mut fb = Feedback::ok(tool)
        .with("views", json!(views))
        .with("observation_ids", json!(ids))
        .with("explored_cells", h.map().explored_cells())
        .steps(h.steps() - steps_before);
    for id in &ids {
        fb = fb.evidence(id.clone());
    }
    Ok(fb)
}
