//! Guillotine tiling of a rectangle into rooms for the floors of two-storey houses, with a
//! keep rectangle no wall may cross (the upper floor's stairwell and the strip beyond its
//! top), so the stair arrives inside one room by construction.

use super::house::{MIN_ROOM_SIDE_M, snap};
use super::rng::SplitMix64;

/// Half a wall plus a little: how far a wall line stays from the keep rectangle.
const KEEP_MARGIN_M: f64 = 0.1;

fn area(r: &[f64; 4]) -> f64 {
    (r[2] - r[0]) * (r[3] - r[1])
}

fn holds(r: &[f64; 4], keep: &[f64; 4]) -> bool {
    let c = [(keep[0] + keep[2]) / 2.0, (keep[1] + keep[3]) / 2.0];
    c[0] > r[0] && c[0] < r[2] && c[1] > r[1] && c[1] < r[3]
}

/// A cut of `r` across axis `x_axis` (a wall x = cut when true) that leaves both parts at
/// least the minimum room side and, when `r` holds `keep`, misses it.
fn cut(rng: &mut SplitMix64, r: &[f64; 4], x_axis: bool, keep: Option<&[f64; 4]>) -> Option<f64> {
    let (lo, hi) = if x_axis { (r[0], r[2]) } else { (r[1], r[3]) };
    if hi - lo < 2.0 * MIN_ROOM_SIDE_M {
        return None;
    }
    let (min, max) = (lo + MIN_ROOM_SIDE_M, hi - MIN_ROOM_SIDE_M);
    let c = snap(lo + (hi - lo) * rng.range(0.35, 0.65)).clamp(min, max);
    let Some(k) = keep.filter(|k| holds(r, k)) else {
        return Some(c);
    };
    let (klo, khi) = if x_axis { (k[0], k[2]) } else { (k[1], k[3]) };
    let (klo, khi) = (klo - KEEP_MARGIN_M, khi + KEEP_MARGIN_M);
    if c <= klo || c >= khi {
        return Some(c);
    }
    let below = ((klo * 10.0).floor() / 10.0).min(klo);
    let above = ((khi * 10.0).ceil() / 10.0).max(khi);
    let options: Vec<f64> = [below, above]
        .into_iter()
        .filter(|v| *v >= min - 1e-9 && *v <= max + 1e-9)
        .collect();
    options
        .into_iter()
        .min_by(|a, b| (a - c).abs().total_cmp(&(b - c).abs()))
}

/// Split `outline` into `k` rooms (largest first, across its longer side when it can),
/// never cutting through `keep`; None when `k` rooms do not fit.
pub fn split_keeping(
    rng: &mut SplitMix64,
    outline: [f64; 4],
    k: usize,
    keep: Option<[f64; 4]>,
) -> Option<Vec<[f64; 4]>> {
    let mut rects = vec![outline];
    let mut stuck = vec![false];
    while rects.len() < k {
        let idx = (0..rects.len())
            .filter(|&i| !stuck[i])
            .max_by(|&a, &b| area(&rects[a]).total_cmp(&area(&rects[b])).then(b.cmp(&a)))?;
        let r = rects[idx];
        let wide = (r[2] - r[0]) >= (r[3] - r[1]);
        let made = [wide, !wide]
            .into_iter()
            .find_map(|x_axis| cut(rng, &r, x_axis, keep.as_ref()).map(|c| (x_axis, c)));
        let Some((x_axis, c)) = made else {
            stuck[idx] = true;
            continue;
        };
        rects.swap_remove(idx);
        stuck.swap_remove(idx);
        if x_axis {
            rects.push([r[0], r[1], c, r[3]]);
            rects.push([c, r[1], r[2], r[3]]);
        } else {
            rects.push([r[0], r[1], r[2], c]);
            rects.push([r[0], c, r[2], r[3]]);
        }
        stuck.extend([false, false]);
    }
    rects.sort_by(|a, b| a[1].total_cmp(&b[1]).then(a[0].total_cmp(&b[0])));
    Some(rects)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_wall_crosses_the_keep_rectangle() {
        let keep = [0.05, 0.05, 5.6, 1.4];
        for seed in 0..30 {
            let rooms = split_keeping(
                &mut SplitMix64::new(seed),
                [0.0, 0.0, 10.0, 8.0],
                4,
                Some(keep),
            )
            .expect("four rooms fit");
            assert_eq!(rooms.len(), 4);
            let holding = rooms
                .iter()
                .filter(|r| {
                    r[0] <= keep[0] && r[1] <= keep[1] && r[2] >= keep[2] && r[3] >= keep[3]
                })
                .count();
            assert_eq!(holding, 1, "seed {seed}: {rooms:?}");
            let total: f64 = rooms.iter().map(area).sum();
            assert!((total - 80.0).abs() < 1e-9);
            assert!(
                rooms
                    .iter()
                    .all(|r| (r[2] - r[0]).min(r[3] - r[1]) >= MIN_ROOM_SIDE_M - 1e-9)
            );
        }
    }
}
