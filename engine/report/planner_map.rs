//! The map image of the plan prompt: the dashboard's navigation map (explored free and
//! occupied space, unexplored, trajectory, agent pose and heading, scale bar) drawn square
//! for an MLLM, with a north arrow and high-contrast labels naming the ids the planner can
//! use: places (`pl-`), entities (`en-`) and frontiers (`frontier-<i>`). World +y is up
//! (north), +x right (east), as on the dashboard.

use image::{Rgb, RgbImage};

use super::dashboard_input::NavMapView;
use super::draw::{Color, fill_circle, fill_rect, fill_triangle, line, stroke_rect};
use super::layout::{INK, Rect};
use super::map_panel::{
    FRONTIER, TRAJECTORY, UNKNOWN, View, agent_arrow, bounds_with, draw_grid, scale_bar,
};
use super::text::{Style, draw_line};

const PLACE: Color = Rgb([0, 90, 200]);
const ENTITY: Color = Rgb([200, 0, 140]);
const LABEL_BG: Color = Rgb([255, 255, 255]);

/// What a label marks (its marker shape and colour).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LabelKind {
    Place,
    Entity,
    Frontier,
}

/// One labelled point: the text drawn is the id the planner names (plus, for an entity,
/// its category, cut to fit).
#[derive(Debug, Clone, PartialEq)]
pub struct MapLabel {
    pub kind: LabelKind,
    pub text: String,
    pub xy: [f64; 2],
}

#[derive(Debug, Clone, Default)]
pub struct PlannerMapInput {
    pub nav: NavMapView,
    pub labels: Vec<MapLabel>,
}

/// Where things landed, in pixels of the image (for the caption and for tests).
#[derive(Debug, Clone, Default)]
pub struct PlannerMap {
    pub image: RgbImage,
    pub agent_px: Option<[f64; 2]>,
    /// Each label's marker position and the top-left of its text box, in input order.
    pub labels: Vec<PlacedLabel>,
    /// Metres per pixel (0 when nothing is mapped yet).
    pub m_per_px: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct PlacedLabel {
    pub text: String,
    pub marker_px: [f64; 2],
    pub box_px: [i64; 4],
}

/// Longest label text drawn, characters.
const LABEL_CHARS: usize = 16;

/// Render the map `size` pixels square.
pub fn render_planner_map(m: &PlannerMapInput, size: u32) -> PlannerMap {
    let size = size.max(64);
    let mut img = RgbImage::from_pixel(size, size, UNKNOWN);
    let extra: Vec<[f64; 2]> = m.labels.iter().map(|l| l.xy).collect();
    let Some((lo, hi)) = bounds_with(&m.nav, &extra) else {
        draw_line(&mut img, 12, 12, "no map yet", &Style::bold(INK), 20);
        north_arrow(&mut img);
        return PlannerMap {
            image: img,
            ..PlannerMap::default()
        };
    };
    let side = f64::from(size);
    let span = [hi[0] - lo[0], hi[1] - lo[1]];
    let scale = (side / span[0]).min(side / span[1]);
    let view = View {
        min: lo,
        scale,
        body: Rect {
            x: 0,
            y: 0,
            w: i64::from(size),
            h: i64::from(size),
        },
        offset: [
            (side - span[0] * scale) / 2.0,
            (side - span[1] * scale) / 2.0,
        ],
    };
    draw_grid(&mut img, &view, &m.nav.grid);
    for w in m.nav.trajectory.windows(2) {
        line(
            &mut img,
            view.px(w[0]),
            view.px(w[1]),
            3.0,
            TRAJECTORY,
            None,
        );
    }
    let markers: Vec<[f64; 2]> = m.labels.iter().map(|l| view.px(l.xy)).collect();
    for (l, p) in m.labels.iter().zip(&markers) {
        marker(&mut img, l.kind, *p);
    }
    let agent_px = m.nav.agent.map(|a| view.px(a.xy()));
    if let Some(a) = m.nav.agent {
        agent_arrow(&mut img, view.px(a.xy()), a.yaw_rad);
    }
    let mut taken: Vec<[i64; 4]> = agent_px
        .map(|p| vec![[p[0] as i64 - 14, p[1] as i64 - 14, 28, 28]])
        .unwrap_or_default();
    let mut labels = Vec::new();
    for (l, p) in m.labels.iter().zip(&markers) {
        let b = place_label(&img, &l.text, *p, &taken);
        taken.push(b);
        label_box(&mut img, l.kind, &l.text, b);
        labels.push(PlacedLabel {
            text: l.text.clone(),
            marker_px: *p,
            box_px: b,
        });
    }
    scale_bar(&mut img, &view);
    north_arrow(&mut img);
    PlannerMap {
        image: img,
        agent_px,
        labels,
        m_per_px: 1.0 / scale,
    }
}

fn marker(img: &mut RgbImage, kind: LabelKind, p: [f64; 2]) {
    match kind {
        LabelKind::Place => {
            let (x, y) = (p[0] as i64, p[1] as i64);
            fill_rect(img, x - 6, y - 6, 13, 13, LABEL_BG);
            fill_rect(img, x - 4, y - 4, 9, 9, PLACE);
        }
        LabelKind::Entity => {
            let d = 7.0;
            let v = |dx: f64, dy: f64| [p[0] + dx, p[1] + dy];
            fill_triangle(
                img,
                [v(-d - 2.0, 0.0), v(0.0, -d - 2.0), v(d + 2.0, 0.0)],
                LABEL_BG,
            );
            fill_triangle(
                img,
                [v(-d - 2.0, 0.0), v(0.0, d + 2.0), v(d + 2.0, 0.0)],
                LABEL_BG,
            );
            fill_triangle(img, [v(-d, 0.0), v(0.0, -d), v(d, 0.0)], ENTITY);
            fill_triangle(img, [v(-d, 0.0), v(0.0, d), v(d, 0.0)], ENTITY);
        }
        LabelKind::Frontier => {
            fill_circle(img, p[0], p[1], 7.0, LABEL_BG);
            fill_circle(img, p[0], p[1], 5.0, FRONTIER);
        }
    }
}

/// The label's box `[x, y, w, h]`: right of the marker, else left, above, below — the
/// first that stays inside the image and clear of boxes already placed.
fn place_label(img: &RgbImage, text: &str, p: [f64; 2], taken: &[[i64; 4]]) -> [i64; 4] {
    let s = Style::bold(INK);
    let w = s.char_w() * text.chars().count().min(LABEL_CHARS) as i64 + 6;
    let h = s.line_h() + 4;
    let (x, y) = (p[0] as i64, p[1] as i64);
    let candidates = [
        [x + 10, y - h / 2],
        [x - 10 - w, y - h / 2],
        [x - w / 2, y - 10 - h],
        [x - w / 2, y + 10],
        [x + 10, y - 10 - h],
        [x + 10, y + 10],
        [x - 10 - w, y - 10 - h],
        [x - 10 - w, y + 10],
    ];
    let (iw, ih) = (i64::from(img.width()), i64::from(img.height()));
    let inside = |c: &[i64; 2]| c[0] >= 0 && c[1] >= 0 && c[0] + w <= iw && c[1] + h <= ih;
    let clear = |c: &[i64; 2]| {
        taken.iter().all(|t| {
            c[0] + w <= t[0] || t[0] + t[2] <= c[0] || c[1] + h <= t[1] || t[1] + t[3] <= c[1]
        })
    };
    let pick = candidates
        .iter()
        .find(|c| inside(c) && clear(c))
        .or_else(|| candidates.iter().find(|c| inside(c)))
        .copied()
        .unwrap_or([x.clamp(0, (iw - w).max(0)), y.clamp(0, (ih - h).max(0))]);
    [pick[0], pick[1], w, h]
}

fn label_box(img: &mut RgbImage, kind: LabelKind, text: &str, b: [i64; 4]) {
    let edge = match kind {
        LabelKind::Place => PLACE,
        LabelKind::Entity => ENTITY,
        LabelKind::Frontier => FRONTIER,
    };
    fill_rect(img, b[0], b[1], b[2], b[3], LABEL_BG);
    stroke_rect(img, b[0], b[1], b[2], b[3], 1, edge);
    draw_line(
        img,
        b[0] + 3,
        b[1] + 2,
        text,
        &Style::bold(INK),
        LABEL_CHARS,
    );
}

/// An "N" over an arrow pointing up (+y), in the top-right corner.
fn north_arrow(img: &mut RgbImage) {
    let x = f64::from(img.width()) - 26.0;
    fill_rect(img, x as i64 - 14, 4, 28, 50, LABEL_BG);
    stroke_rect(img, x as i64 - 14, 4, 28, 50, 1, INK);
    fill_triangle(img, [[x, 8.0], [x - 8.0, 24.0], [x + 8.0, 24.0]], INK);
    line(img, [x, 22.0], [x, 32.0], 3.0, INK, None);
    draw_line(img, x as i64 - 4, 34, "N", &Style::bold(INK), 1);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::{CELL_FREE, MapGrid};
    use crate::state::Pose2;

    /// A 4 m x 4 m free room at 0.1 m cells, origin (0, 0); agent at its centre facing +x.
    fn room() -> PlannerMapInput {
        let grid = MapGrid {
            width: 40,
            height: 40,
            cell_m: 0.1,
            origin: [0.0, 0.0],
            cells: vec![CELL_FREE; 1600],
        };
        PlannerMapInput {
            nav: NavMapView {
                grid,
                agent: Some(Pose2 {
                    x_m: 2.0,
                    y_m: 2.0,
                    yaw_rad: 0.0,
                }),
                ..NavMapView::default()
            },
            labels: vec![MapLabel {
                kind: LabelKind::Place,
                text: "pl-0003".into(),
                xy: [3.0, 3.0],
            }],
        }
    }

    #[test]
    fn the_agent_and_a_place_land_where_the_world_frame_puts_them() {
        let map = render_planner_map(&room(), 512);
        assert_eq!(map.image.dimensions(), (512, 512));
        // The window is the 4 m room plus 0.75 m each side: 5.5 m over 512 px.
        let scale = 512.0 / 5.5;
        assert!((map.m_per_px - 1.0 / scale).abs() < 1e-9);
        let px = |x: f64, y: f64| [(x + 0.75) * scale, 512.0 - (y + 0.75) * scale];
        let a = map.agent_px.unwrap();
        assert!((a[0] - 256.0).abs() < 1e-6 && (a[1] - 256.0).abs() < 1e-6);
        // The heading arrow's tip is 16 px along +x (east): the agent's colour there.
        assert_eq!(map.image.get_pixel(256 + 12, 256).0, [20, 24, 30]);
        let want = px(3.0, 3.0);
        let got = &map.labels[0];
        assert!((got.marker_px[0] - want[0]).abs() < 1e-6);
        assert!((got.marker_px[1] - want[1]).abs() < 1e-6);
        let (mx, my) = (want[0] as u32, want[1] as u32);
        assert_eq!(map.image.get_pixel(mx, my).0, PLACE.0, "the place marker");
        // Its label sits to the right of the marker (up and right of the agent).
        assert_eq!(got.box_px[0], want[0] as i64 + 10);
        let cw = Style::bold(INK).char_w();
        assert_eq!(got.box_px[2], 7 * cw + 6, "seven characters fit");
        // North arrow: ink at the arrow's tip region, top-right.
        assert_eq!(map.image.get_pixel(512 - 26, 14).0, INK.0);
        // Free space stays the free colour away from the drawings.
        assert_eq!(map.image.get_pixel(120, 300).0, [252, 252, 250]);
    }

    #[test]
    fn labels_do_not_cover_each_other() {
        let mut m = room();
        m.labels.push(MapLabel {
            kind: LabelKind::Entity,
            text: "en-0004 chair".into(),
            xy: [3.05, 3.0],
        });
        let map = render_planner_map(&m, 512);
        let (a, b) = (map.labels[0].box_px, map.labels[1].box_px);
        let overlap =
            a[0] < b[0] + b[2] && b[0] < a[0] + a[2] && a[1] < b[1] + b[3] && b[1] < a[1] + a[3];
        assert!(!overlap, "{a:?} {b:?}");
    }

    #[test]
    fn an_empty_map_still_renders_at_size() {
        let map = render_planner_map(&PlannerMapInput::default(), 256);
        assert_eq!(map.image.dimensions(), (256, 256));
        assert!(map.agent_px.is_none());
    }
}
