//! Text on the dashboard with the pre-rasterised Noto Sans Mono bitmaps of the
//! `noto-sans-mono-bitmap` crate: no font files, no system fonts, works offline.
//! The font is monospaced, so wrapping is a count of characters.

use image::RgbImage;
use noto_sans_mono_bitmap::{FontWeight, RasterHeight, get_raster, get_raster_width};

use super::draw::{Color, blend};

#[derive(Debug, Clone, Copy)]
pub struct Style {
    pub size: Size,
    pub bold: bool,
    pub color: Color,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Size {
    Body,
    Title,
}

impl Style {
    pub fn body(color: Color) -> Self {
        Self {
            size: Size::Body,
            bold: false,
            color,
        }
    }
    pub fn bold(color: Color) -> Self {
        Self {
            size: Size::Body,
            bold: true,
            color,
        }
    }
    pub fn title(color: Color) -> Self {
        Self {
            size: Size::Title,
            bold: true,
            color,
        }
    }
    fn raster(&self) -> (FontWeight, RasterHeight) {
        let weight = if self.bold {
            FontWeight::Bold
        } else {
            FontWeight::Regular
        };
        let height = match self.size {
            Size::Body => RasterHeight::Size16,
            Size::Title => RasterHeight::Size20,
        };
        (weight, height)
    }
    pub fn char_w(&self) -> i64 {
        let (w, h) = self.raster();
        get_raster_width(w, h) as i64
    }
    pub fn line_h(&self) -> i64 {
        self.raster().1.val() as i64
    }
}

/// Characters that fit in `width_px`.
pub fn chars_fitting(style: &Style, width_px: i64) -> usize {
    (width_px / style.char_w().max(1)).max(0) as usize
}

/// Draw one line of text starting at (x, y) (top-left), at most `max_chars`
/// characters; a longer text ends with "~" so that truncation is visible.
/// Returns the pixel width drawn.
pub fn draw_line(
    img: &mut RgbImage,
    x: i64,
    y: i64,
    text: &str,
    style: &Style,
    max_chars: usize,
) -> i64 {
    let (weight, height) = style.raster();
    let cw = style.char_w();
    let chars: Vec<char> = text.chars().map(printable).collect();
    let truncated = chars.len() > max_chars;
    let shown = if truncated {
        max_chars.saturating_sub(1)
    } else {
        chars.len()
    };
    let mut cx = x;
    let glyphs = chars
        .iter()
        .take(shown)
        .copied()
        .chain(truncated.then_some('~'));
    for c in glyphs {
        let raster = get_raster(c, weight, height).or_else(|| get_raster('?', weight, height));
        if let Some(r) = raster {
            for (row, line) in r.rows().enumerate() {
                for (col, &a) in line.iter().enumerate() {
                    if a > 0 {
                        blend(img, cx + col as i64, y + row as i64, style.color, a);
                    }
                }
            }
        }
        cx += cw;
    }
    cx - x
}

/// Tabs and control characters would render as boxes; show them as spaces.
fn printable(c: char) -> char {
    if c.is_control() { ' ' } else { c }
}

/// Greedy word wrap to lines of at most `width` characters; words longer than a
/// line are split. Newlines in the text start new lines.
pub fn wrap(text: &str, width: usize) -> Vec<String> {
    let width = width.max(1);
    let mut out = Vec::new();
    for para in text.split('\n') {
        let mut line = String::new();
        let mut line_len = 0usize;
        for word in para.split_whitespace() {
            let mut word: Vec<char> = word.chars().collect();
            while word.len() > width {
                if line_len > 0 {
                    out.push(std::mem::take(&mut line));
                    line_len = 0;
                }
                out.push(word.drain(..width).collect());
            }
            let wl = word.len();
            if wl == 0 {
                continue;
            }
            if line_len > 0 && line_len + 1 + wl > width {
                out.push(std::mem::take(&mut line));
                line_len = 0;
            }
            if line_len > 0 {
                line.push(' ');
                line_len += 1;
            }
            line.extend(word);
            line_len += wl;
        }
        out.push(line);
    }
    out
}

/// A column of text inside a box: draws wrapped paragraphs top to bottom and
/// stops with a "..." line when the box is full.
pub struct TextCursor {
    pub x: i64,
    pub y: i64,
    pub width: i64,
    pub bottom: i64,
    full: bool,
}

impl TextCursor {
    pub fn new(x: i64, y: i64, width: i64, bottom: i64) -> Self {
        Self {
            x,
            y,
            width,
            bottom,
            full: false,
        }
    }

    pub fn remaining(&self) -> i64 {
        self.bottom - self.y
    }

    /// Draw `text` wrapped to the box width, with an indent for continuation lines.
    /// At most `max_lines` lines of this paragraph are shown.
    pub fn para(
        &mut self,
        img: &mut RgbImage,
        text: &str,
        style: &Style,
        indent_px: i64,
        max_lines: usize,
    ) {
        if self.full {
            return;
        }
        // Every line is wrapped to the indented width so continuation lines fit; the
        // first line simply starts at the left edge.
        let cont_chars = chars_fitting(style, self.width - indent_px);
        let lines: Vec<(i64, String)> = wrap(text, cont_chars)
            .into_iter()
            .enumerate()
            .map(|(i, l)| (if i == 0 { 0 } else { indent_px }, l))
            .collect();
        let n = lines.len();
        for (i, (ind, l)) in lines.into_iter().enumerate() {
            if self.y + 2 * style.line_h() > self.bottom {
                self.ellipsis(img, style);
                return;
            }
            let clipped = i + 1 == max_lines && n > max_lines;
            let text = if clipped { format!("{l} ...") } else { l };
            draw_line(
                img,
                self.x + ind,
                self.y,
                &text,
                style,
                chars_fitting(style, self.width - ind),
            );
            self.y += style.line_h();
            if clipped {
                break;
            }
        }
    }

    /// One line, truncated with "~" rather than wrapped.
    pub fn line(&mut self, img: &mut RgbImage, text: &str, style: &Style) {
        if self.full {
            return;
        }
        if self.y + 2 * style.line_h() > self.bottom {
            self.ellipsis(img, style);
            return;
        }
        draw_line(
            img,
            self.x,
            self.y,
            text,
            style,
            chars_fitting(style, self.width),
        );
        self.y += style.line_h();
    }

    pub fn gap(&mut self, px: i64) {
        self.y += px;
    }

    fn ellipsis(&mut self, img: &mut RgbImage, style: &Style) {
        if !self.full && self.y + style.line_h() <= self.bottom {
            draw_line(img, self.x, self.y, "...", style, 3);
        }
        self.full = true;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_respects_width_and_splits_long_words() {
        let lines = wrap(
            "go to the kitchen and find a verylongwordthatdoesnotfit",
            10,
        );
        assert!(lines.iter().all(|l| l.chars().count() <= 10), "{lines:?}");
        assert_eq!(lines[0], "go to the");
        assert!(lines.concat().contains("verylongwo"));
    }

    #[test]
    fn wrap_keeps_newlines_and_empty_text() {
        assert_eq!(wrap("a\nb", 5), vec!["a", "b"]);
        assert_eq!(wrap("", 5), vec![""]);
    }

    #[test]
    fn truncated_line_is_bounded() {
        let mut img = RgbImage::new(50, 20);
        let s = Style::body(image::Rgb([255, 255, 255]));
        let w = draw_line(&mut img, 0, 0, &"x".repeat(1000), &s, 3);
        assert_eq!(w, 3 * s.char_w());
        assert!(img.pixels().any(|p| p.0[0] > 0));
    }
}
