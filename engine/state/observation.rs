use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::Pose2;

/// One rendered camera image: RGB (row-major, 3 bytes a pixel), metric depth in metres
/// (clipped to the sensor range; values at the range limits mean "no return"), and the
/// segmentation ids. Segmentation is a sensor of the test world's detector only; it is
/// never handed to scripts.
#[derive(Debug, Clone)]
pub struct Frame {
    pub width: u32,
    pub height: u32,
    pub rgb: Vec<u8>,
    pub depth_m: Vec<f32>,
    pub seg: Vec<i32>,
}

impl Frame {
    pub fn depth_at(&self, u: u32, v: u32) -> f32 {
        self.depth_m[(v * self.width + u) as usize]
    }
}

/// A navigation frame: metric depth only, the camera image reduced by `scale`, pixel (i, j)
/// being the ray of camera pixel (scale * i, scale * j). What the occupancy map needs between
/// observations, at a sixteenth of the pixels.
#[derive(Debug, Clone)]
pub struct DepthFrame {
    pub width: u32,
    pub height: u32,
    pub scale: u32,
    pub depth_m: Vec<f32>,
}

/// Which relative heading a view was taken at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ViewLabel {
    Forward,
    Left,
    Behind,
    Right,
    /// Panorama view at `30 * k` degrees CCW from the start heading.
    Pano(u8),
}

impl ViewLabel {
    pub fn name(&self) -> String {
        match self {
            ViewLabel::Forward => "forward".into(),
            ViewLabel::Left => "left".into(),
            ViewLabel::Behind => "behind".into(),
            ViewLabel::Right => "right".into(),
            ViewLabel::Pano(k) => format!("pano-{:03}", *k as u32 * 30),
        }
    }
}

/// A pose-aligned observation: the frame plus where and when it was taken.
/// `camera_pose.yaw_rad` is the camera heading in the world (agent yaw + relative heading).
#[derive(Debug, Clone)]
pub struct Observation {
    pub id: String,
    pub view: ViewLabel,
    pub camera_pose: Pose2,
    /// Agent pose when the observation action began: the labels are relative to it (a fixed
    /// view set turns back to it, a novel one ends facing its last view).
    pub agent_pose: Pose2,
    /// Environment step count at capture.
    pub step: u32,
    pub frame: Arc<Frame>,
}
