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

    /// Steepest descent from `start` to the goal, one `[x, y, z]` waypoint per span.
    pub fn descend(&self, start: [f64; 3]) -> Vec<[f64; 3]> {
        self.spans
            .descend(&self.dist, start, self.max_climb, STOREY_TOLERANCE_M)
    }
}
