//! The world's walkable surfaces as a layered height field (docs: the multi-storey contract):
//! each grid column lists its standable surfaces, lowest first, as layers of heights (NaN
//! where the layer has no surface there) and grades (rise over run of the surface). A span
//! is one standable surface of one column; spans of 4-neighbour columns connect when the
//! step between them is climbable. Distances over spans are in `span_march.rs`.

use super::GeometryError;

/// One layer of the field: row-major over the grid, `height` NaN where not standable.
#[derive(Debug, Clone, PartialEq)]
pub struct SpanLayer {
    pub height: Vec<f32>,
    pub grade: Vec<f32>,
}

/// A standable surface: `layer * cells + cell`, `cell` row-major.
pub type SpanId = usize;

/// The layered height field of a world's walkable surfaces.
#[derive(Debug, Clone, PartialEq)]
pub struct SpanField {
    origin: [f64; 2],
    cell_m: f64,
    width: usize,
    height: usize,
    layers: Vec<SpanLayer>,
}

/// The four neighbour offsets (column, row) every connection is looked up along.
pub(crate) const NEIGHBOURS: [(i64, i64); 4] = [(-1, 0), (1, 0), (0, -1), (0, 1)];

impl SpanField {
    /// A field over a `width` x `height` grid of `cell_m` cells whose corner is `origin`.
    /// Refused: an empty grid, a cell size that is not a positive number, a layer of the wrong
    /// length, an infinite height, a standable cell whose grade is not a finite number >= 0.
    pub fn new(
        origin: [f64; 2],
        cell_m: f64,
        width: usize,
        height: usize,
        layers: Vec<SpanLayer>,
    ) -> Result<SpanField, GeometryError> {
        let bad = |m: String| Err(GeometryError::InvalidMap(m));
        let Some(cells) = width.checked_mul(height).filter(|&n| n > 0) else {
            return bad(format!(
                "walkable grid of {width}x{height} cells is empty or too large"
            ));
        };
        if !(cell_m.is_finite() && cell_m > 0.0) {
            return bad(format!("walkable cell size must be positive, got {cell_m}"));
        }
        if !(origin[0].is_finite() && origin[1].is_finite()) {
            return Err(GeometryError::NonFinite {
                x: origin[0],
                y: origin[1],
            });
        }
        if layers.is_empty() {
            return bad("walkable field has no layers".into());
        }
        for (k, layer) in layers.iter().enumerate() {
            for got in [layer.height.len(), layer.grade.len()] {
                if got != cells {
                    return Err(GeometryError::GridShape {
                        width,
                        height,
                        expected: cells,
                        got,
                    });
                }
            }
            for (i, (&h, &g)) in layer.height.iter().zip(&layer.grade).enumerate() {
                if h.is_infinite() {
                    return bad(format!("layer {k} cell {i}: height {h} is not finite"));
                }
                let graded = g.is_finite() && g >= 0.0;
                if !h.is_nan() && !graded {
                    return bad(format!(
                        "layer {k} cell {i}: grade {g} of a standable cell must be a finite number >= 0"
                    ));
                }
            }
        }
        Ok(SpanField {
            origin,
            cell_m,
            width,
            height,
            layers,
        })
    }

    pub fn width(&self) -> usize {
        self.width
    }

    pub fn height(&self) -> usize {
        self.height
    }

    pub fn cell_m(&self) -> f64 {
        self.cell_m
    }

    pub fn origin(&self) -> [f64; 2] {
        self.origin
    }

    pub fn cells(&self) -> usize {
        self.width * self.height
    }

    /// Span ids run over `0..span_slots()`; a slot without a surface is not standable.
    pub fn span_slots(&self) -> usize {
        self.layers.len() * self.cells()
    }

    /// Height of the span's surface, metres; `None` when the slot holds no surface.
    pub fn surface(&self, s: SpanId) -> Option<f64> {
        let layer = self.layers.get(s / self.cells())?;
        let h = layer.height[s % self.cells()];
        (!h.is_nan()).then_some(f64::from(h))
    }

    /// Rise over run of the span's surface (0 when it holds none).
    pub fn grade(&self, s: SpanId) -> f64 {
        self.layers
            .get(s / self.cells())
            .map_or(0.0, |l| f64::from(l.grade[s % self.cells()]))
    }

    /// The grid column (row-major cell index) of a span.
    pub fn column(&self, s: SpanId) -> usize {
        s % self.cells()
    }

    /// The cell holding `xy`; `None` off the grid.
    pub fn cell_of(&self, xy: [f64; 2]) -> Option<usize> {
        let c = ((xy[0] - self.origin[0]) / self.cell_m).floor();
        let r = ((xy[1] - self.origin[1]) / self.cell_m).floor();
        if !(c >= 0.0 && r >= 0.0) || c as usize >= self.width || r as usize >= self.height {
            return None;
        }
        Some(r as usize * self.width + c as usize)
    }

    /// `[x, y, z]` of a span: its cell's centre at its surface's height.
    pub fn centre(&self, s: SpanId) -> [f64; 3] {
        let cell = self.column(s);
        let (r, c) = (cell / self.width, cell % self.width);
        [
            self.origin[0] + (c as f64 + 0.5) * self.cell_m,
            self.origin[1] + (r as f64 + 0.5) * self.cell_m,
            self.surface(s).unwrap_or(f64::NAN),
        ]
    }

    /// The standable spans of a column, lowest layer first.
    pub fn spans_of(&self, cell: usize) -> impl Iterator<Item = SpanId> + '_ {
        (0..self.layers.len())
            .map(move |k| k * self.cells() + cell)
            .filter(move |&s| cell < self.cells() && self.surface(s).is_some())
    }

    /// The span of `cell` whose height is nearest `z`, if within `tolerance_m` of it.
    pub fn span_near(&self, cell: usize, z: f64, tolerance_m: f64) -> Option<SpanId> {
        let dz = |s: SpanId| (self.surface(s).unwrap_or(f64::INFINITY) - z).abs();
        self.spans_of(cell)
            .filter(|&s| dz(s) <= tolerance_m)
            .min_by(|&a, &b| dz(a).total_cmp(&dz(b)))
    }

    /// The span whose centre is nearest `p` in 3D among columns within `reach_m` of it
    /// (horizontally), as habitat snaps a point to its navmesh.
    pub fn span_nearest(&self, p: [f64; 3], reach_m: f64) -> Option<SpanId> {
        let reach = (reach_m / self.cell_m).ceil() as i64;
        let c = ((p[0] - self.origin[0]) / self.cell_m).floor() as i64;
        let r = ((p[1] - self.origin[1]) / self.cell_m).floor() as i64;
        let mut best: Option<(f64, SpanId)> = None;
        for nr in (r - reach).max(0)..=(r + reach).min(self.height as i64 - 1) {
            for nc in (c - reach).max(0)..=(c + reach).min(self.width as i64 - 1) {
                for s in self.spans_of(nr as usize * self.width + nc as usize) {
                    let q = self.centre(s);
                    let flat = (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2);
                    let d = flat + (q[2] - p[2]).powi(2);
                    if flat <= reach_m * reach_m && best.is_none_or(|(b, _)| d < b) {
                        best = Some((d, s));
                    }
                }
            }
        }
        best.map(|(_, s)| s)
    }

    /// The span of the column at offset `(dc, dr)` that `s` steps onto: one whose height
    /// differs by at most `max_climb` (the closest in height when several do).
    pub fn neighbour(&self, s: SpanId, (dc, dr): (i64, i64), max_climb: f64) -> Option<SpanId> {
        let h = self.surface(s)?;
        let cell = self.column(s);
        let (c, r) = (
            (cell % self.width) as i64 + dc,
            (cell / self.width) as i64 + dr,
        );
        if c < 0 || r < 0 || c >= self.width as i64 || r >= self.height as i64 {
            return None;
        }
        self.span_near(r as usize * self.width + c as usize, h, max_climb)
    }
}
