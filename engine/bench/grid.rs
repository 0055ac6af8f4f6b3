//! A 2-D navigation grid of a house (docs/design.md §4: 5 cm cells) with the agent radius inflated
//! into obstacles, geodesic distance fields (8-neighbour Dijkstra), shortest paths and their
//! simplification into waypoints. Used by the generator (start-goal geodesics, reference paths)
//! and by rescoring (geodesic navigation error of a truncated trajectory).

use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// An obstacle's footprint on the floor plane.
#[derive(Debug, Clone, PartialEq)]
pub enum Footprint {
    /// Centre, half extents and yaw (radians).
    Rect {
        cx: f64,
        cy: f64,
        hx: f64,
        hy: f64,
        yaw_rad: f64,
    },
    Circle {
        cx: f64,
        cy: f64,
        r: f64,
    },
}

impl Footprint {
    /// Euclidean distance from `p` to the footprint (0 inside).
    pub fn distance(&self, p: [f64; 2]) -> f64 {
        match *self {
            Footprint::Circle { cx, cy, r } => ((p[0] - cx).hypot(p[1] - cy) - r).max(0.0),
            Footprint::Rect {
                cx,
                cy,
                hx,
                hy,
                yaw_rad,
            } => {
                let (s, c) = yaw_rad.sin_cos();
                let (dx, dy) = (p[0] - cx, p[1] - cy);
                let lx = c * dx + s * dy;
                let ly = -s * dx + c * dy;
                let ex = (lx.abs() - hx).max(0.0);
                let ey = (ly.abs() - hy).max(0.0);
                ex.hypot(ey)
            }
        }
    }

    pub fn centre(&self) -> [f64; 2] {
        match *self {
            Footprint::Rect { cx, cy, .. } | Footprint::Circle { cx, cy, .. } => [cx, cy],
        }
    }
}

/// An opening in a wall: the wall line is `x = constant` (`vertical`) or `y = constant`, the
/// opening spans `lo..hi` along it.
#[derive(Debug, Clone, PartialEq)]
pub struct Opening {
    pub vertical: bool,
    pub constant: f64,
    pub lo: f64,
    pub hi: f64,
}

/// What the grid is built from: room rectangles `[x0, y0, x1, y1]`, wall openings, obstacles.
#[derive(Debug, Clone, Default)]
pub struct FloorPlan {
    pub rooms: Vec<[f64; 4]>,
    pub openings: Vec<Opening>,
    pub wall_thickness_m: f64,
    pub obstacles: Vec<Footprint>,
}

#[derive(Debug, Clone)]
pub struct NavGrid {
    origin: [f64; 2],
    cell_m: f64,
    width: usize,
    height: usize,
    free: Vec<bool>,
}

const SQRT2: f64 = std::f64::consts::SQRT_2;

impl NavGrid {
    /// `clearance_m` is the agent radius plus a safety margin: a free cell's centre is at least
    /// that far from every wall and object.
    pub fn build(plan: &FloorPlan, clearance_m: f64, cell_m: f64) -> NavGrid {
        let x0 = plan
            .rooms
            .iter()
            .map(|r| r[0])
            .fold(f64::INFINITY, f64::min)
            - 0.5;
        let y0 = plan
            .rooms
            .iter()
            .map(|r| r[1])
            .fold(f64::INFINITY, f64::min)
            - 0.5;
        let x1 = plan
            .rooms
            .iter()
            .map(|r| r[2])
            .fold(f64::NEG_INFINITY, f64::max)
            + 0.5;
        let y1 = plan
            .rooms
            .iter()
            .map(|r| r[3])
            .fold(f64::NEG_INFINITY, f64::max)
            + 0.5;
        let (width, height) = if x0.is_finite() && x1 > x0 && y1 > y0 {
            (
                ((x1 - x0) / cell_m).ceil() as usize,
                ((y1 - y0) / cell_m).ceil() as usize,
            )
        } else {
            (0, 0)
        };
        let mut grid = NavGrid {
            origin: [x0, y0],
            cell_m,
            width,
            height,
            free: vec![false; width * height],
        };
        let t = plan.wall_thickness_m / 2.0 + clearance_m;
        for j in 0..height {
            for i in 0..width {
                let p = grid.centre(i, j);
                let in_room = plan.rooms.iter().any(|r| {
                    p[0] >= r[0] + t && p[0] <= r[2] - t && p[1] >= r[1] + t && p[1] <= r[3] - t
                });
                let in_door = plan.openings.iter().any(|o| {
                    let (across, along) = if o.vertical {
                        (p[0], p[1])
                    } else {
                        (p[1], p[0])
                    };
                    (across - o.constant).abs() <= t + cell_m
                        && along >= o.lo + clearance_m
                        && along <= o.hi - clearance_m
                });
                let blocked = plan.obstacles.iter().any(|f| f.distance(p) < clearance_m);
                grid.free[j * width + i] = (in_room || in_door) && !blocked;
            }
        }
        grid
    }

    pub fn cell_m(&self) -> f64 {
        self.cell_m
    }

    pub fn len(&self) -> usize {
        self.free.len()
    }

    pub fn is_empty(&self) -> bool {
        self.free.is_empty()
    }

    pub fn centre(&self, i: usize, j: usize) -> [f64; 2] {
        [
            self.origin[0] + (i as f64 + 0.5) * self.cell_m,
            self.origin[1] + (j as f64 + 0.5) * self.cell_m,
        ]
    }

    pub fn centre_of(&self, idx: usize) -> [f64; 2] {
        self.centre(idx % self.width, idx / self.width)
    }

    pub fn index_of(&self, p: [f64; 2]) -> Option<usize> {
        let fi = ((p[0] - self.origin[0]) / self.cell_m).floor();
        let fj = ((p[1] - self.origin[1]) / self.cell_m).floor();
        if !(fi >= 0.0 && fj >= 0.0) {
            return None;
        }
        let (i, j) = (fi as usize, fj as usize);
        (i < self.width && j < self.height).then_some(j * self.width + i)
    }

    pub fn is_free(&self, idx: usize) -> bool {
        self.free.get(idx).copied().unwrap_or(false)
    }

    /// The free cell nearest to `p` within `max_m`, for points that sit just inside an
    /// obstacle's inflation (a recorded pose touching a wall).
    pub fn nearest_free(&self, p: [f64; 2], max_m: f64) -> Option<usize> {
        let idx = self.index_of(p);
        if let Some(i) = idx.filter(|&i| self.is_free(i)) {
            return Some(i);
        }
        let reach = (max_m / self.cell_m).ceil() as i64;
        let ci = ((p[0] - self.origin[0]) / self.cell_m).floor() as i64;
        let cj = ((p[1] - self.origin[1]) / self.cell_m).floor() as i64;
        let mut best: Option<(f64, usize)> = None;
        for dj in -reach..=reach {
            for di in -reach..=reach {
                let (i, j) = (ci + di, cj + dj);
                if i < 0 || j < 0 || i as usize >= self.width || j as usize >= self.height {
                    continue;
                }
                let k = j as usize * self.width + i as usize;
                if !self.free[k] {
                    continue;
                }
                let c = self.centre_of(k);
                let d = (c[0] - p[0]).hypot(c[1] - p[1]);
                if d <= max_m && best.is_none_or(|(bd, _)| d < bd) {
                    best = Some((d, k));
                }
            }
        }
        best.map(|(_, k)| k)
    }

    fn neighbours(&self, idx: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let (i, j) = ((idx % self.width) as i64, (idx / self.width) as i64);
        const STEPS: [(i64, i64, f64); 8] = [
            (1, 0, 1.0),
            (-1, 0, 1.0),
            (0, 1, 1.0),
            (0, -1, 1.0),
            (1, 1, SQRT2),
            (1, -1, SQRT2),
            (-1, 1, SQRT2),
            (-1, -1, SQRT2),
        ];
        STEPS.iter().filter_map(move |&(di, dj, w)| {
            let (ni, nj) = (i + di, j + dj);
            if ni < 0 || nj < 0 || ni as usize >= self.width || nj as usize >= self.height {
                return None;
            }
            let k = nj as usize * self.width + ni as usize;
            // No corner cutting: a diagonal needs both orthogonal cells free.
            let ok = self.free[k]
                && (di == 0
                    || dj == 0
                    || (self.free[j as usize * self.width + ni as usize]
                        && self.free[nj as usize * self.width + i as usize]));
            ok.then_some((k, w * self.cell_m))
        })
    }

    /// Geodesic distance (metres) of every cell to the nearest source; infinity where
    /// unreachable or blocked.
    pub fn distance_field(&self, sources: &[usize]) -> Vec<f64> {
        let mut dist = vec![f64::INFINITY; self.free.len()];
        let mut heap = BinaryHeap::new();
        for &s in sources {
            if self.is_free(s) && dist[s] > 0.0 {
                dist[s] = 0.0;
                heap.push(Reverse((0u64, s)));
            }
        }
        // Non-negative f64s order like their bit patterns, so the heap key needs no wrapper.
        while let Some(Reverse((bits, u))) = heap.pop() {
            let d = f64::from_bits(bits);
            if d > dist[u] {
                continue;
            }
            for (v, w) in self.neighbours(u) {
                let nd = d + w;
                if nd < dist[v] {
                    dist[v] = nd;
                    heap.push(Reverse((nd.to_bits(), v)));
                }
            }
        }
        dist
    }

    /// Cells from `from` down the distance field to a source (distance 0), or None if `from`
    /// cannot reach one.
    pub fn descend(&self, field: &[f64], from: usize) -> Option<Vec<usize>> {
        if !field.get(from).is_some_and(|d| d.is_finite()) {
            return None;
        }
        let mut path = vec![from];
        let mut cur = from;
        while field[cur] > 0.0 {
            let next = self
                .neighbours(cur)
                .map(|(v, w)| (v, field[v] + w))
                .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))?;
            if field[next.0] >= field[cur] {
                return None;
            }
            cur = next.0;
            path.push(cur);
        }
        Some(path)
    }

    /// Whether the straight segment a-b stays on free cells.
    pub fn line_of_sight(&self, a: [f64; 2], b: [f64; 2]) -> bool {
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        let n = ((len / (self.cell_m * 0.5)).ceil() as usize).max(1);
        (0..=n).all(|k| {
            let t = k as f64 / n as f64;
            let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            self.index_of(p).is_some_and(|i| self.is_free(i))
        })
    }

    /// Greedy string pulling: keep a waypoint only where the straight line would leave free
    /// space. The result is close to the true (any-angle) geodesic.
    pub fn simplify(&self, cells: &[usize]) -> Vec<[f64; 2]> {
        let pts: Vec<[f64; 2]> = cells.iter().map(|&c| self.centre_of(c)).collect();
        if pts.len() <= 2 {
            return pts;
        }
        let mut out = vec![pts[0]];
        let mut anchor = 0;
        let mut k = 1;
        while k < pts.len() {
            if k + 1 < pts.len() && self.line_of_sight(pts[anchor], pts[k + 1]) {
                k += 1;
                continue;
            }
            out.push(pts[k]);
            anchor = k;
            k += 1;
        }
        out
    }
}

pub fn polyline_length(points: &[[f64; 2]]) -> f64 {
    points
        .windows(2)
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .sum()
}

/// Insert points so no two consecutive waypoints are more than `spacing_m` apart (a dense
/// reference path for nDTW).
pub fn densify(points: &[[f64; 2]], spacing_m: f64) -> Vec<[f64; 2]> {
    let mut out: Vec<[f64; 2]> = Vec::new();
    for w in points.windows(2) {
        let len = (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
        let n = ((len / spacing_m).ceil() as usize).max(1);
        for k in 0..n {
            let t = k as f64 / n as f64;
            out.push([
                w[0][0] + t * (w[1][0] - w[0][0]),
                w[0][1] + t * (w[1][1] - w[0][1]),
            ]);
        }
    }
    if let Some(last) = points.last() {
        out.push(*last);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_rooms() -> FloorPlan {
        FloorPlan {
            rooms: vec![[0.0, 0.0, 4.0, 4.0], [4.0, 0.0, 8.0, 4.0]],
            openings: vec![Opening {
                vertical: true,
                constant: 4.0,
                lo: 0.3,
                hi: 1.2,
            }],
            wall_thickness_m: 0.1,
            obstacles: vec![],
        }
    }

    #[test]
    fn geodesic_goes_through_the_door() {
        let g = NavGrid::build(&two_rooms(), 0.15, 0.05);
        let a = g.index_of([2.0, 3.0]).unwrap();
        let b = g.index_of([6.0, 3.0]).unwrap();
        let field = g.distance_field(&[b]);
        let path = g.descend(&field, a).unwrap();
        let simple = g.simplify(&path);
        let len = polyline_length(&simple);
        // Straight line is 4 m; the opening is passable for y in 0.45..1.05 (0.15 m clearance),
        // so the true geodesic is 2 * hypot(2, 3 - 1.05) = 5.59 m.
        assert!(len > 5.58 && len < 6.0, "{len}");
        assert!(
            field[a] >= len - 1e-9,
            "grid distance {} below any-angle {len}",
            field[a]
        );
        assert!(!g.line_of_sight([2.0, 3.0], [6.0, 3.0]));
        let dense = densify(&simple, 0.75);
        assert!(
            dense
                .windows(2)
                .all(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]) <= 0.75 + 1e-9)
        );
        assert!((polyline_length(&dense) - len).abs() < 1e-9);
    }

    #[test]
    fn obstacles_block_and_unreachable_is_infinite() {
        let mut plan = two_rooms();
        plan.openings.clear();
        plan.obstacles.push(Footprint::Circle {
            cx: 2.0,
            cy: 2.0,
            r: 0.5,
        });
        let g = NavGrid::build(&plan, 0.15, 0.05);
        assert!(!g.is_free(g.index_of([2.0, 2.0]).unwrap()));
        assert!(!g.is_free(g.index_of([2.0, 2.6]).unwrap()));
        let field = g.distance_field(&[g.index_of([1.0, 1.0]).unwrap()]);
        assert!(field[g.index_of([6.0, 1.0]).unwrap()].is_infinite());
        assert!(g.nearest_free([2.0, 2.55], 0.3).is_some());
    }

    #[test]
    fn rotated_rect_distance() {
        let f = Footprint::Rect {
            cx: 0.0,
            cy: 0.0,
            hx: 1.0,
            hy: 0.2,
            yaw_rad: std::f64::consts::FRAC_PI_2,
        };
        assert!(f.distance([0.0, 0.9]) == 0.0);
        assert!((f.distance([0.7, 0.0]) - 0.5).abs() < 1e-9);
    }
}
