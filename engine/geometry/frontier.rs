//! Frontiers: known-free cells next to unknown space, grouped 8-connected into clusters.

use std::collections::VecDeque;

use serde::Serialize;

use super::GeometryError;
use super::grid::GridSpec;
use super::occupancy::{AgentMap, CellState};

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Frontier {
    pub centroid_xy: [f64; 2],
    pub size_cells: usize,
    /// Local cells of the map the frontier was computed on.
    pub cells: Vec<[usize; 2]>,
}

/// Frontier clusters of at least `min_size_cells`, largest first (ties by position, so the
/// order is deterministic).
pub fn frontiers(map: &AgentMap, min_size_cells: usize) -> Vec<Frontier> {
    // The map's own spec and cells always agree in size.
    frontiers_in(map.spec(), map.cells(), min_size_cells).unwrap_or_default()
}

pub fn frontiers_in(
    spec: &GridSpec,
    cells: &[CellState],
    min_size_cells: usize,
) -> Result<Vec<Frontier>, GeometryError> {
    if cells.len() != spec.len() {
        return Err(GeometryError::GridShape {
            width: spec.width,
            height: spec.height,
            expected: spec.len(),
            got: cells.len(),
        });
    }
    let state = |c: i64, r: i64| match spec.checked(c, r) {
        Some(cell) => cells[spec.index(cell)],
        // Beyond the map edge nothing has been seen.
        None => CellState::Unknown,
    };
    let is_frontier = |c: usize, r: usize| {
        let (c, r) = (c as i64, r as i64);
        state(c, r) == CellState::Free
            && [(1, 0), (-1, 0), (0, 1), (0, -1)]
                .iter()
                .any(|(dc, dr)| state(c + dc, r + dr) == CellState::Unknown)
    };
    let mut mark = vec![false; spec.len()];
    for (i, m) in mark.iter_mut().enumerate() {
        let [c, r] = spec.cell_at(i);
        *m = is_frontier(c, r);
    }
    let mut seen = vec![false; spec.len()];
    let mut out = Vec::new();
    for i in 0..spec.len() {
        if !mark[i] || seen[i] {
            continue;
        }
        seen[i] = true;
        let mut queue = VecDeque::from([i]);
        let mut members = Vec::new();
        while let Some(k) = queue.pop_front() {
            let cell = spec.cell_at(k);
            members.push(cell);
            for dr in -1i64..=1 {
                for dc in -1i64..=1 {
                    let Some(n) = spec.checked(cell[0] as i64 + dc, cell[1] as i64 + dr) else {
                        continue;
                    };
                    let j = spec.index(n);
                    if mark[j] && !seen[j] {
                        seen[j] = true;
                        queue.push_back(j);
                    }
                }
            }
        }
        if members.len() >= min_size_cells {
            let (mut sx, mut sy) = (0.0, 0.0);
            for m in &members {
                let p = spec.center(*m);
                sx += p[0];
                sy += p[1];
            }
            let n = members.len() as f64;
            out.push(Frontier {
                centroid_xy: [sx / n, sy / n],
                size_cells: members.len(),
                cells: members,
            });
        }
    }
    out.sort_by(|a, b| {
        b.size_cells
            .cmp(&a.size_cells)
            .then_with(|| a.cells[0].cmp(&b.cells[0]))
    });
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::{MapConfig, SimConfig};

    fn grid(rows: &[&str]) -> (GridSpec, Vec<CellState>) {
        // Rows are written top (max y) first; '.' free, '#' occupied, '?' unknown.
        let h = rows.len();
        let w = rows[0].len();
        let spec = GridSpec::new(1.0, [0, 0], w, h).unwrap();
        let mut cells = vec![CellState::Unknown; w * h];
        for (k, row) in rows.iter().enumerate() {
            let r = h - 1 - k;
            for (c, ch) in row.chars().enumerate() {
                cells[r * w + c] = match ch {
                    '.' => CellState::Free,
                    '#' => CellState::Occupied,
                    _ => CellState::Unknown,
                };
            }
        }
        (spec, cells)
    }

    #[test]
    fn clusters_are_eight_connected_and_filtered_by_size() {
        let (spec, cells) = grid(&[
            "##########", //
            "#........#",
            "#........?",
            "#........?",
            "#........#",
            "#.?......#",
            "##########",
        ]);
        let f = frontiers_in(&spec, &cells, 1).unwrap();
        assert_eq!(f.len(), 2);
        // The three free cells around the unknown pocket (joined diagonally), then the two
        // cells left of the open side.
        assert_eq!(f[0].size_cells, 3);
        assert_eq!(f[1].size_cells, 2);
        assert!(
            (f[1].centroid_xy[0] - 8.5).abs() < 1e-9 && (f[1].centroid_xy[1] - 4.0).abs() < 1e-9
        );
        let big = frontiers_in(&spec, &cells, 3).unwrap();
        assert_eq!(big.len(), 1);
        assert!(frontiers_in(&spec, &cells[1..], 1).is_err());
    }

    #[test]
    fn diagonal_cells_join_one_cluster() {
        let (spec, cells) = grid(&[
            "???", //
            "?.?", "??.",
        ]);
        let f = frontiers_in(&spec, &cells, 1).unwrap();
        assert_eq!(f.len(), 1);
        assert_eq!(f[0].size_cells, 2);
    }

    #[test]
    fn a_fresh_map_has_no_frontier_until_something_is_free() {
        let mut m =
            AgentMap::new(&MapConfig::default(), &SimConfig::default(), [0.0, 0.0]).unwrap();
        assert!(frontiers(&m, 1).is_empty());
        m.clear_footprint(crate::state::Pose2::new(0.0, 0.0, 0.0))
            .unwrap();
        let f = frontiers(&m, 1);
        assert_eq!(f.len(), 1);
        assert!(f[0].centroid_xy[0].abs() < 0.03 && f[0].centroid_xy[1].abs() < 0.03);
    }
}
