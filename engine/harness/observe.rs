use serde_json::json;

use super::core::{Harness, HarnessError};
use crate::graph::PlaceObservation;
use crate::memory::PanoramaRecord;
use crate::state::{Action, ViewLabel};
use crate::tools::Feedback;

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

impl Harness {
    /// Take views at relative headings by turning in place. Every 30-degree turn is an
    /// environment step and the agent ends facing where it started.
    pub fn observe_views(&mut self, set: ViewSet) -> Result<Feedback, HarnessError> {
        let tool = if set == ViewSet::Panorama { "observe_panorama" } else { "observe" };
        let start_pose = self.pose;
        let turns_per_view = match set {
            ViewSet::Forward => 0,
            ViewSet::Four => (90.0 / self.cfg.sim.turn_deg).round() as u32,
            ViewSet::Panorama => 1,
        };
        let labels: Vec<ViewLabel> = match set {
            ViewSet::Forward => vec![ViewLabel::Forward],
            ViewSet::Four => vec![ViewLabel::Forward, ViewLabel::Left, ViewLabel::Behind, ViewLabel::Right],
            ViewSet::Panorama => (0..12).map(ViewLabel::Pano).collect(),
        };
        let needed = turns_per_view * labels.len() as u32;
        if needed > self.budget_left() {
            return Ok(Feedback::failed(tool, "step_budget", format!("{needed} rotation steps needed, {} left", self.budget_left())));
        }
        let steps_before = self.steps;
        let mut ids = Vec::new();
        for (i, label) in labels.iter().enumerate() {
            if i > 0 {
                for _ in 0..turns_per_view {
                    self.env_step(Action::TurnLeft, true)?;
                }
            }
            let obs = self.capture(*label, start_pose, true)?;
            ids.push(obs.id);
        }
        if turns_per_view > 0 {
            for _ in 0..turns_per_view {
                self.env_step(Action::TurnLeft, true)?;
            }
        }
        self.latest_views = ids.clone();
        self.latest_views_pose = Some(self.pose);
        self.record.observation_ids.extend(ids.iter().cloned());
        if let Some(first) = ids.first() {
            self.working.set_current_observation(first);
        }
        if set != ViewSet::Forward && self.switches.memory {
            self.working.push_panorama(PanoramaRecord { observation_ids: ids.clone(), pose: start_pose, step: self.steps });
        }
        let views: Vec<String> = labels.iter().map(|l| l.name()).collect();
        let mut fb = Feedback::ok(tool)
            .with("views", json!(views))
            .with("observation_ids", json!(ids))
            .with("explored_cells", self.map.explored_cells())
            .steps(self.steps - steps_before);
        for id in &ids {
            fb = fb.evidence(id.clone());
        }
        Ok(fb)
    }

    /// Event memory: the current observation enters working memory (RecordEvent).
    pub fn record_observation_event(&mut self) {
        if let Some(first) = self.latest_views.first().cloned() {
            self.working.set_current_observation(&first);
        }
    }

    /// ConsolidateGraph: the current place plus the entities grounded since last time.
    pub fn consolidate_graph(&mut self) -> Result<Option<String>, HarnessError> {
        if !self.switches.graph {
            self.pending_entities.clear();
            return Ok(None);
        }
        let Some(obs_id) = self.latest_views.first().cloned() else { return Ok(None) };
        let mut tokens: Vec<String> = Vec::new();
        for e in &self.pending_entities {
            tokens.push(e.category.clone());
            tokens.extend(e.aliases.iter().cloned());
        }
        let place = PlaceObservation { observation_id: obs_id, position: self.pose.xy(), step: self.steps, tokens };
        let entities = std::mem::take(&mut self.pending_entities);
        let result = self.graph.consolidate(&place, &entities)?;
        if let Some(g) = self.last_grounding.as_mut() {
            if g.entity_id.is_none() {
                g.entity_id = result.entity_ids.first().cloned();
            }
        }
        self.current_place = Some(result.place_id.clone());
        Ok(Some(result.place_id))
    }
}
