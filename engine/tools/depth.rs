//! Boxes and depth readings: the planner's 0..1000 box scale, where on a box depth is read,
//! and the depth tool's feedback.

use serde_json::{Value, json};

use crate::harness::Grounding;
use crate::state::DepthStats;
use crate::state::Frame;
use crate::tool_api::Feedback;

/// Pixel box -> the planner's 0..1000 scale (paper Execution Contract).
pub fn to_normalized(b: [f64; 4], w: u32, h: u32) -> [f64; 4] {
    let (w, h) = (w as f64, h as f64);
    [
        (b[0] * 1000.0 / w).round(),
        (b[1] * 1000.0 / h).round(),
        (b[2] * 1000.0 / w).round(),
        (b[3] * 1000.0 / h).round(),
    ]
}

/// 0..1000 box -> pixels: x_px = W x / 1000, y_px = H y / 1000.
pub fn to_pixels(b: [f64; 4], w: u32, h: u32) -> [f64; 4] {
    let (w, h) = (w as f64, h as f64);
    [
        b[0] * w / 1000.0,
        b[1] * h / 1000.0,
        b[2] * w / 1000.0,
        b[3] * h / 1000.0,
    ]
}

/// The anchor of a box where depth is read: its centre, clamped into the image.
pub fn anchor(b: [f64; 4], w: u32, h: u32) -> [u32; 2] {
    let u = ((b[0] + b[2]) / 2.0).clamp(0.0, (w.saturating_sub(1)) as f64);
    let v = ((b[1] + b[3]) / 2.0).clamp(0.0, (h.saturating_sub(1)) as f64);
    [u as u32, v as u32]
}

/// Where the stop check reads depth on a planner's box: the midpoint of its bottom edge
/// (one row inside), where an object meets the floor. The centre of a box around a chair
/// or a table often falls through the object onto the wall behind it.
pub fn bottom_anchor(b: [f64; 4], w: u32, h: u32) -> [u32; 2] {
    let u = ((b[0] + b[2]) / 2.0).clamp(0.0, (w.saturating_sub(1)) as f64);
    let v = (b[3] - 1.0)
        .max(b[1])
        .clamp(0.0, (h.saturating_sub(1)) as f64);
    [u as u32, v as u32]
}

/// The pixel query_depth measures: a given box's anchor, a given pixel, the grounding's
/// anchor, or the image centre.
pub fn pixel_arg(args: &Value, frame: &Frame, g: Option<&Grounding>) -> [u32; 2] {
    if let Some(b) = args
        .get("bbox_2d")
        .and_then(|b| serde_json::from_value::<[f64; 4]>(b.clone()).ok())
    {
        return anchor(
            to_pixels(b, frame.width, frame.height),
            frame.width,
            frame.height,
        );
    }
    if let Some(p) = args
        .get("pixel")
        .and_then(|b| serde_json::from_value::<[u32; 2]>(b.clone()).ok())
    {
        return [
            p[0].min(frame.width.saturating_sub(1)),
            p[1].min(frame.height.saturating_sub(1)),
        ];
    }
    g.map(|g| g.anchor_px)
        .unwrap_or([frame.width / 2, frame.height / 2])
}

pub fn depth_feedback(
    tool: &str,
    obs_id: &str,
    px: [u32; 2],
    s: DepthStats,
    std_max: f64,
) -> Feedback {
    Feedback::ok(tool)
        .with("observation_id", obs_id.to_string())
        .with("pixel", json!(px))
        .with("median_m", s.median)
        .with("std_m", s.std)
        .with("valid", s.valid)
        .with("reliable", s.valid > 0 && s.std <= std_max)
        .evidence(obs_id.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalized_boxes_round_trip_through_pixels() {
        let px = to_pixels([350.0, 200.0, 600.0, 800.0], 640, 480);
        assert_eq!(px, [224.0, 96.0, 384.0, 384.0]);
        assert_eq!(to_normalized(px, 640, 480), [350.0, 200.0, 600.0, 800.0]);
    }

    #[test]
    fn anchors_are_box_centres_clamped_to_the_image() {
        assert_eq!(anchor([10.0, 20.0, 30.0, 60.0], 640, 480), [20, 40]);
        assert_eq!(anchor([630.0, 470.0, 900.0, 900.0], 640, 480), [639, 479]);
    }

    #[test]
    fn stop_anchors_are_bottom_edge_midpoints_inside_the_box() {
        assert_eq!(bottom_anchor([10.0, 20.0, 30.0, 60.0], 640, 480), [20, 59]);
        assert_eq!(
            bottom_anchor([600.0, 400.0, 700.0, 520.0], 640, 480),
            [639, 479]
        );
        // A box one pixel high reads its own row.
        assert_eq!(bottom_anchor([0.0, 100.0, 4.0, 101.0], 640, 480), [2, 100]);
    }
}
