//! The harness's one door to the world: motion, pose, frames and the perception sensors
//! behind a trait, with the plain data that crosses it. `python/` implements it for the
//! pybullet world; a Rust world over `geometry::testworld` implements it for unit tests,
//! so the harness, its tools and its checks run without an interpreter.

use std::time::Duration;

use serde::{Deserialize, Serialize};

use super::{Action, DepthFrame, Frame, Pose2};

/// A sensor failure carried into the harness with its formatted traceback (a Python
/// exception in the pybullet world), so a tool reports `failed` feedback instead of
/// ending the episode.
#[derive(Debug, Clone, thiserror::Error)]
#[error("python error: {message}")]
pub struct SensorError {
    pub message: String,
    pub traceback: String,
}

/// Result of one environment action.
#[derive(Debug, Clone)]
pub struct StepResult {
    pub collided: bool,
    pub pose: Pose2,
    /// Where a blocked move touched the obstacle (world metres), when the world's bumper
    /// says; None when not blocked or not located.
    pub contact_xy: Option<[f64; 2]>,
    /// Height of the agent's feet after the step (the floor or stair under it), metres;
    /// 0 on the ground floor of every single-storey world.
    pub z_m: f64,
    /// Why a blocked move was refused, when the world says ("a step 0.31 m high; the agent
    /// climbs at most 0.20 m"): worlds with terrain do, flat ones only report the contact.
    pub blocked_by: Option<String>,
}

/// Time spent inside the sensors, split so a run can report where the time goes, and the
/// frames rendered by kind.
#[derive(Debug, Clone, Copy, Default)]
pub struct SensorTimers {
    pub render: Duration,
    pub other: Duration,
    pub frames: FrameCounts,
}

/// Frames rendered in an episode: observation frames (RGB + depth + segmentation, full size)
/// and map depth frames (reduced depth only, after every navigation move, and with each
/// observation when EGL draws those).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct FrameCounts {
    pub observation: u32,
    pub map_depth: u32,
}

/// One detector hit, in pixels.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Detection {
    pub category: String,
    pub score: f64,
    #[serde(rename = "box")]
    pub bbox_px: [f64; 4],
    pub area_px: u64,
    /// A pixel on the object itself (from its mask), where depth is read for projection.
    #[serde(default)]
    pub anchor: Option<[f64; 2]>,
    /// What answered the query: `nanodet`, or `sensor-model` (absent: the sensor model, the
    /// only detector then).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub answered_by: Option<String>,
    /// The detector's own class name (`couch` for a sofa query).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
}

/// The verifier's answer for one box: what an MLLM double-check says.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Verdict {
    pub is_target: bool,
    /// How sure the verifier says it is (the same whether it is right or wrong).
    pub confidence: f64,
    /// One sentence, e.g. "the box shows an armchair, not a chair".
    pub reason: String,
}

/// Where and how to read depth: the patch around a pixel, with optional injected noise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DepthQuery {
    pub pixel: [u32; 2],
    pub patch: u32,
    pub noise_m: f64,
    pub seed: u64,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DepthStats {
    pub median: f64,
    pub std: f64,
    pub valid: u32,
}

/// What the harness can ask of the world. No method returns ground truth: the evaluator
/// gets that separately, so nothing behind this trait can leak it to a planner.
pub trait Sensors {
    /// Send one action; the pose after it and whether the move was blocked.
    fn step(&mut self, action: Action) -> Result<StepResult, SensorError>;
    fn pose(&mut self) -> Result<Pose2, SensorError>;
    /// Height of the agent's feet, metres (worlds with one storey: 0).
    fn height(&mut self) -> Result<f64, SensorError> {
        Ok(0.0)
    }
    /// An observation frame: RGB, depth and segmentation at the configured size.
    fn render(&mut self) -> Result<Frame, SensorError>;
    /// A map depth frame, the image reduced by `scale` (which divides it).
    fn render_depth(&mut self, scale: u32) -> Result<DepthFrame, SensorError>;
    /// Observation frames come from another renderer than map depth frames, so the map
    /// must integrate a separate depth frame to stay renderer-independent.
    fn observations_use_egl(&self) -> bool;
    /// The detector on a frame (`inject` names a scripted fault, e.g. a false positive).
    fn detect(
        &mut self,
        frame: &Frame,
        query: &str,
        inject: Option<&str>,
    ) -> Result<Vec<Detection>, SensorError>;
    /// Median, std and valid count of the depth patch, as the depth sensor reads it.
    fn depth_stats(&mut self, frame: &Frame, query: DepthQuery) -> Result<DepthStats, SensorError>;
    /// The verifier on a box (`[x1, y1, x2, y2]` pixels) of a frame.
    fn verify(
        &mut self,
        frame: &Frame,
        box_px: [f64; 4],
        query: &str,
    ) -> Result<Verdict, SensorError>;
    /// Raise a scenario's injected exception inside the sensors for real, so its traceback
    /// is the sensor side's own (`Ok` means the hook did not raise).
    fn raise_fault(&mut self, tool: &str) -> Result<(), SensorError>;
    fn timers(&self) -> SensorTimers;
}
