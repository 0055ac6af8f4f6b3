//! The pybullet world and its perception models as the harness's [`Sensors`].

use std::time::Instant;

use super::{PyDetector, PyWorld, raise_injected_fault};
use crate::state::{
    Action, DepthFrame, DepthQuery, DepthStats, Detection, Frame, Pose2, SensorError, SensorTimers,
    Sensors, StepResult, Verdict,
};

/// The world handle and the detector of one episode; Python time of both is counted on
/// the world's timers.
pub struct PySensors {
    world: PyWorld,
    detector: PyDetector,
}

impl PySensors {
    /// Build the episode's detector on `world` (`profile` and `seed` as for
    /// [`PyDetector::new`]); importing the sensor models counts as Python time.
    pub fn open(
        mut world: PyWorld,
        profile: &serde_json::Value,
        seed: u64,
    ) -> Result<Self, SensorError> {
        let started = Instant::now();
        let detector = PyDetector::new(&world, profile, seed)?;
        world.timers.other += started.elapsed();
        Ok(Self { world, detector })
    }
}

impl Sensors for PySensors {
    fn step(&mut self, action: Action) -> Result<StepResult, SensorError> {
        self.world.step(action)
    }

    fn pose(&mut self) -> Result<Pose2, SensorError> {
        self.world.pose()
    }

    fn height(&mut self) -> Result<f64, SensorError> {
        self.world.height()
    }

    fn render(&mut self) -> Result<Frame, SensorError> {
        self.world.render()
    }

    fn render_depth(&mut self, scale: u32) -> Result<DepthFrame, SensorError> {
        self.world.render_depth(scale)
    }

    fn observations_use_egl(&self) -> bool {
        self.world.observations_use_egl()
    }

    fn detect(
        &mut self,
        frame: &Frame,
        query: &str,
        inject: Option<&str>,
    ) -> Result<Vec<Detection>, SensorError> {
        self.detector
            .detect(frame, query, inject, &mut self.world.timers)
    }

    fn depth_stats(&mut self, frame: &Frame, query: DepthQuery) -> Result<DepthStats, SensorError> {
        self.detector
            .depth_stats(frame, query, &mut self.world.timers)
    }

    fn verify(
        &mut self,
        frame: &Frame,
        box_px: [f64; 4],
        query: &str,
    ) -> Result<Verdict, SensorError> {
        self.detector
            .verify(frame, box_px, query, &mut self.world.timers)
    }

    fn raise_fault(&mut self, tool: &str) -> Result<(), SensorError> {
        raise_injected_fault(tool)
    }

    fn timers(&self) -> SensorTimers {
        self.world.timers
    }
}
