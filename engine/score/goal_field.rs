//! Geodesic distance to a goal region on the world's true occupancy: occupied cells grown by
//! the agent's radius are impassable (except around the goals themselves, which an object
//! goal is), and fast marching from the goal cells gives metres to the goal everywhere else.

use crate::geometry::{FmmOrder, fast_march};
use crate::python::GtOccupancy;

/// A goal region: centre `[x, y]` and half extents `[hx, hy]` (zero for a point), metres.
pub type GoalBox = ([f64; 2], [f64; 2]);

/// Geodesic distance field to the goal region (metres; infinite where unreachable).
pub struct GoalField {
    origin: [f64; 2],
    cell_m: f64,
    width: usize,
    height: usize,
    dist: Vec<f64>,
}

/// Cell indices whose centre lies within `pad` of the box (the same rule for every box).
fn cells_in_box(occ: &GtOccupancy, (at, he): &GoalBox, pad: f64, mut visit: impl FnMut(usize)) {
    let (w, h, c) = (occ.width, occ.height, occ.cell_m);
    let col = |x: f64| ((x - occ.origin_xy[0]) / c - 0.5).floor();
    let row = |y: f64| ((y - occ.origin_xy[1]) / c - 0.5).floor();
    let c0 = (col(at[0] - he[0] - pad) - 1.0).max(0.0) as usize;
    let c1 = (col(at[0] + he[0] + pad) + 1.0).clamp(0.0, w as f64 - 1.0) as usize;
    let r0 = (row(at[1] - he[1] - pad) - 1.0).max(0.0) as usize;
    let r1 = (row(at[1] + he[1] + pad) + 1.0).clamp(0.0, h as f64 - 1.0) as usize;
    if w == 0 || h == 0 || c0 > c1 || r0 > r1 {
        return;
    }
    for r in r0..=r1 {
        for cc in c0..=c1 {
            let x = occ.origin_xy[0] + (cc as f64 + 0.5) * c;
            let y = occ.origin_xy[1] + (r as f64 + 0.5) * c;
            if (x - at[0]).abs() <= he[0] + pad && (y - at[1]).abs() <= he[1] + pad {
                visit(r * w + cc);
            }
        }
    }
}

impl GoalField {
    /// The field on `occ` for an agent of `agent_radius_m` to goal regions (object
    /// footprints): the goal cells are those whose centre lies within half a cell of a box.
    /// `None` without any goal cell.
    pub fn build(occ: &GtOccupancy, agent_radius_m: f64, goals: &[GoalBox]) -> Option<GoalField> {
        Self::build_with(occ, agent_radius_m, goals, false)
    }

    /// The field to goal points (view points, an instruction's endpoint): each point's own
    /// cell is a goal cell, wherever in the cell the point lies.
    pub fn build_points(
        occ: &GtOccupancy,
        agent_radius_m: f64,
        points: &[[f64; 2]],
    ) -> Option<GoalField> {
        let boxes: Vec<GoalBox> = points.iter().map(|p| (*p, [0.0, 0.0])).collect();
        Self::build_with(occ, agent_radius_m, &boxes, true)
    }

    fn build_with(
        occ: &GtOccupancy,
        agent_radius_m: f64,
        goals: &[GoalBox],
        own_cell: bool,
    ) -> Option<GoalField> {
        let (w, hgt, cell) = (occ.width, occ.height, occ.cell_m);
        // Obstacle cells of the goal itself (and one cell around it) do not block.
        let mut goal_area = vec![false; w * hgt];
        for b in goals {
            cells_in_box(occ, b, cell, |i| goal_area[i] = true);
        }
        let r_cells = (agent_radius_m / cell).ceil() as i64;
        let mut blocked = vec![false; w * hgt];
        for (i, &in_goal) in goal_area.iter().enumerate() {
            if !occ.occupied[i] || in_goal {
                continue;
            }
            let (r, c) = ((i / w) as i64, (i % w) as i64);
            for dr in -r_cells..=r_cells {
                for dc in -r_cells..=r_cells {
                    if (dr * dr + dc * dc) as f64 * cell * cell > agent_radius_m.powi(2) + 1e-9 {
                        continue;
                    }
                    let (nr, nc) = (r + dr, c + dc);
                    if nr >= 0 && nc >= 0 && (nr as usize) < hgt && (nc as usize) < w {
                        blocked[nr as usize * w + nc as usize] = true;
                    }
                }
            }
        }
        let mut is_source = vec![false; w * hgt];
        for b in goals {
            cells_in_box(occ, b, cell * 0.5, |i| is_source[i] = true);
            if own_cell {
                let c = ((b.0[0] - occ.origin_xy[0]) / cell).floor();
                let r = ((b.0[1] - occ.origin_xy[1]) / cell).floor();
                if c >= 0.0 && r >= 0.0 && (c as usize) < w && (r as usize) < hgt {
                    is_source[r as usize * w + c as usize] = true;
                }
            }
        }
        let sources: Vec<usize> = (0..w * hgt).filter(|&i| is_source[i]).collect();
        for &s in &sources {
            blocked[s] = false;
        }
        if sources.is_empty() {
            return None;
        }
        let speed: Vec<f64> = blocked.iter().map(|&b| if b { 0.0 } else { 1.0 }).collect();
        fast_march(w, hgt, cell, &speed, &sources, FmmOrder::Second)
            .ok()
            .map(|dist| GoalField {
                origin: occ.origin_xy,
                cell_m: cell,
                width: w,
                height: hgt,
                dist,
            })
    }

    fn cell(&self, xy: [f64; 2]) -> Option<usize> {
        let c = ((xy[0] - self.origin[0]) / self.cell_m).floor();
        let r = ((xy[1] - self.origin[1]) / self.cell_m).floor();
        if c < 0.0 || r < 0.0 || c as usize >= self.width || r as usize >= self.height {
            return None;
        }
        Some(r as usize * self.width + c as usize)
    }

    /// Metres to the goal from the cell holding `xy`; `None` off the grid or unreachable.
    pub fn at(&self, xy: [f64; 2]) -> Option<f64> {
        self.cell(xy)
            .map(|i| self.dist[i])
            .filter(|d| d.is_finite())
    }

    /// As habitat measures from a point off its navmesh: the distance from the nearest
    /// reachable cell within `snap_m` of `xy`; `None` when there is none.
    pub fn at_snapped(&self, xy: [f64; 2], snap_m: f64) -> Option<f64> {
        if let Some(d) = self.at(xy) {
            return Some(d);
        }
        let reach = (snap_m / self.cell_m).ceil() as i64;
        let c = ((xy[0] - self.origin[0]) / self.cell_m).floor() as i64;
        let r = ((xy[1] - self.origin[1]) / self.cell_m).floor() as i64;
        let mut best: Option<(f64, f64)> = None; // (offset², distance)
        for dr in -reach..=reach {
            for dc in -reach..=reach {
                let (nr, nc) = (r + dr, c + dc);
                if nr < 0 || nc < 0 || nr as usize >= self.height || nc as usize >= self.width {
                    continue;
                }
                let i = nr as usize * self.width + nc as usize;
                let d = self.dist[i];
                if !d.is_finite() {
                    continue;
                }
                let centre = self.center(i);
                let off2 = (centre[0] - xy[0]).powi(2) + (centre[1] - xy[1]).powi(2);
                if off2 <= snap_m * snap_m && best.is_none_or(|(o, _)| off2 < o) {
                    best = Some((off2, d));
                }
            }
        }
        best.map(|(_, d)| d)
    }

    fn center(&self, i: usize) -> [f64; 2] {
        let (r, c) = (i / self.width, i % self.width);
        [
            self.origin[0] + (c as f64 + 0.5) * self.cell_m,
            self.origin[1] + (r as f64 + 0.5) * self.cell_m,
        ]
    }

    /// Steepest descent from `start` to the goal region, one waypoint per cell.
    pub fn descend(&self, start: [f64; 2]) -> Vec<[f64; 2]> {
        let Some(mut i) = self.cell(start) else {
            return vec![start];
        };
        let mut path = vec![start];
        for _ in 0..(self.width * self.height) {
            if self.dist[i] <= 0.0 || !self.dist[i].is_finite() {
                break;
            }
            let (r, c) = ((i / self.width) as i64, (i % self.width) as i64);
            let mut best = (self.dist[i], i);
            for dr in -1..=1i64 {
                for dc in -1..=1i64 {
                    let (nr, nc) = (r + dr, c + dc);
                    if nr < 0 || nc < 0 || nr as usize >= self.height || nc as usize >= self.width {
                        continue;
                    }
                    let j = nr as usize * self.width + nc as usize;
                    if self.dist[j] < best.0 {
                        best = (self.dist[j], j);
                    }
                }
            }
            if best.1 == i {
                break;
            }
            i = best.1;
            path.push(self.center(i));
        }
        path
    }
}
