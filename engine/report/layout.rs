//! Where the seven dashboard panels sit and how a panel frame looks.

use image::{Rgb, RgbImage};

use super::draw::{Color, fill_rect, stroke_rect};
use super::text::{Style, draw_line};

pub const WIDTH: u32 = 1560;
pub const HEIGHT: u32 = 900;
pub const BACKGROUND: Color = Rgb([226, 229, 234]);
pub const PANEL: Color = Rgb([255, 255, 255]);
pub const BORDER: Color = Rgb([160, 166, 176]);
pub const INK: Color = Rgb([28, 32, 40]);
pub const MUTED: Color = Rgb([96, 104, 116]);
pub const ACCENT: Color = Rgb([40, 70, 140]);

const GAP: i64 = 8;
pub const TITLE_H: i64 = 28;
pub const PAD: i64 = 8;

#[derive(Debug, Clone, Copy)]
pub struct Rect {
    pub x: i64,
    pub y: i64,
    pub w: i64,
    pub h: i64,
}

impl Rect {
    /// The area below the title bar, inside the padding.
    pub fn body(&self) -> Rect {
        Rect {
            x: self.x + PAD,
            y: self.y + TITLE_H + PAD / 2,
            w: self.w - 2 * PAD,
            h: self.h - TITLE_H - PAD - PAD / 2,
        }
    }
}

pub struct Layout {
    pub status: Rect,
    pub rgb: Rect,
    pub map: Rect,
    pub legend: Rect,
    pub harness: Rect,
    pub task: Rect,
    pub todos: Rect,
}

impl Layout {
    /// Three columns under a status bar: observation and task on the left, the map
    /// and its key in the middle, harness state and TODO memory on the right.
    pub fn standard() -> Self {
        let (w, h) = (i64::from(WIDTH), i64::from(HEIGHT));
        // Status bar: the counters on one row, the current action on the next.
        let top = 96;
        let col_w = [520, 500, w - 520 - 500 - 4 * GAP];
        let x = [GAP, 2 * GAP + col_w[0], 3 * GAP + col_w[0] + col_w[1]];
        let y0 = top + GAP;
        let bottom = h - GAP;
        // The RGB panel keeps the camera's 4:3 aspect across its column.
        let rgb_h = (col_w[0] - 2 * PAD) * 3 / 4 + TITLE_H + PAD + PAD / 2;
        let map_h = col_w[1] - 2 * PAD + TITLE_H + PAD + PAD / 2;
        let harness_h = 380;
        Layout {
            status: Rect {
                x: GAP,
                y: GAP,
                w: w - 2 * GAP,
                h: top - GAP,
            },
            rgb: Rect {
                x: x[0],
                y: y0,
                w: col_w[0],
                h: rgb_h,
            },
            task: Rect {
                x: x[0],
                y: y0 + rgb_h + GAP,
                w: col_w[0],
                h: bottom - (y0 + rgb_h + GAP),
            },
            map: Rect {
                x: x[1],
                y: y0,
                w: col_w[1],
                h: map_h,
            },
            legend: Rect {
                x: x[1],
                y: y0 + map_h + GAP,
                w: col_w[1],
                h: bottom - (y0 + map_h + GAP),
            },
            harness: Rect {
                x: x[2],
                y: y0,
                w: col_w[2],
                h: harness_h,
            },
            todos: Rect {
                x: x[2],
                y: y0 + harness_h + GAP,
                w: col_w[2],
                h: bottom - (y0 + harness_h + GAP),
            },
        }
    }
}

/// Panel background, border and a title bar with the panel's number badge.
pub fn frame(img: &mut RgbImage, r: Rect, number: u8, title: &str) {
    fill_rect(img, r.x, r.y, r.w, r.h, PANEL);
    stroke_rect(img, r.x, r.y, r.w, r.h, 1, BORDER);
    fill_rect(
        img,
        r.x + 1,
        r.y + 1,
        r.w - 2,
        TITLE_H - 1,
        Rgb([238, 241, 246]),
    );
    fill_rect(img, r.x + 1, r.y + TITLE_H, r.w - 2, 1, BORDER);
    badge(img, r.x + 6, r.y + 4, number);
    let s = Style::title(INK);
    draw_line(
        img,
        r.x + 34,
        r.y + 4,
        title,
        &s,
        ((r.w - 40) / s.char_w()).max(0) as usize,
    );
}

fn badge(img: &mut RgbImage, x: i64, y: i64, number: u8) {
    fill_rect(img, x, y, 22, 20, ACCENT);
    let s = Style::bold(Rgb([255, 255, 255]));
    draw_line(img, x + 7, y + 2, &number.to_string(), &s, 2);
}
