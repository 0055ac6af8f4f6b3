//! Fast Marching Method (Sethian) for the eikonal equation |grad T| = 1 / F on a 2-D grid,
//! with second-order upwind differences wherever the two upwind neighbours along an axis are
//! both accepted, falling back to first order otherwise (as in scikit-fmm). Blocked cells
//! (speed <= 0) are never accepted and stay at `f64::INFINITY`, as does anything not
//! connected to a source.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use super::GeometryError;

/// Upwind difference order of the local solver.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmmOrder {
    First,
    Second,
}

/// Cells within this many cell widths of a source (and in straight line of sight of it) are
/// initialised with their exact distance. A point source is a singularity the upwind stencil
/// resolves poorly, and its first-cell error would otherwise pollute the whole field.
pub const EXACT_INIT_RADIUS_CELLS: f64 = 3.0;

const FAR: u8 = 0;
const TRIAL: u8 = 1;
const KNOWN: u8 = 2;

#[derive(Debug, Clone, Copy, PartialEq)]
struct Entry {
    t: f64,
    index: usize,
}

impl Eq for Entry {}

impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        // Reversed: BinaryHeap is a max-heap and we pop the smallest arrival time.
        other
            .t
            .total_cmp(&self.t)
            .then_with(|| other.index.cmp(&self.index))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// Arrival-time field from `sources` (cell indices, row-major) over a speed field
/// (`speed[i] > 0` traversable, time per metre = 1 / speed). With unit speed the result is
/// the geodesic distance in metres.
pub fn fast_march(
    width: usize,
    height: usize,
    cell_m: f64,
    speed: &[f64],
    sources: &[usize],
    order: FmmOrder,
) -> Result<Vec<f64>, GeometryError> {
    fast_march_until(width, height, cell_m, speed, sources, order, None)
}

/// Where a bounded march may stop: once `cell` is final, every value up to its arrival time
/// plus `margin` is final too, and nothing beyond is needed to descend from it.
#[derive(Debug, Clone, Copy)]
pub struct MarchBound {
    pub cell: usize,
    pub margin: f64,
}

/// `fast_march`, stopping early after `bound.cell` is reached (a planner needs the field
/// between the target and the agent, not the whole house). Values up to the bound's time are
/// exact; beyond it cells are tentative (an upper bound) or infinite.
pub fn fast_march_until(
    width: usize,
    height: usize,
    cell_m: f64,
    speed: &[f64],
    sources: &[usize],
    order: FmmOrder,
    bound: Option<MarchBound>,
) -> Result<Vec<f64>, GeometryError> {
    let n = width * height;
    if speed.len() != n || n == 0 {
        return Err(GeometryError::GridShape {
            width,
            height,
            expected: n,
            got: speed.len(),
        });
    }
    if !(cell_m.is_finite() && cell_m > 0.0) {
        return Err(GeometryError::InvalidMap(format!(
            "cell size must be positive, got {cell_m}"
        )));
    }
    if sources.is_empty() {
        return Err(GeometryError::NoSources);
    }
    if let Some(&index) = sources.iter().find(|&&s| s >= n) {
        return Err(GeometryError::SourceOutOfGrid {
            index,
            width,
            height,
        });
    }
    let passable = |i: usize| speed[i].is_finite() && speed[i] > 0.0;
    let mut t = vec![f64::INFINITY; n];
    let mut state = vec![FAR; n];
    let mut heap = BinaryHeap::new();
    let mut known: Vec<usize> = Vec::new();
    for &s in sources {
        if !passable(s) {
            // A blocked source cannot emit; the caller checks reachability through the field.
            continue;
        }
        seed_exact(
            width, height, cell_m, speed, s, &mut t, &mut state, &mut known,
        );
    }
    for &k in &known {
        push_neighbours(
            width, height, cell_m, speed, k, order, &mut t, &mut state, &mut heap,
        );
    }
    let stop_cell = bound.map(|b| b.cell).filter(|&c| c < n);
    let margin = bound.map_or(0.0, |b| b.margin.max(0.0));
    while let Some(Entry { t: tv, index }) = heap.pop() {
        if state[index] == KNOWN || tv > t[index] {
            continue;
        }
        if let Some(c) = stop_cell
            && state[c] == KNOWN
            && tv > t[c] + margin
        {
            break;
        }
        state[index] = KNOWN;
        push_neighbours(
            width, height, cell_m, speed, index, order, &mut t, &mut state, &mut heap,
        );
    }
    Ok(t)
}

/// Unit-speed distance field over a traversability mask.
pub fn distance_field(
    width: usize,
    height: usize,
    cell_m: f64,
    traversable: &[bool],
    sources: &[usize],
) -> Result<Vec<f64>, GeometryError> {
    let speed: Vec<f64> = traversable
        .iter()
        .map(|&ok| if ok { 1.0 } else { 0.0 })
        .collect();
    fast_march(width, height, cell_m, &speed, sources, FmmOrder::Second)
}

#[allow(clippy::too_many_arguments)]
fn seed_exact(
    width: usize,
    height: usize,
    cell_m: f64,
    speed: &[f64],
    s: usize,
    t: &mut [f64],
    state: &mut [u8],
    known: &mut Vec<usize>,
) {
    let (sc, sr) = ((s % width) as i64, (s / width) as i64);
    let reach = EXACT_INIT_RADIUS_CELLS.floor() as i64;
    for dr in -reach..=reach {
        for dc in -reach..=reach {
            let (c, r) = (sc + dc, sr + dr);
            if c < 0 || r < 0 || c >= width as i64 || r >= height as i64 {
                continue;
            }
            let dist_cells = ((dc * dc + dr * dr) as f64).sqrt();
            if dist_cells > EXACT_INIT_RADIUS_CELLS {
                continue;
            }
            let i = r as usize * width + c as usize;
            let passable = speed[i].is_finite() && speed[i] > 0.0;
            if !passable || !clear_line(width, speed, [sc, sr], [c, r]) {
                continue;
            }
            // Mean slowness of the two ends: exact for uniform speed, a fair guess otherwise.
            let v = dist_cells * cell_m * 0.5 * (1.0 / speed[s] + 1.0 / speed[i]);
            if v < t[i] {
                if state[i] != KNOWN {
                    known.push(i);
                }
                t[i] = v;
                state[i] = KNOWN;
            }
        }
    }
}

fn clear_line(width: usize, speed: &[f64], a: [i64; 2], b: [i64; 2]) -> bool {
    let mut ok = true;
    super::raster::bresenham(a, b, |g| {
        let i = g[1] as usize * width + g[0] as usize;
        ok = speed[i].is_finite() && speed[i] > 0.0;
        ok
    });
    ok
}

#[allow(clippy::too_many_arguments)]
fn push_neighbours(
    width: usize,
    height: usize,
    cell_m: f64,
    speed: &[f64],
    k: usize,
    order: FmmOrder,
    t: &mut [f64],
    state: &mut [u8],
    heap: &mut BinaryHeap<Entry>,
) {
    let (c, r) = (k % width, k / width);
    let mut visit = |nc: usize, nr: usize| {
        let i = nr * width + nc;
        if state[i] == KNOWN || !(speed[i].is_finite() && speed[i] > 0.0) {
            return;
        }
        let v = solve_local(width, height, cell_m, speed[i], nc, nr, order, t, state);
        if v < t[i] {
            t[i] = v;
            state[i] = TRIAL;
            heap.push(Entry { t: v, index: i });
        }
    };
    if c > 0 {
        visit(c - 1, r);
    }
    if c + 1 < width {
        visit(c + 1, r);
    }
    if r > 0 {
        visit(c, r - 1);
    }
    if r + 1 < height {
        visit(c, r + 1);
    }
}

/// The upwind value along one axis: `(alpha, tau)` such that the one-sided derivative is
/// `alpha * (T - tau) / h`; first order has alpha = 1, tau = t1; second order
/// `(3T - 4 t1 + t2) / 2h` gives alpha = 3/2, tau = (4 t1 - t2) / 3.
#[derive(Debug, Clone, Copy)]
struct Upwind {
    alpha: f64,
    tau: f64,
    t1: f64,
}

#[allow(clippy::too_many_arguments)]
fn axis_upwind(
    width: usize,
    height: usize,
    c: usize,
    r: usize,
    horizontal: bool,
    order: FmmOrder,
    t: &[f64],
    state: &[u8],
) -> Option<Upwind> {
    let len = if horizontal { width } else { height };
    let pos = if horizontal { c } else { r };
    let at = |p: usize| {
        if horizontal {
            r * width + p
        } else {
            p * width + c
        }
    };
    let mut best: Option<Upwind> = None;
    for dir in [-1i64, 1] {
        let p1 = pos as i64 + dir;
        if p1 < 0 || p1 >= len as i64 {
            continue;
        }
        let i1 = at(p1 as usize);
        if state[i1] != KNOWN {
            continue;
        }
        let t1 = t[i1];
        let mut cand = Upwind {
            alpha: 1.0,
            tau: t1,
            t1,
        };
        let p2 = p1 + dir;
        if order == FmmOrder::Second && p2 >= 0 && p2 < len as i64 {
            let i2 = at(p2 as usize);
            if state[i2] == KNOWN && t[i2] <= t1 {
                cand = Upwind {
                    alpha: 1.5,
                    tau: (4.0 * t1 - t[i2]) / 3.0,
                    t1,
                };
            }
        }
        // Upwind = the smaller neighbour value along this axis.
        if best.is_none_or(|b| cand.t1 < b.t1) {
            best = Some(cand);
        }
    }
    best
}

#[allow(clippy::too_many_arguments)]
fn solve_local(
    width: usize,
    height: usize,
    cell_m: f64,
    f: f64,
    c: usize,
    r: usize,
    order: FmmOrder,
    t: &[f64],
    state: &[u8],
) -> f64 {
    let rhs = (cell_m / f).powi(2);
    let ax = axis_upwind(width, height, c, r, true, order, t, state);
    let ay = axis_upwind(width, height, c, r, false, order, t, state);
    let single = |u: &Upwind| u.tau + cell_m / (f * u.alpha);
    match (ax, ay) {
        (None, None) => f64::INFINITY,
        (Some(u), None) | (None, Some(u)) => single(&u),
        (Some(a), Some(b)) => {
            let (aa, bb) = (a.alpha * a.alpha, b.alpha * b.alpha);
            let qa = aa + bb;
            let qb = -2.0 * (aa * a.tau + bb * b.tau);
            let qc = aa * a.tau * a.tau + bb * b.tau * b.tau - rhs;
            let disc = qb * qb - 4.0 * qa * qc;
            if disc >= 0.0 {
                let v = (-qb + disc.sqrt()) / (2.0 * qa);
                // Causality: the new value must lie above both upwind neighbours.
                if v >= a.t1 && v >= b.t1 {
                    return v;
                }
            }
            let first = if a.t1 <= b.t1 { a } else { b };
            single(&first)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn idx(w: usize, c: usize, r: usize) -> usize {
        r * w + c
    }

    #[test]
    fn empty_room_matches_euclidean_within_two_percent() {
        let (w, h, cell) = (120, 90, 0.05);
        let mask = vec![true; w * h];
        let src = [37usize, 41usize];
        let t = distance_field(w, h, cell, &mask, &[idx(w, src[0], src[1])]).unwrap();
        let mut worst: f64 = 0.0;
        for r in 0..h {
            for c in 0..w {
                let d = ((c as f64 - src[0] as f64).hypot(r as f64 - src[1] as f64)) * cell;
                if d > 3.0 * cell {
                    worst = worst.max((t[idx(w, c, r)] - d).abs() / d);
                }
            }
        }
        assert!(worst < 0.02, "worst relative error {worst}");
    }

    #[test]
    fn bounded_march_is_exact_up_to_the_bound_and_stops_short_of_the_far_side() {
        // A wall with a gap: the bound's cell lies behind it, so the route bends.
        let (w, h, cell) = (100, 80, 0.05);
        let mut speed = vec![1.0; w * h];
        for r in 0..60 {
            speed[idx(w, 50, r)] = 0.0;
        }
        let src = [idx(w, 10, 10)];
        let goal = idx(w, 60, 10);
        let full = fast_march(w, h, cell, &speed, &src, FmmOrder::Second).unwrap();
        let bound = MarchBound {
            cell: goal,
            margin: 0.5,
        };
        let part =
            fast_march_until(w, h, cell, &speed, &src, FmmOrder::Second, Some(bound)).unwrap();
        assert_eq!(part[goal], full[goal]);
        let limit = full[goal] + 0.5;
        let mut skipped = 0;
        for i in 0..w * h {
            if full[i] <= limit {
                assert_eq!(part[i], full[i], "cell {i} inside the bound differs");
            } else if !part[i].is_finite() {
                skipped += 1;
            } else {
                assert!(
                    part[i] >= full[i] - 1e-9,
                    "a tentative value is an upper bound"
                );
            }
        }
        assert!(skipped > 0, "the march went on past its bound");
    }

    #[test]
    fn second_order_beats_first_order() {
        let (w, h) = (80, 80);
        let speed = vec![1.0; w * h];
        let s = [idx(w, 40, 40)];
        let t1 = fast_march(w, h, 1.0, &speed, &s, FmmOrder::First).unwrap();
        let t2 = fast_march(w, h, 1.0, &speed, &s, FmmOrder::Second).unwrap();
        let err = |t: &[f64]| {
            (0..w * h)
                .map(|i| {
                    let d = ((i % w) as f64 - 40.0).hypot((i / w) as f64 - 40.0);
                    (t[i] - d).abs()
                })
                .fold(0.0, f64::max)
        };
        assert!(err(&t2) < err(&t1) * 0.5, "{} vs {}", err(&t2), err(&t1));
    }

    /// L-shaped corridor: horizontal leg y in [0, 40), vertical leg x in [160, 200); the
    /// blocked quadrant x < 160, y >= 40 has its inner corner at (160, 40) (cell units).
    #[test]
    fn l_corridor_matches_the_analytic_shortest_path() {
        let (w, h) = (200, 200);
        let free = |c: usize, r: usize| r < 40 || c >= 160;
        let mask: Vec<bool> = (0..w * h).map(|i| free(i % w, i / w)).collect();
        let src = [5.5, 20.5];
        let t = distance_field(w, h, 1.0, &mask, &[idx(w, 5, 20)]).unwrap();
        let corner = [160.0, 40.0];
        let mut worst: f64 = 0.0;
        let mut via_corner = 0;
        for r in 0..h {
            for c in 0..w {
                if !free(c, r) {
                    assert!(t[idx(w, c, r)].is_infinite());
                    continue;
                }
                let p = [c as f64 + 0.5, r as f64 + 0.5];
                let direct = (p[0] - src[0]).hypot(p[1] - src[1]);
                if direct < 5.0 {
                    continue;
                }
                // The straight segment is blocked iff it passes left of the corner above y = 40.
                let blocked = p[1] > corner[1] && {
                    let s = (corner[1] - src[1]) / (p[1] - src[1]);
                    src[0] + s * (p[0] - src[0]) < corner[0]
                };
                let exact = if blocked {
                    via_corner += 1;
                    (corner[0] - src[0]).hypot(corner[1] - src[1])
                        + (p[0] - corner[0]).hypot(p[1] - corner[1])
                } else {
                    direct
                };
                worst = worst.max((t[idx(w, c, r)] - exact).abs() / exact);
            }
        }
        assert!(via_corner > 4000);
        assert!(worst < 0.02, "worst relative error {worst}");
    }

    #[test]
    fn walled_off_cells_are_infinite_and_bad_input_is_an_error() {
        let (w, h) = (20, 10);
        let mask: Vec<bool> = (0..w * h).map(|i| i % w != 10).collect();
        let t = distance_field(w, h, 0.05, &mask, &[idx(w, 2, 2)]).unwrap();
        assert!(t[idx(w, 15, 5)].is_infinite());
        assert!(t[idx(w, 8, 5)].is_finite());
        assert!(matches!(
            distance_field(w, h, 0.05, &mask, &[]),
            Err(GeometryError::NoSources)
        ));
        assert!(matches!(
            distance_field(w, h, 0.05, &mask, &[w * h]),
            Err(GeometryError::SourceOutOfGrid { .. })
        ));
        assert!(matches!(
            distance_field(w, h, 0.05, &mask[1..], &[0]),
            Err(GeometryError::GridShape { .. })
        ));
    }

    #[test]
    fn slower_cells_cost_more_time() {
        let (w, h) = (50, 1);
        let mut speed = vec![1.0; w];
        for s in speed.iter_mut().skip(25) {
            *s = 0.5;
        }
        let t = fast_march(w, h, 1.0, &speed, &[0], FmmOrder::Second).unwrap();
        assert!((t[24] - 24.0).abs() < 1e-9);
        assert!((t[49] - (24.0 + 25.0 * 2.0)).abs() < 1.0, "{}", t[49]);
    }
}
