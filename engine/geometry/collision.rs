//! Collision queries against the occupied cells of a map, each cell a square cuboid, using
//! parry2d's exact narrow-phase tests. Only cells near the query shape are tested. Shapes are
//! placed relative to the query's first point so parry's f32 stays precise far from the origin.
//! Unknown cells count as free here: these queries ask about *known* obstacles.

use parry2d::math::{Pose, Vector};
use parry2d::query::intersection_test;
use parry2d::shape::{Ball, Capsule, Cuboid, Segment, Shape};

use super::grid::GridSpec;
use super::occupancy::{AgentMap, CellState};

/// Anything with occupied cells on a lattice.
pub trait OccupancyView {
    fn lattice(&self) -> &GridSpec;
    fn occupied_global(&self, g: [i64; 2]) -> bool;
}

impl OccupancyView for AgentMap {
    fn lattice(&self) -> &GridSpec {
        self.spec()
    }
    fn occupied_global(&self, g: [i64; 2]) -> bool {
        self.state_global(g) == CellState::Occupied
    }
}

/// Is a disk of `radius_m` at `xy` clear of occupied cells? Non-finite input is never free.
pub fn disk_free(map: &impl OccupancyView, xy: [f64; 2], radius_m: f64) -> bool {
    if !(radius_m.is_finite() && radius_m >= 0.0) {
        return false;
    }
    free_of(
        map,
        xy,
        [xy[0] - radius_m, xy[1] - radius_m],
        [xy[0] + radius_m, xy[1] + radius_m],
        &Ball::new(radius_m as f32),
    )
}

/// Does the segment `a`-`b` pass no occupied cell?
pub fn line_of_sight(map: &impl OccupancyView, a: [f64; 2], b: [f64; 2]) -> bool {
    let seg = Segment::new(Vector::ZERO, rel(b, a));
    free_of(
        map,
        a,
        [a[0].min(b[0]), a[1].min(b[1])],
        [a[0].max(b[0]), a[1].max(b[1])],
        &seg,
    )
}

/// Can a disk of `radius_m` slide from `a` to `b` without touching an occupied cell?
pub fn sweep_free(map: &impl OccupancyView, a: [f64; 2], b: [f64; 2], radius_m: f64) -> bool {
    if !(radius_m.is_finite() && radius_m >= 0.0) {
        return false;
    }
    let capsule = Capsule::new(Vector::ZERO, rel(b, a), radius_m as f32);
    let r = radius_m;
    free_of(
        map,
        a,
        [a[0].min(b[0]) - r, a[1].min(b[1]) - r],
        [a[0].max(b[0]) + r, a[1].max(b[1]) + r],
        &capsule,
    )
}

fn rel(p: [f64; 2], anchor: [f64; 2]) -> Vector {
    Vector::new((p[0] - anchor[0]) as f32, (p[1] - anchor[1]) as f32)
}

/// Test `shape` (placed at `anchor`) against every occupied cell overlapping `[lo, hi]`.
fn free_of(
    map: &impl OccupancyView,
    anchor: [f64; 2],
    lo: [f64; 2],
    hi: [f64; 2],
    shape: &dyn Shape,
) -> bool {
    if !lo
        .iter()
        .chain(hi.iter())
        .chain(anchor.iter())
        .all(|v| v.is_finite())
    {
        return false;
    }
    let spec = map.lattice();
    let h = spec.cell_m;
    let cuboid = Cuboid::new(Vector::new((h / 2.0) as f32, (h / 2.0) as f32));
    let glo = spec.global_cell(lo);
    let ghi = spec.global_cell(hi);
    for gy in glo[1]..=ghi[1] {
        for gx in glo[0]..=ghi[0] {
            if !map.occupied_global([gx, gy]) {
                continue;
            }
            let centre = [(gx as f64 + 0.5) * h, (gy as f64 + 0.5) * h];
            let at = rel(centre, anchor);
            // Ball, segment and capsule against a cuboid are always supported; if parry ever
            // says otherwise, answer "not free" rather than risk walking into a wall.
            match intersection_test(
                &Pose::identity(),
                shape,
                &Pose::translation(at.x, at.y),
                &cuboid,
            ) {
                Ok(hit) if !hit.intersecting => {}
                _ => return false,
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::{MapConfig, SimConfig};

    fn map_with(cells: &[[f64; 2]]) -> AgentMap {
        let mut m = AgentMap::new(&MapConfig::default(), &SimConfig::default(), cells[0]).unwrap();
        for c in cells {
            m.mark_occupied(*c).unwrap();
        }
        m
    }

    #[test]
    fn disk_touches_only_near_cells() {
        // Cell [1.00, 1.05) x [0.00, 0.05).
        let m = map_with(&[[1.02, 0.02]]);
        assert!(!disk_free(&m, [0.92, 0.025], 0.1));
        assert!(disk_free(&m, [0.89, 0.025], 0.1));
        // Diagonal: the corner (1.0, 0.05) is 0.1 m from (0.9293, 0.1207).
        assert!(disk_free(&m, [0.9285, 0.1215], 0.1));
        assert!(!disk_free(&m, [0.935, 0.115], 0.1));
        assert!(!disk_free(&m, [f64::NAN, 0.0], 0.1));
    }

    #[test]
    fn line_of_sight_is_blocked_by_a_wall_and_passes_a_gap() {
        let wall: Vec<[f64; 2]> = (0..40)
            .filter(|k| !(18..22).contains(k))
            .map(|k| [2.02, -1.0 + 0.05 * k as f64 + 0.025])
            .collect();
        let m = map_with(&wall);
        assert!(!line_of_sight(&m, [0.0, -0.5], [4.0, -0.5]));
        // The gap spans y in [-0.1, 0.1).
        assert!(line_of_sight(&m, [0.0, 0.0], [4.0, 0.0]));
        assert!(line_of_sight(&m, [0.0, 2.0], [4.0, 2.0]));
        // A disk of 0.1 m fits through a 0.2 m gap only dead centre, not with 0.12 m.
        assert!(sweep_free(&m, [0.0, 0.0], [4.0, 0.0], 0.09));
        assert!(!sweep_free(&m, [0.0, 0.0], [4.0, 0.0], 0.12));
        assert!(!sweep_free(&m, [0.0, 0.05], [4.0, 0.05], 0.09));
    }

    #[test]
    fn far_from_the_origin_precision_holds() {
        let m = map_with(&[[900.02, -700.02]]);
        assert!(!disk_free(&m, [899.92, -700.025], 0.1));
        assert!(disk_free(&m, [899.89, -700.025], 0.1));
    }
}
