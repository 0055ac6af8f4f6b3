//! Traversability for planning: obstacles dilated by a disk so the agent can be treated as
//! a point. A cell is blocked when a disk of the inflation radius centred on it would touch
//! an occupied cell square (the kernel is precomputed once per call).

use serde::Serialize;

use super::GeometryError;
use super::grid::GridSpec;
use super::occupancy::{AgentMap, CellState};
use super::raster::disk_kernel;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[repr(u8)]
pub enum Traversability {
    Free = 0,
    Unknown = 1,
    Blocked = 2,
}

#[derive(Debug, Clone)]
pub struct InflatedGrid {
    spec: GridSpec,
    class: Vec<Traversability>,
    radius_m: f64,
}

impl InflatedGrid {
    pub fn spec(&self) -> &GridSpec {
        &self.spec
    }

    pub fn radius_m(&self) -> f64 {
        self.radius_m
    }

    pub fn class(&self, cell: [usize; 2]) -> Traversability {
        self.class[self.spec.index(cell)]
    }

    pub fn classes(&self) -> &[Traversability] {
        &self.class
    }

    pub fn is_blocked(&self, cell: [usize; 2]) -> bool {
        self.class(cell) == Traversability::Blocked
    }

    /// Override one cell (e.g. relieve the agent's own position).
    pub fn set(&mut self, cell: [usize; 2], class: Traversability) {
        let i = self.spec.index(cell);
        self.class[i] = class;
    }

    /// Traversable mask: free cells, plus unknown ones when `unknown_ok`.
    pub fn traversable_mask(&self, unknown_ok: bool) -> Vec<bool> {
        self.class
            .iter()
            .map(|c| match c {
                Traversability::Free => true,
                Traversability::Unknown => unknown_ok,
                Traversability::Blocked => false,
            })
            .collect()
    }

    /// FMM speed: 1 on free cells, `unknown_speed` on unknown ones, 0 on blocked ones.
    pub fn speed_field(&self, unknown_speed: f64) -> Vec<f64> {
        self.class
            .iter()
            .map(|c| match c {
                Traversability::Free => 1.0,
                Traversability::Unknown => unknown_speed,
                Traversability::Blocked => 0.0,
            })
            .collect()
    }

    pub fn blocked_cells(&self) -> usize {
        self.class
            .iter()
            .filter(|c| **c == Traversability::Blocked)
            .count()
    }
}

impl AgentMap {
    /// Agent radius plus the configured inflation margin: the clearance plans keep.
    pub fn planning_radius_m(&self) -> f64 {
        self.agent_radius_m() + self.config().inflation_margin_m
    }

    /// Traversability over this map's own extent.
    pub fn inflated(&self, radius_m: f64) -> InflatedGrid {
        let spec = *self.spec();
        // Same lattice and a non-negative radius cannot fail; a negative one is treated as 0.
        self.inflated_in(radius_m.max(0.0), spec, &[])
            .unwrap_or_else(|_| InflatedGrid {
                spec,
                class: vec![Traversability::Unknown; spec.len()],
                radius_m,
            })
    }

    /// Traversability over any window `spec` of the same lattice (cells outside the map are
    /// unknown), with `extra_obstacles` (global cells) treated as occupied.
    pub fn inflated_in(
        &self,
        radius_m: f64,
        spec: GridSpec,
        extra_obstacles: &[[i64; 2]],
    ) -> Result<InflatedGrid, GeometryError> {
        if (spec.cell_m - self.spec().cell_m).abs() > 1e-12 {
            return Err(GeometryError::InvalidMap(format!(
                "window cell {} m differs from the map's {} m",
                spec.cell_m,
                self.spec().cell_m
            )));
        }
        if !(radius_m.is_finite() && radius_m >= 0.0) {
            return Err(GeometryError::InvalidMap(format!(
                "inflation radius must be >= 0, got {radius_m}"
            )));
        }
        let mut class = vec![Traversability::Unknown; spec.len()];
        for (i, slot) in class.iter_mut().enumerate() {
            let g = global(&spec, spec.cell_at(i));
            if self.state_global(g) == CellState::Free {
                *slot = Traversability::Free;
            }
        }
        let kernel = disk_kernel(radius_m, spec.cell_m);
        let mut stamp = |g: [i64; 2]| {
            for k in &kernel {
                if let Some(c) = spec.local_of_global([g[0] + k[0], g[1] + k[1]]) {
                    class[spec.index(c)] = Traversability::Blocked;
                }
            }
        };
        let ms = *self.spec();
        for (i, s) in self.cells().iter().enumerate() {
            if *s == CellState::Occupied {
                stamp(global(&ms, ms.cell_at(i)));
            }
        }
        for g in extra_obstacles {
            stamp(*g);
        }
        Ok(InflatedGrid {
            spec,
            class,
            radius_m,
        })
    }
}

fn global(spec: &GridSpec, c: [usize; 2]) -> [i64; 2] {
    [spec.origin[0] + c[0] as i64, spec.origin[1] + c[1] as i64]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::{MapConfig, Pose2, SimConfig};

    #[test]
    fn obstacles_grow_by_the_radius_and_unknown_stays_unknown() {
        let mut m =
            AgentMap::new(&MapConfig::default(), &SimConfig::default(), [0.0, 0.0]).unwrap();
        m.clear_footprint(Pose2::new(0.0, 0.0, 0.0)).unwrap();
        m.mark_occupied([1.025, 0.025]).unwrap();
        assert!((m.planning_radius_m() - 0.15).abs() < 1e-12);
        let g = m.inflated(m.planning_radius_m());
        let at = |xy: [f64; 2]| g.class(g.spec().cell_of(xy).unwrap());
        assert_eq!(at([1.025, 0.025]), Traversability::Blocked);
        assert_eq!(at([0.875, 0.025]), Traversability::Blocked);
        assert_eq!(at([0.825, 0.025]), Traversability::Unknown);
        assert_eq!(at([0.0, 0.0]), Traversability::Free);
        assert_eq!(g.blocked_cells(), disk_kernel(0.15, 0.05).len());
        let speed = g.speed_field(0.5);
        assert_eq!(
            speed[g.spec().index(g.spec().cell_of([0.0, 0.0]).unwrap())],
            1.0
        );
        assert_eq!(
            speed[g.spec().index(g.spec().cell_of([5.0, 5.0]).unwrap())],
            0.5
        );
    }

    #[test]
    fn a_wider_window_sees_extra_obstacles_and_unknown_outside() {
        let m = AgentMap::new(&MapConfig::default(), &SimConfig::default(), [0.0, 0.0]).unwrap();
        let spec = GridSpec::covering(0.05, [-15.0, -15.0], [15.0, 15.0]).unwrap();
        let extra = [spec.global_cell([12.0, 12.0])];
        let g = m.inflated_in(0.1, spec, &extra).unwrap();
        assert!(g.is_blocked(spec.cell_of([12.0, 12.0]).unwrap()));
        assert_eq!(
            g.class(spec.cell_of([-14.0, 3.0]).unwrap()),
            Traversability::Unknown
        );
        let wrong = GridSpec::covering(0.1, [0.0, 0.0], [1.0, 1.0]).unwrap();
        assert!(m.inflated_in(0.1, wrong, &[]).is_err());
        assert!(m.inflated_in(-1.0, spec, &[]).is_err());
    }
}
