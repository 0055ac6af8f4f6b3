//! The bytes of `GroundTruth.gt_walkable` (the multi-storey contract) as a [`SpanField`]:
//! per layer a row-major grid of little-endian f32 heights (NaN = not standable) and grades.
//! Anything malformed is refused with what was wrong, never guessed at.

use crate::geometry::{SpanField, SpanLayer};

/// What Python returned, still as bytes: the grid and each layer's (height, grade) bytes.
pub struct WalkableBytes<'a> {
    pub width: usize,
    pub height: usize,
    pub origin: [f64; 2],
    pub cell_m: f64,
    pub layers: Vec<(&'a [u8], &'a [u8])>,
}

fn floats(bytes: &[u8], cells: usize, what: &str) -> Result<Vec<f32>, String> {
    let expected = cells
        .checked_mul(4)
        .ok_or("gt_walkable: the grid is too large")?;
    if bytes.len() != expected {
        return Err(format!(
            "gt_walkable: {what} holds {} bytes, expected {expected} ({cells} cells of 4-byte f32)",
            bytes.len()
        ));
    }
    Ok(bytes
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect())
}

/// The field the bytes describe, or why they do not describe one.
pub fn parse_walkable(raw: &WalkableBytes) -> Result<SpanField, String> {
    let cells = raw
        .width
        .checked_mul(raw.height)
        .ok_or("gt_walkable: the grid is too large")?;
    let mut layers = Vec::with_capacity(raw.layers.len());
    for (k, (height, grade)) in raw.layers.iter().enumerate() {
        layers.push(SpanLayer {
            height: floats(height, cells, &format!("layer {k} height"))?,
            grade: floats(grade, cells, &format!("layer {k} grade"))?,
        });
    }
    SpanField::new(raw.origin, raw.cell_m, raw.width, raw.height, layers)
        .map_err(|e| format!("gt_walkable: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn le(v: &[f32]) -> Vec<u8> {
        v.iter().flat_map(|x| x.to_le_bytes()).collect()
    }

    #[test]
    fn a_two_layer_grid_parses_to_its_spans() {
        let (h0, g0) = (le(&[0.0, 0.175, f32::NAN]), le(&[0.0, 0.7, f32::NAN]));
        let (h1, g1) = (le(&[2.8, f32::NAN, 2.8]), le(&[0.0, 0.0, 0.0]));
        let raw = WalkableBytes {
            width: 3,
            height: 1,
            origin: [1.0, 2.0],
            cell_m: 0.5,
            layers: vec![(&h0, &g0), (&h1, &g1)],
        };
        let f = parse_walkable(&raw).unwrap();
        assert_eq!(f.spans_of(0).count(), 2);
        assert_eq!(f.spans_of(1).collect::<Vec<_>>(), vec![1]);
        assert!((f.grade(1) - 0.7).abs() < 1e-6);
        assert_eq!(f.spans_of(2).collect::<Vec<_>>(), vec![5]);
        assert_eq!(f.centre(5), [2.25, 2.25, 2.799999952316284]);
    }

    #[test]
    fn a_truncated_layer_is_refused_with_its_sizes() {
        let (h0, g0) = (le(&[0.0; 4]), le(&[0.0; 4]));
        let short = &le(&[2.8; 4])[..15];
        let raw = WalkableBytes {
            width: 2,
            height: 2,
            origin: [0.0, 0.0],
            cell_m: 0.05,
            layers: vec![(&h0, &g0), (short, &g0)],
        };
        let err = parse_walkable(&raw).unwrap_err();
        assert_eq!(
            err,
            "gt_walkable: layer 1 height holds 15 bytes, expected 16 (4 cells of 4-byte f32)"
        );
    }

    #[test]
    fn a_negative_cell_or_a_standable_cell_without_a_grade_is_refused() {
        let (h, g) = (le(&[0.0; 4]), le(&[0.0; 4]));
        let mut raw = WalkableBytes {
            width: 2,
            height: 2,
            origin: [0.0, 0.0],
            cell_m: -0.05,
            layers: vec![(&h, &g)],
        };
        let err = parse_walkable(&raw).unwrap_err();
        assert!(
            err.contains("cell size must be positive, got -0.05"),
            "{err}"
        );
        raw.cell_m = 0.05;
        let no_grade = le(&[0.0, f32::NAN, 0.0, 0.0]);
        raw.layers = vec![(&h, &no_grade)];
        let err = parse_walkable(&raw).unwrap_err();
        assert!(err.contains("layer 0 cell 1: grade NaN"), "{err}");
    }
}
