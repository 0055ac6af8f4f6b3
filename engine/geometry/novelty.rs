//! How much a view would show that no observation has shown yet: the cells a level camera at
//! a heading would cover that a coverage map (the cells observation frames have reached)
//! does not know, counted along rays across the horizontal field of view. Each ray stops at
//! the first obstacle the agent's map knows, or at the depth range; it runs on through
//! unknown cells (nothing says they are empty).

use std::collections::HashSet;

use super::occupancy::{AgentMap, CellState};
use crate::state::Pose2;

/// Rays per degree of field of view: at 5 m, 0.5 degree apart is 4.4 cm, under a 5 cm cell.
const RAYS_PER_DEG: f64 = 2.0;

/// What a view would show: the cells its rays reach, and how many of them no observation has.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ViewNovelty {
    pub cells: usize,
    pub unseen: usize,
}

impl ViewNovelty {
    /// The unseen share of the reached cells, in [0, 1] (0 for a view that reaches nothing).
    pub fn unseen_fraction(&self) -> f64 {
        if self.cells == 0 {
            0.0
        } else {
            self.unseen as f64 / self.cells as f64
        }
    }
}

/// The cells in the wedge of `camera_pose` (heading = yaw, `hfov_rad` wide, `range_m` deep)
/// and those of them `coverage` has not seen, with `blocking`'s occupied cells ending each ray.
pub fn view_novelty(
    coverage: &AgentMap,
    blocking: &AgentMap,
    camera_pose: Pose2,
    hfov_rad: f64,
    range_m: f64,
) -> ViewNovelty {
    let spec = blocking.spec();
    let step = spec.cell_m / 2.0;
    let rays = ((hfov_rad.to_degrees() * RAYS_PER_DEG).ceil() as usize).max(1);
    let samples = (range_m / step).ceil() as usize;
    let origin = spec.global_cell(camera_pose.xy());
    let mut reached: HashSet<[i64; 2]> = HashSet::new();
    let mut unseen: HashSet<[i64; 2]> = HashSet::new();
    for k in 0..=rays {
        let bearing = camera_pose.yaw_rad - hfov_rad / 2.0 + hfov_rad * k as f64 / rays as f64;
        let (s, c) = bearing.sin_cos();
        for i in 1..=samples {
            let d = i as f64 * step;
            let g = spec.global_cell([camera_pose.x_m + d * c, camera_pose.y_m + d * s]);
            if g == origin {
                continue;
            }
            if blocking.state_global(g) == CellState::Occupied {
                break;
            }
            reached.insert(g);
            if coverage.state_global(g) == CellState::Unknown {
                unseen.insert(g);
            }
        }
    }
    ViewNovelty {
        cells: reached.len(),
        unseen: unseen.len(),
    }
}

/// Whether `point` lies inside the wedge of `camera_pose` (`hfov_rad` wide, `range_m` deep).
pub fn in_view(camera_pose: Pose2, hfov_rad: f64, range_m: f64, point: [f64; 2]) -> bool {
    let (dx, dy) = (point[0] - camera_pose.x_m, point[1] - camera_pose.y_m);
    let dist = dx.hypot(dy);
    if dist > range_m {
        return false;
    }
    if dist < 1e-9 {
        return true;
    }
    let off = crate::state::normalize_angle(dy.atan2(dx) - camera_pose.yaw_rad).abs();
    off <= hfov_rad / 2.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::GridSpec;
    use crate::state::{MapConfig, SimConfig};

    /// A 10 x 10 m map around the origin, every cell in `state`, with a wall at x = 2 m.
    fn map(state: CellState) -> AgentMap {
        let cfg = MapConfig::default();
        let spec = GridSpec::new(cfg.cell_m, [-100, -100], 200, 200).unwrap();
        let mut cells = vec![state; spec.len()];
        for y in 0..200 {
            cells[spec.index([140, y])] = CellState::Occupied;
        }
        AgentMap::with_cells(&cfg, &SimConfig::default(), spec, cells).unwrap()
    }

    #[test]
    fn an_unseen_wedge_counts_up_to_the_wall_and_a_seen_one_counts_nothing() {
        let blocking = map(CellState::Free);
        let fov = 79f64.to_radians();
        let toward_wall = Pose2::new(0.0, 0.0, 0.0);
        let toward = view_novelty(&map(CellState::Unknown), &blocking, toward_wall, fov, 5.0);
        assert_eq!(toward.unseen, toward.cells);
        assert_eq!(toward.unseen_fraction(), 1.0);
        let unseen = toward.unseen;
        // The wall 2 m ahead cuts the wedge to a triangle 2 m deep, 2 * 2 * tan(39.5) = 3.3 m
        // wide: 3.3 m^2, 1320 cells of 5 cm.
        let area_cells = 0.5 * 2.0 * 3.3 / (0.05 * 0.05);
        assert!(
            (unseen as f64) > 0.8 * area_cells && (unseen as f64) < 1.2 * area_cells,
            "{unseen} vs about {area_cells}"
        );
        // Behind: 5 m of open floor (the map's edge is 5 m away), a larger wedge.
        let away = Pose2::new(0.0, 0.0, std::f64::consts::PI);
        let open = view_novelty(&map(CellState::Unknown), &blocking, away, fov, 5.0).unseen;
        assert!(open > 2 * unseen, "open floor behind: {open}");
        let seen = view_novelty(&map(CellState::Free), &blocking, away, fov, 5.0);
        assert_eq!(seen.unseen, 0);
        assert!(seen.cells > 2 * unseen, "{seen:?}");
        assert_eq!(seen.unseen_fraction(), 0.0);
    }

    #[test]
    fn a_point_is_in_view_inside_the_field_of_view_and_range_only() {
        let fov = 79f64.to_radians();
        let pose = Pose2::new(1.0, 1.0, std::f64::consts::FRAC_PI_2);
        assert!(in_view(pose, fov, 5.0, [1.0, 3.0]));
        assert!(
            in_view(pose, fov, 5.0, [2.5, 3.0]),
            "37 degrees off the axis"
        );
        assert!(
            !in_view(pose, fov, 5.0, [3.0, 2.0]),
            "63 degrees off the axis"
        );
        assert!(!in_view(pose, fov, 5.0, [1.0, 6.5]), "beyond the range");
        assert!(!in_view(pose, fov, 5.0, [1.0, -1.0]), "behind");
    }
}
