//! Integer rasterisation on the cell lattice: Bresenham lines and disk kernels.

/// Visit the cells of the 8-connected Bresenham line from `a` to `b` (both included, `a`
/// first). The visitor returns `false` to stop early.
pub fn bresenham(a: [i64; 2], b: [i64; 2], mut visit: impl FnMut([i64; 2]) -> bool) {
    let dx = (b[0] - a[0]).abs();
    let dy = -(b[1] - a[1]).abs();
    let sx = if a[0] < b[0] { 1 } else { -1 };
    let sy = if a[1] < b[1] { 1 } else { -1 };
    let mut err = dx + dy;
    let [mut x, mut y] = a;
    loop {
        if !visit([x, y]) || (x == b[0] && y == b[1]) {
            return;
        }
        let e2 = 2 * err;
        if e2 >= dy {
            err += dy;
            x += sx;
        }
        if e2 <= dx {
            err += dx;
            y += sy;
        }
    }
}

/// Offsets `(dc, dr)` of the cells whose *square* comes closer than `radius_m` to the centre
/// of cell (0, 0): stamping this kernel around each obstacle cell marks every cell where a
/// disk of that radius centred on the cell centre would touch the obstacle square.
pub fn disk_kernel(radius_m: f64, cell_m: f64) -> Vec<[i64; 2]> {
    let r = (radius_m / cell_m).max(0.0);
    let reach = r.ceil() as i64 + 1;
    let mut out = Vec::new();
    for dr in -reach..=reach {
        for dc in -reach..=reach {
            let gx = (dc.abs() as f64 - 0.5).max(0.0);
            let gy = (dr.abs() as f64 - 0.5).max(0.0);
            if (dc == 0 && dr == 0) || gx.hypot(gy) < r {
                out.push([dc, dr]);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(a: [i64; 2], b: [i64; 2]) -> Vec<[i64; 2]> {
        let mut v = Vec::new();
        bresenham(a, b, |c| {
            v.push(c);
            true
        });
        v
    }

    #[test]
    fn lines_are_connected_and_hit_both_ends() {
        for (a, b) in [
            ([0, 0], [7, 3]),
            ([5, 5], [-2, 9]),
            ([0, 0], [0, -4]),
            ([3, 3], [3, 3]),
        ] {
            let v = line(a, b);
            assert_eq!(v[0], a);
            assert_eq!(*v.last().unwrap(), b);
            let n = (b[0] - a[0]).abs().max((b[1] - a[1]).abs()) as usize + 1;
            assert_eq!(v.len(), n);
            for w in v.windows(2) {
                assert!((w[0][0] - w[1][0]).abs() <= 1 && (w[0][1] - w[1][1]).abs() <= 1);
            }
        }
    }

    #[test]
    fn visitor_can_stop_early() {
        let mut n = 0;
        bresenham([0, 0], [10, 0], |c| {
            n += 1;
            c[0] < 3
        });
        assert_eq!(n, 4);
    }

    #[test]
    fn disk_kernel_matches_the_square_distance_rule() {
        let k = disk_kernel(0.15, 0.05);
        assert!(k.contains(&[3, 0]) && k.contains(&[3, 2]) && k.contains(&[0, -3]));
        assert!(!k.contains(&[4, 0]) && !k.contains(&[3, 3]));
        assert_eq!(disk_kernel(0.0, 0.05), vec![[0, 0]]);
        // Symmetric under the 8 lattice symmetries.
        for &[c, r] in &k {
            assert!(k.contains(&[-c, r]) && k.contains(&[r, c]));
        }
    }
}
