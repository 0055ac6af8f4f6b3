//! The placement of a 2-D cell grid in the world. Cells are addressed by *global* integer
//! indices `floor(x / cell_m)`, so a grid that grows keeps every cell's identity and the
//! world<->cell conversion never accumulates rounding from shifted float origins.

use serde::{Deserialize, Serialize};

use super::GeometryError;

/// A `width x height` window onto the global cell lattice of pitch `cell_m`.
/// Local cell `(col, row)` is global cell `(origin[0] + col, origin[1] + row)`; rows run
/// along +y, so the data of every grid is row-major with row = y index.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GridSpec {
    pub cell_m: f64,
    pub origin: [i64; 2],
    pub width: usize,
    pub height: usize,
}

impl GridSpec {
    pub fn new(
        cell_m: f64,
        origin: [i64; 2],
        width: usize,
        height: usize,
    ) -> Result<Self, GeometryError> {
        if !(cell_m.is_finite() && cell_m > 0.0) {
            return Err(GeometryError::InvalidMap(format!(
                "cell size must be positive, got {cell_m}"
            )));
        }
        if width == 0 || height == 0 {
            return Err(GeometryError::InvalidMap(format!(
                "grid must be non-empty, got {width}x{height}"
            )));
        }
        Ok(Self {
            cell_m,
            origin,
            width,
            height,
        })
    }

    /// A grid covering the axis-aligned box `[min, max]` (inclusive of both corners).
    pub fn covering(cell_m: f64, min: [f64; 2], max: [f64; 2]) -> Result<Self, GeometryError> {
        for p in [min, max] {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(GeometryError::NonFinite { x: p[0], y: p[1] });
            }
        }
        let lo = [global_index(min[0], cell_m), global_index(min[1], cell_m)];
        let hi = [global_index(max[0], cell_m), global_index(max[1], cell_m)];
        let width = (hi[0] - lo[0] + 1).max(1) as usize;
        let height = (hi[1] - lo[1] + 1).max(1) as usize;
        Self::new(cell_m, lo, width, height)
    }

    pub fn len(&self) -> usize {
        self.width * self.height
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Global cell index of a world point.
    pub fn global_cell(&self, xy: [f64; 2]) -> [i64; 2] {
        [
            global_index(xy[0], self.cell_m),
            global_index(xy[1], self.cell_m),
        ]
    }

    /// Local `(col, row)` of a global cell, if it lies inside this grid.
    pub fn local_of_global(&self, g: [i64; 2]) -> Option<[usize; 2]> {
        let c = g[0] - self.origin[0];
        let r = g[1] - self.origin[1];
        if c >= 0 && r >= 0 && (c as usize) < self.width && (r as usize) < self.height {
            Some([c as usize, r as usize])
        } else {
            None
        }
    }

    /// Local `(col, row)` of the cell holding a world point, if inside this grid.
    pub fn cell_of(&self, xy: [f64; 2]) -> Option<[usize; 2]> {
        if !(xy[0].is_finite() && xy[1].is_finite()) {
            return None;
        }
        self.local_of_global(self.global_cell(xy))
    }

    pub fn index(&self, cell: [usize; 2]) -> usize {
        cell[1] * self.width + cell[0]
    }

    pub fn cell_at(&self, index: usize) -> [usize; 2] {
        [index % self.width, index / self.width]
    }

    /// World coordinates of a local cell's centre.
    pub fn center(&self, cell: [usize; 2]) -> [f64; 2] {
        [
            (self.origin[0] + cell[0] as i64) as f64 * self.cell_m + 0.5 * self.cell_m,
            (self.origin[1] + cell[1] as i64) as f64 * self.cell_m + 0.5 * self.cell_m,
        ]
    }

    /// World coordinates of the grid's lower-left corner.
    pub fn min_xy(&self) -> [f64; 2] {
        [
            self.origin[0] as f64 * self.cell_m,
            self.origin[1] as f64 * self.cell_m,
        ]
    }

    /// World coordinates of the grid's upper-right corner.
    pub fn max_xy(&self) -> [f64; 2] {
        [
            (self.origin[0] + self.width as i64) as f64 * self.cell_m,
            (self.origin[1] + self.height as i64) as f64 * self.cell_m,
        ]
    }

    /// Local cell for signed local coordinates, if inside.
    pub fn checked(&self, col: i64, row: i64) -> Option<[usize; 2]> {
        if col >= 0 && row >= 0 && (col as usize) < self.width && (row as usize) < self.height {
            Some([col as usize, row as usize])
        } else {
            None
        }
    }

    /// The same cell in another grid on the same lattice.
    pub fn to_other(&self, cell: [usize; 2], other: &GridSpec) -> Option<[usize; 2]> {
        other.local_of_global([
            self.origin[0] + cell[0] as i64,
            self.origin[1] + cell[1] as i64,
        ])
    }
}

fn global_index(x: f64, cell_m: f64) -> i64 {
    (x / cell_m).floor() as i64
}

/// The 4-neighbours of row-major cell `i` in a grid `width` cells wide holding `len` cells:
/// left, right, the row before, the row after (None past an edge). Flood fills walk them in
/// this order.
pub fn four_neighbours(i: usize, width: usize, len: usize) -> [Option<usize>; 4] {
    let x = i % width;
    [
        (x > 0).then(|| i - 1),
        (x + 1 < width).then(|| i + 1),
        (i >= width).then(|| i - width),
        (i + width < len).then(|| i + width),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn world_cell_round_trip_is_exact_on_the_lattice() {
        let g = GridSpec::new(0.05, [-200, -200], 400, 400).unwrap();
        let c = g.cell_of([1.234, -3.21]).unwrap();
        let centre = g.center(c);
        assert!((centre[0] - 1.225).abs() < 1e-12 && (centre[1] + 3.225).abs() < 1e-12);
        assert_eq!(g.cell_of(centre), Some(c));
        assert_eq!(g.cell_of([10.0, 0.0]), None);
        assert_eq!(g.cell_of([f64::NAN, 0.0]), None);
    }

    #[test]
    fn covering_includes_both_corners_and_rejects_bad_input() {
        let g = GridSpec::covering(0.05, [-1.0, 0.0], [1.0, 0.49]).unwrap();
        assert!(g.cell_of([-1.0, 0.0]).is_some());
        assert!(g.cell_of([1.0, 0.49]).is_some());
        assert!(GridSpec::covering(0.05, [f64::INFINITY, 0.0], [1.0, 1.0]).is_err());
        assert!(GridSpec::new(0.0, [0, 0], 1, 1).is_err());
    }

    #[test]
    fn cells_translate_between_grids_on_one_lattice() {
        let a = GridSpec::new(0.05, [0, 0], 10, 10).unwrap();
        let b = GridSpec::new(0.05, [-5, 3], 20, 20).unwrap();
        let cb = a.to_other([2, 4], &b).unwrap();
        assert_eq!(cb, [7, 1]);
        assert_eq!(a.center([2, 4]), b.center(cb));
    }
}
