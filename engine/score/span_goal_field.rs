//! Geodesic distance to a goal across storeys: fast marching over the world's walkable spans
//! (`gt_walkable`), so a route to another floor climbs the stairs. The multi-storey
//! counterpart of [`super::goal_field::GoalField`]; positions are `[x, y, z]`, z the feet.

use super::goal_field::GoalBox;
use crate::geometry::{SpanField, SpanId};

/// A surface this close in height to a point's z is the one the point stands on (storeys
/// are metres apart; a step is at most the max climb).
pub const STOREY_TOLERANCE_M: f64 = 0.5;

/// A goal point off every standable cell is snapped to the nearest span this close, as
/// habitat snaps a point to its navmesh.
const POINT_SNAP_M: f64 = 0.5;

/// Geodesic metres to the goal spans from every span (infinite where unreachable).
pub struct SpanGoalField {
    spans: SpanField,
    max_climb: f64,
    dist: Vec<f64>,
}

impl SpanGoalField {
    /// To goal objects: footprint boxes on the floor at height `z` (the object's storey).
    /// The world counts no cell under or against an object as standable, so the goal spans
    /// are those within the 2D field's goal area (the box grown by a cell) grown by the
    /// body's radius, and within [`STOREY_TOLERANCE_M`] of the object's floor.
    /// `None` without any goal span.
    pub fn build_objects(
        spans: SpanField,
        max_climb: f64,
        agent_radius_m: f64,
        goals: &[(GoalBox, f64)],
    ) -> Option<SpanGoalField> {
        let pad = spans.cell_m() + agent_radius_m;
        let mut seeds: Vec<SpanId> = Vec::new();
        for ((at, he), z) in goals {
            for s in 0..spans.span_slots() {
                let Some(h) = spans.surface(s) else { continue };
                let p = spans.centre(s);
                if (h - z).abs() <= STOREY_TOLERANCE_M
                    && (p[0] - at[0]).abs() <= he[0] + pad
                    && (p[1] - at[1]).abs() <= he[1] + pad
                {
                    seeds.push(s);
                }
            }
        }
        Self::march(spans, max_climb, seeds)
    }

    /// To goal points `[x, y, z]` (an instruction's endpoint): each the span nearest it.
    pub fn build_points(
        spans: SpanField,
        max_climb: f64,
        points: &[[f64; 3]],
    ) -> Option<SpanGoalField> {
        let seeds = points
            .iter()
            .filter_map(|p| spans.span_nearest(*p, POINT_SNAP_M))
            .collect();
        Self::march(spans, max_climb, seeds)
    }

    fn march(spans: SpanField, max_climb: f64, seeds: Vec<SpanId>) -> Option<SpanGoalField> {
        let dist = spans.march(&seeds, max_climb).ok()?;
        Some(SpanGoalField {
            spans,
            max_climb,
            dist,
        })
    }

    /// Metres to the goal from the span of `p`'s column nearest its z; `None` off the
    /// grid, off every surface or unreachable.
    pub fn at(&self, p: [f64; 3]) -> Option<f64> {
        let cell = self.spans.cell_of([p[0], p[1]])?;
        let s = self.spans.span_near(cell, p[2], STOREY_TOLERANCE_M)?;
        Some(self.dist[s]).filter(|d| d.is_finite())
    }

    /// [`Self::at`], or where `p` is off every surface (against a wall, in a doorway's
    /// jamb) the least of the points on the cell grid within `snap_m` of it.
    pub fn at_snapped(&self, p: [f64; 3], snap_m: f64) -> Option<f64> {
        if let Some(d) = self.at(p) {
            return Some(d);
        }
        let cell = self.spans.cell_m();
        let n = (snap_m / cell).ceil() as i32;
        let near = (-n..=n).flat_map(|i| (-n..=n).map(move |j| (i, j)));
        near.map(|(i, j)| [f64::from(i) * cell, f64::from(j) * cell])
            .filter(|o| o[0].hypot(o[1]) <= snap_m)
            .filter_map(|o| self.at([p[0] + o[0], p[1] + o[1], p[2]]))
            .min_by(f64::total_cmp)
    }

    /// A 2-D route (a scenario's reference path) on the walkable spans: each point at the
    /// surface near its column nearest the previous point's height (the start's for the
    /// first), as a walked route climbs continuously; a point near no surface keeps the
    /// previous height.
    pub fn lift(&self, path: &[[f64; 2]], start_z: f64) -> Vec<[f64; 3]> {
        let mut z = start_z;
        path.iter()
            .map(|p| {
                if let Some(s) = self.spans.span_nearest([p[0], p[1], z], POINT_SNAP_M) {
                    z = self.spans.surface(s).unwrap_or(z);
                }
                [p[0], p[1], z]
            })
            .collect()
    }

    /// Steepest descent from `start` to the goal, one `[x, y, z]` waypoint per span.
    pub fn descend(&self, start: [f64; 3]) -> Vec<[f64; 3]> {
        self.spans
            .descend(&self.dist, start, self.max_climb, STOREY_TOLERANCE_M)
    }
}
