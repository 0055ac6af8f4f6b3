//! What the agent is aiming at: the last grounding on a view, the navigation target and the
//! path the executor plans toward it, and the target hypotheses an approach arrived at but
//! did not find again (inconsistent grounding, remembered so they are not approached again).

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
    /// The box lies where an earlier approach arrived and found nothing.
    pub vanished_before: bool,
}

/// A hypothesis of `query` at `position` that an approach arrived at, after which grounding
/// from there found nothing (a hallucination vanishing close up, or a target the detector
/// misses from close by: either way, walking there again gives the same answer).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Vanished {
    pub query: String,
    pub position: [f64; 2],
    pub step: u32,
}

/// Whether a point of `query` at `xy` is the remembered object of `mark_query` at
/// `mark_xy`: the same query within `radius_m` (the object seen again from elsewhere).
pub fn same_object(
    mark_query: &str,
    mark_xy: [f64; 2],
    query: &str,
    xy: [f64; 2],
    radius_m: f64,
) -> bool {
    mark_query == query && (mark_xy[0] - xy[0]).hypot(mark_xy[1] - xy[1]) <= radius_m
}

#[derive(Debug, Clone, Default)]
pub struct Targets {
    grounding: Option<Grounding>,
    nav_target: Option<[f64; 2]>,
    /// The point the last navigation was aimed at (e.g. the grounded object), before standoff.
    nav_requested: Option<[f64; 2]>,
    /// The height of the floor that point is on, metres.
    nav_requested_z: f64,
    past_targets: Vec<[f64; 2]>,
    planned_path: Vec<[f64; 2]>,
    /// The point the last navigation approached and arrived at (until the agent moves again).
    approached: Option<[f64; 2]>,
    vanished: Vec<Vanished>,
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
    /// [`Self::nav_requested`] with the height of its floor.
    pub fn nav_requested_at(&self) -> Option<([f64; 2], f64)> {
        self.nav_requested.map(|xy| (xy, self.nav_requested_z))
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

    /// A new navigation goal, on the floor at height `floor_z_m`; the previous one joins the
    /// past targets (drawn on the map).
    pub fn aim(&mut self, goal_xy: [f64; 2], requested_xy: [f64; 2], floor_z_m: f64) {
        self.past_targets.extend(self.nav_target.take());
        self.nav_target = Some(goal_xy);
        self.nav_requested = Some(requested_xy);
        self.nav_requested_z = floor_z_m;
        self.approached = None;
    }

    /// An approach (a point with a standoff) arrived near `requested_xy`.
    pub fn arrived_at(&mut self, requested_xy: [f64; 2]) {
        self.approached = Some(requested_xy);
    }

    /// The agent moved without approaching anything (say a backtrack).
    pub fn moved_away(&mut self) {
        self.approached = None;
    }

    /// The approached point, once: the first grounding after the arrival judges it.
    pub fn take_approached(&mut self) -> Option<[f64; 2]> {
        self.approached.take()
    }

    /// Remember a vanished hypothesis; false when one within `radius_m` is known already.
    pub fn remember_vanished(&mut self, v: Vanished, radius_m: f64) -> bool {
        if self.vanished_near(&v.query, v.position, radius_m).is_some() {
            return false;
        }
        self.vanished.push(v);
        true
    }

    pub fn vanished(&self) -> &[Vanished] {
        &self.vanished
    }

    /// The vanished hypothesis of `query` within `radius_m` of `xy`, if any.
    pub fn vanished_near(&self, query: &str, xy: [f64; 2], radius_m: f64) -> Option<&Vanished> {
        self.vanished
            .iter()
            .find(|v| same_object(&v.query, v.position, query, xy, radius_m))
    }

    pub fn set_planned_path(&mut self, path: &[[f64; 2]]) {
        self.planned_path = path.to_vec();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vanished(x: f64, y: f64) -> Vanished {
        Vanished {
            query: "sofa".into(),
            position: [x, y],
            step: 10,
        }
    }

    #[test]
    fn an_approach_is_judged_by_the_first_grounding_after_it_and_forgotten_on_the_next_move() {
        let mut t = Targets::default();
        t.aim([1.0, 0.0], [1.5, 0.0], 0.0);
        t.arrived_at([1.5, 0.0]);
        assert_eq!(t.take_approached(), Some([1.5, 0.0]));
        assert_eq!(t.take_approached(), None);
        t.arrived_at([1.5, 0.0]);
        t.aim([3.0, 0.0], [3.0, 0.0], 0.0);
        assert_eq!(t.take_approached(), None);
        t.arrived_at([1.5, 0.0]);
        t.moved_away();
        assert_eq!(t.take_approached(), None);
    }

    #[test]
    fn a_vanished_hypothesis_is_found_nearby_for_its_query_and_kept_once() {
        let mut t = Targets::default();
        assert!(t.remember_vanished(vanished(2.0, 1.0), 0.75));
        assert!(!t.remember_vanished(vanished(2.3, 1.2), 0.75));
        assert!(t.remember_vanished(vanished(4.0, 1.0), 0.75));
        assert_eq!(t.vanished().len(), 2);
        assert!(t.vanished_near("sofa", [2.2, 1.4], 0.75).is_some());
        assert!(t.vanished_near("sofa", [3.0, 1.0], 0.75).is_none());
        assert!(t.vanished_near("chair", [2.0, 1.0], 0.75).is_none());
    }
}
