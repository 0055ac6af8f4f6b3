//! Path extraction from an arrival-time field: normalised gradient descent in sub-cell steps
//! (so paths follow the continuous geodesic, not the 8 lattice directions), with a discrete
//! steepest-slope neighbour move wherever the gradient is undefined or would not descend
//! (ridges, obstacle corners). Every discrete move strictly lowers the field, so the descent
//! terminates at a source.

use super::GeometryError;
use super::grid::GridSpec;

/// Gradient step, in cells.
const STEP_CELLS: f64 = 0.5;
/// Gradient steps allowed inside one cell before forcing a discrete move.
const MAX_STEPS_IN_CELL: u32 = 4;

/// Waypoints (world metres) from `start_xy` down `field` to the nearest source cell centre.
/// Fails with `Unreachable` when the start cell is outside the grid or has infinite time.
pub fn descend(
    field: &[f64],
    spec: &GridSpec,
    start_xy: [f64; 2],
) -> Result<Vec<[f64; 2]>, GeometryError> {
    if field.len() != spec.len() {
        return Err(GeometryError::GridShape {
            width: spec.width,
            height: spec.height,
            expected: spec.len(),
            got: field.len(),
        });
    }
    let Some(start) = spec.cell_of(start_xy) else {
        return Err(GeometryError::NonFinite {
            x: start_xy[0],
            y: start_xy[1],
        });
    };
    let t = |c: [usize; 2]| field[spec.index(c)];
    if !t(start).is_finite() {
        return Err(GeometryError::Unreachable {
            col: start[0],
            row: start[1],
        });
    }
    let h = spec.cell_m;
    let min = spec.min_xy();
    let to_world = |p: [f64; 2]| [min[0] + p[0] * h, min[1] + p[1] * h];
    // Position in cell units from the grid corner.
    let mut p = [(start_xy[0] - min[0]) / h, (start_xy[1] - min[1]) / h];
    let mut cell = start;
    let mut out = vec![start_xy];
    let mut in_cell = 0u32;
    let max_iter = 8 * (spec.width + spec.height) * 4 + 16;
    for _ in 0..max_iter {
        if t(cell) <= 0.0 {
            let centre = spec.center(cell);
            if out.last() != Some(&centre) {
                out.push(centre);
            }
            return Ok(out);
        }
        let next = gradient_step(field, spec, p).filter(|q| {
            let Some(qc) = spec.checked(q[0].floor() as i64, q[1].floor() as i64) else {
                return false;
            };
            let tq = t(qc);
            tq.is_finite()
                && (qc == cell && in_cell < MAX_STEPS_IN_CELL || tq < t(cell))
                && no_corner_cut(field, spec, cell, qc)
        });
        match next {
            Some(q) => {
                let qc = [q[0].floor() as usize, q[1].floor() as usize];
                in_cell = if qc == cell { in_cell + 1 } else { 0 };
                cell = qc;
                p = q;
            }
            None => {
                let Some(n) = steepest_neighbour(field, spec, cell) else {
                    return Err(GeometryError::Unreachable {
                        col: cell[0],
                        row: cell[1],
                    });
                };
                cell = n;
                p = [n[0] as f64 + 0.5, n[1] as f64 + 0.5];
                in_cell = 0;
            }
        }
        out.push(to_world(p));
    }
    Err(GeometryError::Unreachable {
        col: start[0],
        row: start[1],
    })
}

/// Sum of segment lengths.
pub fn path_length(points: &[[f64; 2]]) -> f64 {
    points
        .windows(2)
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .sum()
}

/// A diagonal move must not squeeze between two impassable orthogonal neighbours.
fn no_corner_cut(field: &[f64], spec: &GridSpec, a: [usize; 2], b: [usize; 2]) -> bool {
    if a[0] == b[0] || a[1] == b[1] {
        return true;
    }
    let c1 = [b[0], a[1]];
    let c2 = [a[0], b[1]];
    field[spec.index(c1)].is_finite() && field[spec.index(c2)].is_finite()
}

fn steepest_neighbour(field: &[f64], spec: &GridSpec, c: [usize; 2]) -> Option<[usize; 2]> {
    let tc = field[spec.index(c)];
    let mut best: Option<([usize; 2], f64)> = None;
    for dr in -1i64..=1 {
        for dc in -1i64..=1 {
            if dc == 0 && dr == 0 {
                continue;
            }
            let Some(n) = spec.checked(c[0] as i64 + dc, c[1] as i64 + dr) else {
                continue;
            };
            let tn = field[spec.index(n)];
            if !tn.is_finite() || tn >= tc || !no_corner_cut(field, spec, c, n) {
                continue;
            }
            let slope = (tc - tn) / ((dc * dc + dr * dr) as f64).sqrt();
            if best.is_none_or(|(_, s)| slope > s) {
                best = Some((n, slope));
            }
        }
    }
    best.map(|(n, _)| n)
}

/// Field gradient at a cell centre (per cell), central where both neighbours are finite.
fn cell_gradient(field: &[f64], spec: &GridSpec, c: [usize; 2]) -> Option<[f64; 2]> {
    let tc = field[spec.index(c)];
    if !tc.is_finite() {
        return None;
    }
    let val = |dc: i64, dr: i64| {
        spec.checked(c[0] as i64 + dc, c[1] as i64 + dr)
            .map(|n| field[spec.index(n)])
            .filter(|v| v.is_finite())
    };
    let axis = |lo: Option<f64>, hi: Option<f64>| match (lo, hi) {
        (Some(l), Some(h)) => (h - l) / 2.0,
        (Some(l), None) => tc - l,
        (None, Some(h)) => h - tc,
        (None, None) => 0.0,
    };
    Some([axis(val(-1, 0), val(1, 0)), axis(val(0, -1), val(0, 1))])
}

/// One normalised descent step from `p` (cell units), gradient bilinearly interpolated
/// between the four surrounding cell centres that have a finite value.
fn gradient_step(field: &[f64], spec: &GridSpec, p: [f64; 2]) -> Option<[f64; 2]> {
    let bx = (p[0] - 0.5).floor();
    let by = (p[1] - 0.5).floor();
    let (fx, fy) = (p[0] - 0.5 - bx, p[1] - 0.5 - by);
    let mut g = [0.0, 0.0];
    let mut wsum = 0.0;
    for (dx, dy, w) in [
        (0, 0, (1.0 - fx) * (1.0 - fy)),
        (1, 0, fx * (1.0 - fy)),
        (0, 1, (1.0 - fx) * fy),
        (1, 1, fx * fy),
    ] {
        let Some(c) = spec.checked(bx as i64 + dx, by as i64 + dy) else {
            continue;
        };
        if let Some(gc) = cell_gradient(field, spec, c) {
            g[0] += w * gc[0];
            g[1] += w * gc[1];
            wsum += w;
        }
    }
    if wsum <= 1e-9 {
        return None;
    }
    let norm = g[0].hypot(g[1]);
    if !(norm.is_finite() && norm > 1e-12) {
        return None;
    }
    Some([
        p[0] - STEP_CELLS * g[0] / norm,
        p[1] - STEP_CELLS * g[1] / norm,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::fmm::distance_field;

    #[test]
    fn open_field_path_is_nearly_straight() {
        let spec = GridSpec::new(0.05, [0, 0], 100, 80).unwrap();
        let mask = vec![true; spec.len()];
        let src = spec.index([10, 10]);
        let field = distance_field(spec.width, spec.height, 0.05, &mask, &[src]).unwrap();
        let start = [4.0, 3.5];
        let path = descend(&field, &spec, start).unwrap();
        let goal = spec.center([10, 10]);
        assert_eq!(*path.last().unwrap(), goal);
        let straight = (start[0] - goal[0]).hypot(start[1] - goal[1]);
        let len = path_length(&path);
        assert!(len < straight * 1.02, "{len} vs {straight}");
        // Every point stays close to the straight line.
        for p in &path {
            let (dx, dy) = (goal[0] - start[0], goal[1] - start[1]);
            let off = ((p[0] - start[0]) * dy - (p[1] - start[1]) * dx).abs() / straight;
            assert!(off < 0.1, "{off}");
        }
    }

    #[test]
    fn path_goes_around_a_wall_through_the_gap() {
        // A wall at column 50 with a gap at rows 70..75.
        let spec = GridSpec::new(0.05, [0, 0], 100, 80).unwrap();
        let mask: Vec<bool> = (0..spec.len())
            .map(|i| {
                let [c, r] = spec.cell_at(i);
                c != 50 || (70..75).contains(&r)
            })
            .collect();
        let field = distance_field(
            spec.width,
            spec.height,
            0.05,
            &mask,
            &[spec.index([90, 10])],
        )
        .unwrap();
        let path = descend(&field, &spec, spec.center([10, 10])).unwrap();
        let crossing = path
            .windows(2)
            .find(|w| (w[0][0] < 2.5) != (w[1][0] < 2.5))
            .unwrap();
        assert!(
            crossing[0][1] > 3.45 && crossing[0][1] < 3.8,
            "{crossing:?}"
        );
        for p in &path {
            let c = spec.cell_of(*p).unwrap();
            assert!(mask[spec.index(c)], "path enters a wall at {p:?}");
        }
        assert!(matches!(
            descend(&field, &spec, [50.0, 50.0]),
            Err(GeometryError::NonFinite { .. })
        ));
    }

    #[test]
    fn unreachable_start_is_an_error() {
        let spec = GridSpec::new(1.0, [0, 0], 10, 1).unwrap();
        let mask: Vec<bool> = (0..10).map(|i| i != 5).collect();
        let field = distance_field(10, 1, 1.0, &mask, &[0]).unwrap();
        assert!(matches!(
            descend(&field, &spec, [8.5, 0.5]),
            Err(GeometryError::Unreachable { .. })
        ));
        assert_eq!(
            descend(&field, &spec, [3.5, 0.5]).unwrap().last(),
            Some(&[0.5, 0.5])
        );
    }
}
