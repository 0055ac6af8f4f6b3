//! What the agent is aiming at: the last grounding on a view, the navigation target and the
//! path the executor plans toward it.

/// The last grounding result: a target on a view, with its projected world point.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Grounding {
    pub query: String,
    pub observation_id: String,
    pub view: String,
    pub box_px: [f64; 4],
    pub bbox_2d: [f64; 4],
    pub anchor_px: [u32; 2],
    pub score: f64,
    pub depth_m: Option<f64>,
    pub projected_xy: Option<[f64; 2]>,
    pub entity_id: Option<String>,
    pub step: u32,
}

#[derive(Debug, Clone, Default)]
pub struct Targets {
    grounding: Option<Grounding>,
    nav_target: Option<[f64; 2]>,
    /// The point the last navigation was aimed at (e.g. the grounded object), before standoff.
    nav_requested: Option<[f64; 2]>,
    past_targets: Vec<[f64; 2]>,
    planned_path: Vec<[f64; 2]>,
}

impl Targets {
    pub fn grounding(&self) -> Option<&Grounding> {
        self.grounding.as_ref()
    }
    pub fn nav_target(&self) -> Option<[f64; 2]> {
        self.nav_target
    }
    pub fn nav_requested(&self) -> Option<[f64; 2]> {
        self.nav_requested
    }
    pub fn past_targets(&self) -> &[[f64; 2]] {
        &self.past_targets
    }
    pub fn planned_path(&self) -> &[[f64; 2]] {
        &self.planned_path
    }

    pub fn set_grounding(&mut self, g: Grounding) {
        self.grounding = Some(g);
    }

    /// The entity a grounding consolidated into, once the graph knows it.
    pub fn set_grounding_entity_if_unset(&mut self, entity_id: Option<&String>) {
        if let Some(g) = self.grounding.as_mut()
            && g.entity_id.is_none()
        {
            g.entity_id = entity_id.cloned();
        }
    }

    /// A new navigation goal; the previous one joins the past targets (drawn on the map).
    pub fn aim(&mut self, goal_xy: [f64; 2], requested_xy: [f64; 2]) {
        self.past_targets.extend(self.nav_target.take());
        self.nav_target = Some(goal_xy);
        self.nav_requested = Some(requested_xy);
    }

    pub fn set_planned_path(&mut self, path: &[[f64; 2]]) {
        self.planned_path = path.to_vec();
    }
}
