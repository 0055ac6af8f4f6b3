//! Fast marching over the spans of a [`SpanField`]: the first-order upwind update of
//! `fmm.rs`, with a span's axis neighbours the spans it connects to instead of grid cells,
//! and speed 1 / sqrt(1 + grade^2) so a stair's ramp costs its 3D length. Spans not
//! connected to a seed stay at `f64::INFINITY`.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use super::GeometryError;
use super::span_field::{NEIGHBOURS, SpanField, SpanId};

#[derive(Debug, Clone, Copy, PartialEq)]
struct Entry {
    t: f64,
    span: SpanId,
}

impl Eq for Entry {}

impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        // Reversed: BinaryHeap is a max-heap and we pop the smallest arrival time.
        other
            .t
            .total_cmp(&self.t)
            .then_with(|| other.span.cmp(&self.span))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// First-order eikonal update from the smaller known neighbour along each axis (`None`
/// where an axis has none): `(T - a)^2 + (T - b)^2 = step^2`, or `a + step` when the two
/// are too far apart for the front to come from between them.
fn update(a: Option<f64>, b: Option<f64>, step: f64) -> f64 {
    match (a, b) {
        (None, None) => f64::INFINITY,
        (Some(u), None) | (None, Some(u)) => u + step,
        (Some(a), Some(b)) => {
            let gap = (a - b).abs();
            if gap >= step {
                a.min(b) + step
            } else {
                (a + b + (2.0 * step * step - gap * gap).sqrt()) / 2.0
            }
        }
    }
}

impl SpanField {
    /// Geodesic metres from `seeds` to every span (indexed by `SpanId`), moving between
    /// spans whose heights differ by at most `max_climb`. Seeds that hold no surface are
    /// skipped; no seed at all, or one past the last slot, is an error.
    pub fn march(&self, seeds: &[SpanId], max_climb: f64) -> Result<Vec<f64>, GeometryError> {
        if seeds.is_empty() {
            return Err(GeometryError::NoSources);
        }
        if let Some(&index) = seeds.iter().find(|&&s| s >= self.span_slots()) {
            return Err(GeometryError::SourceOutOfGrid {
                index,
                width: self.width(),
                height: self.height(),
            });
        }
        if !(max_climb.is_finite() && max_climb >= 0.0) {
            return Err(GeometryError::InvalidMap(format!(
                "max climb must be a number >= 0, got {max_climb}"
            )));
        }
        let mut t = vec![f64::INFINITY; self.span_slots()];
        let mut known = vec![false; self.span_slots()];
        let mut heap = BinaryHeap::new();
        for &s in seeds {
            if self.surface(s).is_some() {
                t[s] = 0.0;
                heap.push(Entry { t: 0.0, span: s });
            }
        }
        while let Some(Entry { t: tv, span }) = heap.pop() {
            if known[span] || tv > t[span] {
                continue;
            }
            known[span] = true;
            for dir in NEIGHBOURS {
                let Some(j) = self.neighbour(span, dir, max_climb) else {
                    continue;
                };
                if known[j] {
                    continue;
                }
                let v = self.solve(j, max_climb, &t, &known);
                if v < t[j] {
                    t[j] = v;
                    heap.push(Entry { t: v, span: j });
                }
            }
        }
        Ok(t)
    }

    fn solve(&self, s: SpanId, max_climb: f64, t: &[f64], known: &[bool]) -> f64 {
        let upwind = |dirs: [(i64, i64); 2]| {
            dirs.iter()
                .filter_map(|&d| self.neighbour(s, d, max_climb))
                .filter(|&j| known[j])
                .map(|j| t[j])
                .reduce(f64::min)
        };
        let step = self.cell_m() * (1.0 + self.grade(s).powi(2)).sqrt();
        update(
            upwind([NEIGHBOURS[0], NEIGHBOURS[1]]),
            upwind([NEIGHBOURS[2], NEIGHBOURS[3]]),
            step,
        )
    }

    /// Steepest descent through `dist` (from [`Self::march`]) from the span under `start`
    /// (its column's span nearest `start[2]`, within `tolerance_m`) to a seed, one waypoint
    /// `[x, y, z]` per span; diagonal moves go through a connected side neighbour.
    pub fn descend(
        &self,
        dist: &[f64],
        start: [f64; 3],
        max_climb: f64,
        tolerance_m: f64,
    ) -> Vec<[f64; 3]> {
        let Some(mut s) = self
            .cell_of([start[0], start[1]])
            .and_then(|c| self.span_near(c, start[2], tolerance_m))
        else {
            return vec![start];
        };
        let mut path = vec![start];
        for _ in 0..self.span_slots() {
            if !(dist[s].is_finite() && dist[s] > 0.0) {
                break;
            }
            let mut best = (dist[s], s);
            for d in NEIGHBOURS {
                let Some(j) = self.neighbour(s, d, max_climb) else {
                    continue;
                };
                let mut consider = |k: SpanId| {
                    if dist[k] < best.0 {
                        best = (dist[k], k);
                    }
                };
                consider(j);
                // The two diagonals on either side of this axis step.
                let sides = if d.0 == 0 {
                    [(-1, 0), (1, 0)]
                } else {
                    [(0, -1), (0, 1)]
                };
                for side in sides {
                    if let Some(k) = self.neighbour(j, side, max_climb) {
                        consider(k);
                    }
                }
            }
            if best.1 == s {
                break;
            }
            s = best.1;
            path.push(self.centre(s));
        }
        path
    }
}

#[cfg(test)]
mod tests {
    use super::update;

    #[test]
    fn the_two_axis_update_solves_the_quadratic_and_falls_back_to_one_axis() {
        // Equal neighbours at 1: T = 1 + step / sqrt(2).
        let v = update(Some(1.0), Some(1.0), 1.0);
        assert!((v - (1.0 + 0.5f64.sqrt())).abs() < 1e-12, "{v}");
        // Neighbours a step apart: the front comes along the nearer axis alone.
        assert_eq!(update(Some(0.0), Some(1.0), 1.0), 1.0);
        assert_eq!(update(None, Some(2.0), 0.5), 2.5);
        assert!(update(None, None, 1.0).is_infinite());
    }
}
