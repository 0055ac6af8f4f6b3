//! Raster primitives on an `RgbImage`, all clipped to the image so that any
//! coordinate (huge, negative, NaN) is safe to pass.

use image::{Rgb, RgbImage};

pub type Color = Rgb<u8>;

/// Fill an axis-aligned rectangle given by its top-left corner and size.
pub fn fill_rect(img: &mut RgbImage, x: i64, y: i64, w: i64, h: i64, c: Color) {
    let (iw, ih) = (i64::from(img.width()), i64::from(img.height()));
    let x0 = x.clamp(0, iw);
    let y0 = y.clamp(0, ih);
    let x1 = x.saturating_add(w).clamp(0, iw);
    let y1 = y.saturating_add(h).clamp(0, ih);
    if x0 >= x1 {
        return;
    }
    // Row slices instead of put_pixel: panels fill most of the canvas every frame.
    let stride = iw as usize * 3;
    let buf: &mut [u8] = img;
    for yy in y0..y1 {
        let row = &mut buf[yy as usize * stride..(yy as usize + 1) * stride];
        for px in row[x0 as usize * 3..x1 as usize * 3].chunks_exact_mut(3) {
            px.copy_from_slice(&c.0);
        }
    }
}

/// One-pixel rectangle outline of the given thickness, drawn inside the rectangle.
pub fn stroke_rect(img: &mut RgbImage, x: i64, y: i64, w: i64, h: i64, t: i64, c: Color) {
    fill_rect(img, x, y, w, t, c);
    fill_rect(img, x, y + h - t, w, t, c);
    fill_rect(img, x, y, t, h, c);
    fill_rect(img, x + w - t, y, t, h, c);
}

pub fn put(img: &mut RgbImage, x: i64, y: i64, c: Color) {
    if x >= 0 && y >= 0 && x < i64::from(img.width()) && y < i64::from(img.height()) {
        img.put_pixel(x as u32, y as u32, c);
    }
}

/// Alpha-blend `c` over the pixel, `a` in 0..=255.
pub fn blend(img: &mut RgbImage, x: i64, y: i64, c: Color, a: u8) {
    if x < 0 || y < 0 || x >= i64::from(img.width()) || y >= i64::from(img.height()) {
        return;
    }
    let p = img.get_pixel_mut(x as u32, y as u32);
    let a = u16::from(a);
    for k in 0..3 {
        p.0[k] = ((u16::from(c.0[k]) * a + u16::from(p.0[k]) * (255 - a)) / 255) as u8;
    }
}

pub fn fill_circle(img: &mut RgbImage, cx: f64, cy: f64, r: f64, c: Color) {
    if !(cx.is_finite() && cy.is_finite() && r.is_finite()) || r <= 0.0 {
        return;
    }
    let (w, h) = (f64::from(img.width()), f64::from(img.height()));
    if cx + r < 0.0 || cy + r < 0.0 || cx - r > w || cy - r > h {
        return;
    }
    let x0 = (cx - r).floor().max(0.0) as i64;
    let x1 = (cx + r).ceil().min(w) as i64;
    let y0 = (cy - r).floor().max(0.0) as i64;
    let y1 = (cy + r).ceil().min(h) as i64;
    for y in y0..y1 {
        for x in x0..x1 {
            let dx = x as f64 + 0.5 - cx;
            let dy = y as f64 + 0.5 - cy;
            if dx * dx + dy * dy <= r * r {
                put(img, x, y, c);
            }
        }
    }
}

pub fn ring(img: &mut RgbImage, cx: f64, cy: f64, r: f64, t: f64, c: Color) {
    if !(cx.is_finite() && cy.is_finite() && r.is_finite()) || r <= 0.0 {
        return;
    }
    let (w, h) = (f64::from(img.width()), f64::from(img.height()));
    if cx + r < 0.0 || cy + r < 0.0 || cx - r > w || cy - r > h {
        return;
    }
    let x0 = (cx - r).floor().max(0.0) as i64;
    let x1 = (cx + r).ceil().min(w) as i64;
    let y0 = (cy - r).floor().max(0.0) as i64;
    let y1 = (cy + r).ceil().min(h) as i64;
    let inner = (r - t).max(0.0);
    for y in y0..y1 {
        for x in x0..x1 {
            let dx = x as f64 + 0.5 - cx;
            let dy = y as f64 + 0.5 - cy;
            let d2 = dx * dx + dy * dy;
            if d2 <= r * r && d2 >= inner * inner {
                put(img, x, y, c);
            }
        }
    }
}

/// Clip a segment to the rectangle [0,w]x[0,h] (Liang-Barsky); None if it misses.
fn clip(p: [f64; 2], q: [f64; 2], w: f64, h: f64) -> Option<([f64; 2], [f64; 2])> {
    if !(p[0].is_finite() && p[1].is_finite() && q[0].is_finite() && q[1].is_finite()) {
        return None;
    }
    let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
    let mut t0 = 0.0f64;
    let mut t1 = 1.0f64;
    for (pk, qk) in [(-dx, p[0]), (dx, w - p[0]), (-dy, p[1]), (dy, h - p[1])] {
        if pk == 0.0 {
            if qk < 0.0 {
                return None;
            }
        } else {
            let r = qk / pk;
            if pk < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
            if t0 > t1 {
                return None;
            }
        }
    }
    Some((
        [p[0] + t0 * dx, p[1] + t0 * dy],
        [p[0] + t1 * dx, p[1] + t1 * dy],
    ))
}

/// A line of the given width (in pixels) from `p` to `q`. `dash` = (on, off) lengths in
/// pixels for a dashed line.
pub fn line(
    img: &mut RgbImage,
    p: [f64; 2],
    q: [f64; 2],
    width: f64,
    c: Color,
    dash: Option<(f64, f64)>,
) {
    let pad = width + 1.0;
    let (w, h) = (f64::from(img.width()), f64::from(img.height()));
    // Clip against a slightly larger box so thick lines reach the border.
    let shift = |a: [f64; 2]| [a[0] + pad, a[1] + pad];
    let Some((a, b)) = clip(shift(p), shift(q), w + 2.0 * pad, h + 2.0 * pad) else {
        return;
    };
    let (a, b) = ([a[0] - pad, a[1] - pad], [b[0] - pad, b[1] - pad]);
    let len = (b[0] - a[0]).hypot(b[1] - a[1]);
    // Where the clipped segment starts along the original one keeps dashes stable.
    let start_off = (a[0] - p[0]).hypot(a[1] - p[1]);
    let n = len.ceil().max(1.0) as i64;
    let r = (width / 2.0).max(0.5);
    for i in 0..=n {
        let t = i as f64 / n as f64;
        if let Some((on, off)) = dash {
            let s = (start_off + t * len) % (on + off);
            if s > on {
                continue;
            }
        }
        let x = a[0] + t * (b[0] - a[0]);
        let y = a[1] + t * (b[1] - a[1]);
        if r <= 0.75 {
            put(img, x.floor() as i64, y.floor() as i64, c);
        } else {
            fill_circle(img, x, y, r, c);
        }
    }
}

/// Filled triangle (used for the agent's heading arrow).
pub fn fill_triangle(img: &mut RgbImage, v: [[f64; 2]; 3], c: Color) {
    if v.iter().any(|p| !(p[0].is_finite() && p[1].is_finite())) {
        return;
    }
    let (w, h) = (f64::from(img.width()), f64::from(img.height()));
    let xmin = v
        .iter()
        .map(|p| p[0])
        .fold(f64::INFINITY, f64::min)
        .max(0.0);
    let xmax = v
        .iter()
        .map(|p| p[0])
        .fold(f64::NEG_INFINITY, f64::max)
        .min(w);
    let ymin = v
        .iter()
        .map(|p| p[1])
        .fold(f64::INFINITY, f64::min)
        .max(0.0);
    let ymax = v
        .iter()
        .map(|p| p[1])
        .fold(f64::NEG_INFINITY, f64::max)
        .min(h);
    if xmin >= xmax || ymin >= ymax {
        return;
    }
    let edge = |a: [f64; 2], b: [f64; 2], p: [f64; 2]| {
        (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
    };
    let area = edge(v[0], v[1], v[2]);
    if area == 0.0 {
        return;
    }
    for y in ymin.floor() as i64..ymax.ceil() as i64 {
        for x in xmin.floor() as i64..xmax.ceil() as i64 {
            let p = [x as f64 + 0.5, y as f64 + 0.5];
            let e0 = edge(v[0], v[1], p) * area.signum();
            let e1 = edge(v[1], v[2], p) * area.signum();
            let e2 = edge(v[2], v[0], p) * area.signum();
            if e0 >= 0.0 && e1 >= 0.0 && e2 >= 0.0 {
                put(img, x, y, c);
            }
        }
    }
}

/// Copy `src` onto `dst` with its top-left at (x, y), clipped. Row copies: the
/// generic `imageops::overlay` is monomorphised into this crate and far slower in
/// unoptimised builds.
pub fn blit(dst: &mut RgbImage, src: &RgbImage, x: i64, y: i64) {
    let (dw, dh) = (i64::from(dst.width()), i64::from(dst.height()));
    let (sw, sh) = (i64::from(src.width()), i64::from(src.height()));
    let x0 = x.clamp(0, dw);
    let x1 = x.saturating_add(sw).clamp(0, dw);
    if x0 >= x1 {
        return;
    }
    let (dstride, sstride) = (dw as usize * 3, sw as usize * 3);
    let sx0 = (x0 - x) as usize * 3;
    let n = (x1 - x0) as usize * 3;
    let sbuf: &[u8] = src;
    let dbuf: &mut [u8] = dst;
    for yy in y.clamp(0, dh)..y.saturating_add(sh).clamp(0, dh) {
        let sy = (yy - y) as usize;
        let d = yy as usize * dstride + x0 as usize * 3;
        let s = sy * sstride + sx0;
        dbuf[d..d + n].copy_from_slice(&sbuf[s..s + n]);
    }
}

/// Bilinear resample of an RGB buffer (row-major, `w x h x 3`, length checked by the
/// caller) to `dw x dh`.
pub fn resize_bilinear(rgb: &[u8], w: u32, h: u32, dw: u32, dh: u32) -> RgbImage {
    let mut out = RgbImage::new(dw.max(1), dh.max(1));
    if w == 0 || h == 0 || rgb.len() < w as usize * h as usize * 3 {
        return out;
    }
    let (w, h) = (w as usize, h as usize);
    let sx = w as f64 / f64::from(dw.max(1));
    let sy = h as f64 / f64::from(dh.max(1));
    let ow = out.width() as usize;
    let buf: &mut [u8] = &mut out;
    for (oy, row) in buf.chunks_exact_mut(ow * 3).enumerate() {
        let fy = ((oy as f64 + 0.5) * sy - 0.5).clamp(0.0, (h - 1) as f64);
        let (y0, ty) = (fy.floor() as usize, fy - fy.floor());
        let y1 = (y0 + 1).min(h - 1);
        for (ox, px) in row.chunks_exact_mut(3).enumerate() {
            let fx = ((ox as f64 + 0.5) * sx - 0.5).clamp(0.0, (w - 1) as f64);
            let (x0, tx) = (fx.floor() as usize, fx - fx.floor());
            let x1 = (x0 + 1).min(w - 1);
            for k in 0..3 {
                let at = |x: usize, y: usize| f64::from(rgb[(y * w + x) * 3 + k]);
                let top = at(x0, y0) * (1.0 - tx) + at(x1, y0) * tx;
                let bot = at(x0, y1) * (1.0 - tx) + at(x1, y1) * tx;
                px[k] = (top * (1.0 - ty) + bot * ty).round() as u8;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn far_away_and_nan_geometry_is_ignored() {
        let mut img = RgbImage::new(20, 20);
        let white = Rgb([255, 255, 255]);
        line(&mut img, [-1e12, -1e12], [1e12, 1e12], 3.0, white, None);
        line(&mut img, [f64::NAN, 0.0], [5.0, 5.0], 1.0, white, None);
        fill_circle(&mut img, 1e300, 0.0, 1e300, white);
        fill_triangle(
            &mut img,
            [[0.0, 0.0], [f64::INFINITY, 0.0], [0.0, 3.0]],
            white,
        );
        fill_rect(&mut img, i64::MIN, i64::MIN, i64::MAX, i64::MAX, white);
        assert_eq!(*img.get_pixel(19, 19), white);
    }

    #[test]
    fn blit_clips_and_resize_keeps_flat_colour() {
        let src = resize_bilinear(&[10, 20, 30].repeat(16), 4, 4, 7, 3);
        assert_eq!(src.dimensions(), (7, 3));
        assert!(src.pixels().all(|p| p.0 == [10, 20, 30]));
        let mut dst = RgbImage::new(5, 5);
        blit(&mut dst, &src, 3, -1);
        assert_eq!(dst.get_pixel(4, 0).0, [10, 20, 30]);
        assert_eq!(dst.get_pixel(2, 0).0, [0, 0, 0]);
        assert_eq!(dst.get_pixel(4, 2).0, [0, 0, 0]);
        blit(&mut dst, &src, -100, 100);
    }

    #[test]
    fn diagonal_line_crosses_the_image() {
        let mut img = RgbImage::new(20, 20);
        line(
            &mut img,
            [-100.0, -100.0],
            [100.0, 100.0],
            1.0,
            Rgb([9, 9, 9]),
            None,
        );
        assert_eq!(*img.get_pixel(10, 10), Rgb([9, 9, 9]));
        assert_eq!(*img.get_pixel(3, 15), Rgb([0, 0, 0]));
    }
}
