//! The staircases the agent's map has seen, as the planner is offered them: each one's far
//! end (engine/geometry/stair_ends.rs), where the executor can take the agent.

use super::core::Harness;
use super::floors::STAIRS_RISE_M;
use crate::geometry::{StairEnd, disk_free};

/// Fewer cells past the rise than this are no staircase (a tread is ~20 x 5 cells).
const MIN_STAIR_CELLS: usize = 20;
/// End-band points tried for reachability, farthest first.
const END_TRIES: usize = 3;

impl Harness {
    /// Reachable staircase ends of the active map, largest first; empty unless the map
    /// climbs steps. Each end's `xy` is the point of its band farthest from the agent where
    /// the agent fits and the executor plans a route: going down, the band runs on over the
    /// flight the camera cannot see, and its far point is where the next view comes from.
    pub fn stairs(&self) -> Vec<StairEnd> {
        let pose = self.pose();
        // Asked by the planner state, the offered actions and the target check each decision.
        let key = (
            self.map().revision(),
            self.map().spec().global_cell(pose.xy()),
        );
        if let Some((k, list)) = self.stairs_cache.borrow().as_ref()
            && *k == key
        {
            return list.clone();
        }
        let radius = self.cfg().sim.agent_radius_m;
        let mut out = Vec::new();
        for mut end in self
            .map()
            .stair_ends(STAIRS_RISE_M, MIN_STAIR_CELLS, pose.xy())
        {
            let mut band = std::mem::take(&mut end.band);
            band.sort_by(|a, b| pose.dist_to(*b).total_cmp(&pose.dist_to(*a)));
            let pick = band
                .into_iter()
                .filter(|p| disk_free(self.map(), *p, radius))
                .take(END_TRIES)
                .find(|p| self.reachable_on_map(pose, *p));
            if let Some(xy) = pick {
                end.xy = xy;
                out.push(end);
            }
        }
        *self.stairs_cache.borrow_mut() = Some((key, out.clone()));
        out
    }
}
