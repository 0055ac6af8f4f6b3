//! Dashboard panel 3 (navigation map) and panel 4 (its key). World frame: x right,
//! y up on screen; one scale for both axes so that distances read true.

use image::{Rgb, RgbImage};

use super::dashboard_input::{CELL_FREE, CELL_OCCUPIED, MapGrid, NavMapView};
use super::draw::{Color, blit, fill_circle, fill_rect, fill_triangle, line, ring, stroke_rect};
use super::layout::{INK, MUTED, Rect, frame};
use super::text::{Style, draw_line};

pub(super) const UNKNOWN: Color = Rgb([206, 209, 214]);
pub(super) const FREE: Color = Rgb([252, 252, 250]);
pub(super) const OCCUPIED: Color = Rgb([52, 56, 64]);
pub(super) const TRAJECTORY: Color = Rgb([30, 110, 230]);
const PLAN: Color = Rgb([245, 140, 0]);
pub(super) const FRONTIER: Color = Rgb([20, 170, 90]);
const PAST_TARGET: Color = Rgb([150, 60, 190]);
const TARGET: Color = Rgb([220, 20, 60]);
const AGENT: Color = Rgb([20, 24, 30]);
const AGENT_EDGE: Color = Rgb([255, 220, 0]);

/// World-to-pixel transform of the map body.
pub(super) struct View {
    pub(super) min: [f64; 2],
    pub(super) scale: f64,
    pub(super) body: Rect,
    pub(super) offset: [f64; 2],
}

impl View {
    pub(super) fn px(&self, p: [f64; 2]) -> [f64; 2] {
        [
            self.body.x as f64 + self.offset[0] + (p[0] - self.min[0]) * self.scale,
            (self.body.y + self.body.h) as f64 - self.offset[1] - (p[1] - self.min[1]) * self.scale,
        ]
    }
    fn world(&self, x: f64, y: f64) -> [f64; 2] {
        [
            self.min[0] + (x - self.body.x as f64 - self.offset[0]) / self.scale,
            self.min[1] + ((self.body.y + self.body.h) as f64 - self.offset[1] - y) / self.scale,
        ]
    }
}

fn grid_valid(g: &MapGrid) -> bool {
    g.width > 0
        && g.height > 0
        && g.cell_m.is_finite()
        && g.cell_m > 0.0
        && g.origin.iter().all(|c| c.is_finite())
        && g.cells.len() as u64 == u64::from(g.width) * u64::from(g.height)
}

fn finite(p: &[f64; 2]) -> bool {
    p[0].is_finite() && p[1].is_finite()
}

/// Margin around the explored area, metres: room to see what lies just beyond it.
const MARGIN_M: f64 = 0.75;
/// Smallest window, metres, so a lone agent is not drawn at infinite zoom.
const MIN_SPAN_M: f64 = 4.0;

/// The world rectangle of the grid's known (free or occupied) cells, if any.
fn explored_extent(g: &MapGrid) -> Option<([f64; 2], [f64; 2])> {
    if !grid_valid(g) {
        return None;
    }
    let w = g.width as usize;
    let (mut c0, mut c1, mut r0, mut r1) = (usize::MAX, 0, usize::MAX, 0);
    for (r, row) in g.cells.chunks(w).enumerate() {
        let Some(first) = row
            .iter()
            .position(|&c| c == CELL_FREE || c == CELL_OCCUPIED)
        else {
            continue;
        };
        let last = row
            .iter()
            .rposition(|&c| c == CELL_FREE || c == CELL_OCCUPIED)
            .unwrap_or(first);
        c0 = c0.min(first);
        c1 = c1.max(last);
        r0 = r0.min(r);
        r1 = r1.max(r);
    }
    (c0 <= c1).then(|| {
        (
            [
                g.origin[0] + c0 as f64 * g.cell_m,
                g.origin[1] + r0 as f64 * g.cell_m,
            ],
            [
                g.origin[0] + (c1 + 1) as f64 * g.cell_m,
                g.origin[1] + (r1 + 1) as f64 * g.cell_m,
            ],
        )
    })
}

/// The world rectangle to show: the explored part of the grid and every drawn point, with
/// a margin. The unexplored rest of the grid is left out, so the house fills the panel.
fn bounds(m: &NavMapView) -> Option<([f64; 2], [f64; 2])> {
    bounds_with(m, &[])
}

/// `bounds` with `extra` points that must be in view too (labelled places and entities).
pub(super) fn bounds_with(m: &NavMapView, extra: &[[f64; 2]]) -> Option<([f64; 2], [f64; 2])> {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    let mut add = |p: [f64; 2]| {
        if finite(&p) {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
    };
    if let Some((a, b)) = explored_extent(&m.grid) {
        add(a);
        add(b);
    }
    let points = m
        .trajectory
        .iter()
        .chain(&m.past_targets)
        .chain(&m.path)
        .chain(&m.frontiers);
    for p in points.chain(m.current_target.iter()).chain(extra) {
        add(*p);
    }
    if let Some(a) = m.agent {
        add(a.xy());
    }
    if !lo[0].is_finite() || !hi[0].is_finite() {
        return None;
    }
    for k in 0..2 {
        let c = (lo[k] + hi[k]) / 2.0;
        let half = ((hi[k] - lo[k]) / 2.0 + MARGIN_M).max(MIN_SPAN_M / 2.0);
        lo[k] = c - half;
        hi[k] = c + half;
    }
    Some((lo, hi))
}

pub fn map(img: &mut RgbImage, r: Rect, m: &NavMapView) {
    let title = match &m.floor {
        Some(floor) => format!("Navigation map, {floor}"),
        None => "Navigation map".to_string(),
    };
    frame(img, r, 3, &title);
    let body = r.body();
    fill_rect(img, body.x, body.y, body.w, body.h, UNKNOWN);
    let Some((lo, hi)) = bounds(m) else {
        draw_line(
            img,
            body.x + 12,
            body.y + 12,
            "no map yet",
            &Style::body(INK),
            20,
        );
        return;
    };
    let span = [hi[0] - lo[0], hi[1] - lo[1]];
    let scale = (body.w as f64 / span[0]).min(body.h as f64 / span[1]);
    if !(scale.is_finite() && scale > 0.0) {
        draw_line(
            img,
            body.x + 12,
            body.y + 12,
            "map extent too large",
            &Style::body(INK),
            30,
        );
        return;
    }
    let offset = [
        (body.w as f64 - span[0] * scale) / 2.0,
        (body.h as f64 - span[1] * scale) / 2.0,
    ];
    // Draw into an image of the body's size, so overlays are clipped to the panel.
    let local = Rect {
        x: 0,
        y: 0,
        w: body.w,
        h: body.h,
    };
    let view = View {
        min: lo,
        scale,
        body: local,
        offset,
    };
    let mut sub = RgbImage::from_pixel(body.w.max(1) as u32, body.h.max(1) as u32, UNKNOWN);
    draw_grid(&mut sub, &view, &m.grid);
    for w in m.trajectory.windows(2) {
        line(
            &mut sub,
            view.px(w[0]),
            view.px(w[1]),
            2.5,
            TRAJECTORY,
            None,
        );
    }
    for w in m.path.windows(2) {
        line(
            &mut sub,
            view.px(w[0]),
            view.px(w[1]),
            2.5,
            PLAN,
            Some((7.0, 5.0)),
        );
    }
    for f in &m.frontiers {
        let p = view.px(*f);
        fill_circle(&mut sub, p[0], p[1], 4.0, FRONTIER);
    }
    for t in &m.past_targets {
        let p = view.px(*t);
        ring(&mut sub, p[0], p[1], 6.0, 2.0, PAST_TARGET);
    }
    if let Some(t) = m.current_target {
        target_marker(&mut sub, view.px(t));
    }
    if let Some(a) = m.agent {
        agent_arrow(&mut sub, view.px(a.xy()), a.yaw_rad);
    }
    scale_bar(&mut sub, &view);
    blit(img, &sub, body.x, body.y);
    stroke_rect(img, body.x, body.y, body.w, body.h, 1, MUTED);
}

pub(super) fn draw_grid(img: &mut RgbImage, v: &View, g: &MapGrid) {
    if !grid_valid(g) {
        return;
    }
    // The grid is axis-aligned with the view, so the cell column depends only on the
    // pixel column and the cell row only on the pixel row.
    let cell_of = |w: f64, o: f64, n: u32| {
        let k = ((w - o) / g.cell_m).floor();
        (k >= 0.0 && k < f64::from(n)).then_some(k as usize)
    };
    let (iw, ih) = (img.width() as usize, img.height() as usize);
    let cols: Vec<Option<usize>> = (0..iw)
        .map(|x| cell_of(v.world(x as f64 + 0.5, 0.0)[0], g.origin[0], g.width))
        .collect();
    let gw = g.width as usize;
    let buf: &mut [u8] = img;
    for y in 0..ih {
        let Some(j) = cell_of(v.world(0.0, y as f64 + 0.5)[1], g.origin[1], g.height) else {
            continue;
        };
        let row = &g.cells[j * gw..(j + 1) * gw];
        for (x, col) in cols.iter().enumerate() {
            let Some(i) = col else { continue };
            let c = match row[*i] {
                CELL_FREE => FREE,
                CELL_OCCUPIED => OCCUPIED,
                _ => continue,
            };
            buf[(y * iw + x) * 3..(y * iw + x) * 3 + 3].copy_from_slice(&c.0);
        }
    }
}

fn target_marker(img: &mut RgbImage, p: [f64; 2]) {
    fill_circle(img, p[0], p[1], 8.0, Rgb([255, 255, 255]));
    fill_circle(img, p[0], p[1], 6.0, TARGET);
    line(
        img,
        [p[0] - 12.0, p[1]],
        [p[0] + 12.0, p[1]],
        2.0,
        TARGET,
        None,
    );
    line(
        img,
        [p[0], p[1] - 12.0],
        [p[0], p[1] + 12.0],
        2.0,
        TARGET,
        None,
    );
}

/// The agent as an arrow pointing along its heading (yaw CCW from +x; screen y is flipped).
pub(super) fn agent_arrow(img: &mut RgbImage, p: [f64; 2], yaw: f64) {
    let yaw = if yaw.is_finite() { yaw } else { 0.0 };
    let (s, c) = yaw.sin_cos();
    let dir = [c, -s];
    let side = [s, c];
    let tip = [p[0] + 16.0 * dir[0], p[1] + 16.0 * dir[1]];
    let back = |k: f64| {
        [
            p[0] - 8.0 * dir[0] + k * 6.5 * side[0],
            p[1] - 8.0 * dir[1] + k * 6.5 * side[1],
        ]
    };
    let grow = |q: [f64; 2], by: f64| [p[0] + (q[0] - p[0]) * by, p[1] + (q[1] - p[1]) * by];
    fill_triangle(
        img,
        [
            grow(tip, 1.25),
            grow(back(1.0), 1.25),
            grow(back(-1.0), 1.25),
        ],
        AGENT_EDGE,
    );
    fill_triangle(img, [tip, back(1.0), back(-1.0)], AGENT);
}

/// A bar of a round length (0.5, 1, 2, 5 ... m) about 80 px long.
pub(super) fn scale_bar(img: &mut RgbImage, v: &View) {
    let want_m = 80.0 / v.scale;
    let mut len_m = 0.5;
    for cand in [
        0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0,
    ] {
        if cand <= want_m {
            len_m = cand;
        }
    }
    let px = len_m * v.scale;
    let x0 = (v.body.x + 10) as f64;
    let y0 = (v.body.y + v.body.h - 14) as f64;
    fill_rect(
        img,
        x0 as i64 - 4,
        y0 as i64 - 20,
        px as i64 + 8,
        28,
        Rgb([255, 255, 255]),
    );
    line(img, [x0, y0], [x0 + px, y0], 3.0, INK, None);
    line(img, [x0, y0 - 5.0], [x0, y0 + 3.0], 2.0, INK, None);
    line(
        img,
        [x0 + px, y0 - 5.0],
        [x0 + px, y0 + 3.0],
        2.0,
        INK,
        None,
    );
    draw_line(
        img,
        x0 as i64,
        y0 as i64 - 20,
        &format!("{len_m} m"),
        &Style::body(INK),
        10,
    );
}

pub fn legend(img: &mut RgbImage, r: Rect) {
    frame(img, r, 4, "Map key");
    let b = r.body();
    let s = Style::body(INK);
    let row_h = 26;
    let col_w = b.w / 2;
    let items: [(&str, Swatch); 9] = [
        ("agent (heading arrow)", Swatch::Agent),
        ("current target", Swatch::Target),
        ("past targets", Swatch::PastTarget),
        ("trajectory (path taken)", Swatch::Line(TRAJECTORY, false)),
        ("planned path", Swatch::Line(PLAN, true)),
        ("frontiers", Swatch::Dot(FRONTIER)),
        ("obstacles (occupied)", Swatch::Cell(OCCUPIED)),
        ("explored free space", Swatch::Cell(FREE)),
        ("unexplored", Swatch::Cell(UNKNOWN)),
    ];
    for (i, (label, sw)) in items.iter().enumerate() {
        let col = (i % 2) as i64;
        let row = (i / 2) as i64;
        let x = b.x + col * col_w;
        let y = b.y + row * row_h;
        if y + row_h > b.y + b.h {
            break;
        }
        swatch(img, x, y, *sw);
        draw_line(
            img,
            x + 40,
            y + 3,
            label,
            &s,
            ((col_w - 44) / s.char_w()).max(0) as usize,
        );
    }
    let y = b.y + 5 * row_h + 6;
    if y + 2 * s.line_h() <= b.y + b.h {
        let note = Style::body(MUTED);
        draw_line(
            img,
            b.x,
            y,
            "Geometric navigation map; the ST graph is",
            &note,
            70,
        );
        draw_line(
            img,
            b.x,
            y + s.line_h(),
            "summarised by counts in panel 5.",
            &note,
            70,
        );
    }
}

#[derive(Clone, Copy)]
enum Swatch {
    Agent,
    Target,
    PastTarget,
    Line(Color, bool),
    Dot(Color),
    Cell(Color),
}

fn swatch(img: &mut RgbImage, x: i64, y: i64, sw: Swatch) {
    let (cx, cy) = (x as f64 + 16.0, y as f64 + 11.0);
    match sw {
        Swatch::Agent => agent_arrow(img, [cx - 2.0, cy], 0.0),
        Swatch::Target => target_marker(img, [cx, cy]),
        Swatch::PastTarget => ring(img, cx, cy, 6.0, 2.0, PAST_TARGET),
        Swatch::Line(c, dashed) => line(
            img,
            [cx - 14.0, cy],
            [cx + 14.0, cy],
            2.5,
            c,
            dashed.then_some((7.0, 5.0)),
        ),
        Swatch::Dot(c) => fill_circle(img, cx, cy, 4.0, c),
        Swatch::Cell(c) => {
            fill_rect(img, x + 4, y + 2, 24, 18, c);
            stroke_rect(img, x + 4, y + 2, 24, 18, 1, MUTED);
        }
    }
}
