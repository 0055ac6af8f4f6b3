//! Exact dynamic time warping over Euclidean point distances, and the path clean-up the
//! VLN-CE nDTW definition assumes.

use super::{Point, dist};

/// Drops positions equal to their predecessor. The agent standing still (turning in place,
/// a blocked move) must not stretch the warping; the same holds for repeated reference nodes.
pub fn dedup_consecutive(path: &[Point]) -> Vec<Point> {
    let mut out: Vec<Point> = Vec::with_capacity(path.len());
    for p in path {
        if out.last() != Some(p) {
            out.push(*p);
        }
    }
    out
}

/// Exact DTW cost: the minimum over monotone alignments of the summed point distances.
/// Infinite when either sequence is empty (there is no alignment).
pub fn dtw(a: &[Point], b: &[Point]) -> f64 {
    if a.is_empty() || b.is_empty() {
        return f64::INFINITY;
    }
    // One rolling row: prev[j] = D(i-1, j), row[j] = D(i, j), both offset by one for the
    // empty-prefix border.
    let mut prev = vec![f64::INFINITY; b.len() + 1];
    prev[0] = 0.0;
    let mut row = vec![f64::INFINITY; b.len() + 1];
    for pa in a {
        row[0] = f64::INFINITY;
        for (j, pb) in b.iter().enumerate() {
            let best = prev[j].min(prev[j + 1]).min(row[j]);
            row[j + 1] = dist(*pa, *pb) + best;
        }
        std::mem::swap(&mut prev, &mut row);
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identical_paths_cost_nothing() {
        let p = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]];
        assert_eq!(dtw(&p, &p), 0.0);
    }

    #[test]
    fn one_point_against_a_path_sums_its_distances() {
        // A single query point aligns with every reference point: 0 + 1 + 2 = 3.
        let a = [[0.0, 0.0, 0.0]];
        let b = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]];
        assert_eq!(dtw(&a, &b), 3.0);
        assert_eq!(dtw(&b, &a), 3.0);
    }

    #[test]
    fn empty_has_no_alignment() {
        assert!(dtw(&[], &[[0.0; 3]]).is_infinite());
    }

    #[test]
    fn dedup_keeps_revisits() {
        let p = [
            [0.0; 3],
            [0.0; 3],
            [1.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0; 3],
        ];
        assert_eq!(
            dedup_consecutive(&p),
            vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0; 3]]
        );
    }
}
