//! The harness's hands and eyes: world actions (the only way the agent moves), rendering an
//! observation into the map and the run folder, and the perception sensors on a frame.

use std::sync::Arc;

use super::core::{Harness, HarnessError};
use super::views::ObservationMeta;
use crate::memory::PanoramaRecord;
use crate::state::{
    Action, DepthQuery, DepthStats, Detection, Frame, Observation, Pose2, SensorError, StepResult,
    Verdict, ViewLabel,
};

/// How far past a bump's contact point (in cells, away from the agent) the mark goes.
const CONTACT_NUDGE_CELLS: f64 = 0.25;

impl Harness {
    /// Send one action to the world, count it, track the trajectory. `rotation` marks
    /// observation turns so the summary can report their share of steps. A blocked move
    /// whose contact point the world reports marks that point occupied in the map, so every
    /// later plan and check knows what the depth sensor missed; the result's `contact_xy`
    /// is None when it was not located (or could not be marked).
    pub fn env_step(&mut self, action: Action, rotation: bool) -> Result<StepResult, SensorError> {
        let before = self.body.pose();
        let z_before = self.body.z_m();
        let mut result = self.sensors.step(action)?;
        self.body
            .stepped(result.pose, result.z_m, rotation, result.collided);
        result.contact_xy = match (result.collided, result.contact_xy) {
            (true, Some(c)) => self.mark_contact(before.xy(), c).then_some(c),
            _ => None,
        };
        let forward = action == Action::MoveForward;
        self.track_floor((before, z_before), forward, result.collided)
            .map_err(|e| SensorError {
                message: format!("agent map of the new floor: {e}"),
                traceback: String::new(),
            })?;
        if self.body.steps() >= self.body.max_steps() && action != Action::Stop {
            self.end(false, "step_budget");
        }
        Ok(result)
    }

    /// Mark the cell just beyond the contact point, seen from the agent (the point itself
    /// lies on the obstacle's face, which may be a cell boundary). False if it cannot be.
    fn mark_contact(&mut self, from: [f64; 2], contact: [f64; 2]) -> bool {
        let (dx, dy) = (contact[0] - from[0], contact[1] - from[1]);
        let n = dx.hypot(dy);
        if !n.is_finite() || n <= 0.0 {
            return false;
        }
        let nudge = CONTACT_NUDGE_CELLS * self.map.spec().cell_m / n;
        let at = [contact[0] + dx * nudge, contact[1] + dy * nudge];
        self.map.mark_occupied(at).is_ok()
    }

    /// An injected collision: the move is reported blocked and does not happen, but the
    /// step is spent.
    pub fn injected_blocked_move(&mut self) {
        let (pose, z_m) = (self.body.pose(), self.body.z_m());
        self.body.stepped(pose, z_m, false, true);
    }

    /// Render at the current pose and register it as an observation: it enters the map and
    /// the observation coverage, becomes citable evidence, is saved to the run folder if asked and offered to the
    /// forward-view history.
    pub fn capture(
        &mut self,
        view: ViewLabel,
        agent_pose: Pose2,
        save_frame: bool,
    ) -> Result<Observation, HarnessError> {
        let frame = Arc::new(self.sensors.render()?);
        let id = self.ids.observation();
        let obs = Observation {
            id: id.clone(),
            view,
            camera_pose: self.pose(),
            agent_pose,
            step: self.steps(),
            frame: frame.clone(),
        };
        if self.sensors.observations_use_egl() {
            // The map always integrates TinyRenderer depth, so the renderer that draws
            // observation frames cannot change the map.
            let depth = self.sensors.render_depth(self.navigation_scale())?;
            self.map
                .integrate_navigation(&depth, obs.camera_pose, obs.agent_pose)?;
            self.coverage.integrate_depth(&depth, obs.camera_pose)?;
        } else {
            self.map.integrate_observation(&obs)?;
            self.coverage.integrate(&obs.frame, obs.camera_pose)?;
        }
        let frame_file = match (&self.run_dir, save_frame) {
            (Some(dir), true) => {
                Some(dir.write_frame_jpeg(&id, frame.width, frame.height, &frame.rgb)?)
            }
            _ => None,
        };
        let meta = ObservationMeta {
            id: id.clone(),
            view: view.name(),
            camera_pose: self.pose(),
            agent_pose,
            step: self.steps(),
            frame_file,
        };
        self.evidence.insert(id.clone());
        if view == ViewLabel::Forward
            && let Some(history) = self.views.history_mut()
        {
            history.offer(meta.step, &id, &frame)?;
        }
        self.views.insert(meta, Some(frame));
        Ok(obs)
    }

    /// Map the forward view after a navigation move. The map needs depth only, so this
    /// renders a reduced TinyRenderer depth frame, unless the planner's history keeps this
    /// view (the planner never sees a reduced frame). It is registered like an observation
    /// (id, evidence, a frame-cache slot), so ids and cache order do not depend on the kind.
    pub fn capture_navigation(&mut self) -> Result<(), HarnessError> {
        let pose = self.pose();
        if self.views.history().is_some_and(|h| h.wants(self.steps())) {
            return self.capture(ViewLabel::Forward, pose, false).map(|_| ());
        }
        let depth = self.sensors.render_depth(self.navigation_scale())?;
        let id = self.ids.observation();
        self.map.integrate_navigation(&depth, pose, pose)?;
        let meta = ObservationMeta {
            id: id.clone(),
            view: ViewLabel::Forward.name(),
            camera_pose: pose,
            agent_pose: pose,
            step: self.steps(),
            frame_file: None,
        };
        self.evidence.insert(id);
        self.views.insert(meta, None);
        Ok(())
    }

    /// The map projects every `pixel_stride`-th pixel: render exactly those when the image
    /// divides evenly, else full-size depth.
    fn navigation_scale(&self) -> u32 {
        let stride = self.map.pixel_stride();
        let cam = self.map.camera();
        if cam.width.is_multiple_of(stride) && cam.height.is_multiple_of(stride) {
            stride
        } else {
            1
        }
    }

    /// The views just taken become the current ones (pose-aligned with the agent now,
    /// labelled relative to `start_pose`), the first of them working memory's current
    /// observation; a multi-view set is also kept as a panorama record when event memory is on.
    pub fn views_taken(&mut self, ids: &[String], start_pose: Pose2, panorama: bool) {
        self.views.set_latest(ids.to_vec(), self.pose(), start_pose);
        self.record.observation_ids.extend(ids.iter().cloned());
        if let Some(first) = ids.first() {
            self.working.set_current_observation(first);
        }
        if panorama && self.switches.memory {
            self.working.push_panorama(PanoramaRecord {
                observation_ids: ids.to_vec(),
                pose: start_pose,
                step: self.steps(),
            });
        }
    }

    /// The detector on a frame (sensor time accounted).
    pub fn detect(
        &mut self,
        frame: &Frame,
        query: &str,
        inject: Option<&str>,
    ) -> Result<Vec<Detection>, SensorError> {
        self.sensors.detect(frame, query, inject)
    }

    /// The depth tool on a frame: the configured patch at `pixel`, sensor time accounted.
    pub fn measure_depth(
        &mut self,
        frame: &Frame,
        pixel: [u32; 2],
        noise_m: f64,
        seed: u64,
    ) -> Result<DepthStats, SensorError> {
        let q = DepthQuery {
            pixel,
            patch: self.cfg.stop.depth_patch_px,
            noise_m,
            seed,
        };
        self.sensors.depth_stats(frame, q)
    }

    /// The verifier sensor (an MLLM double-check) on a box of a frame; counted per episode.
    pub fn verify_box(
        &mut self,
        frame: &Frame,
        box_px: [f64; 4],
        query: &str,
    ) -> Result<Verdict, SensorError> {
        self.stops.verifier_called();
        self.sensors.verify(frame, box_px, query)
    }
}

impl Harness {
    /// Raise a scenario's injected exception inside the sensors (`Ok`: the hook did not).
    pub fn raise_sensor_fault(&mut self, tool: &str) -> Result<(), SensorError> {
        self.sensors.raise_fault(tool)
    }
}

#[cfg(test)]
mod tests {
    use crate::geometry::CellState;
    use crate::geometry::test_sensors::BoxSensors;
    use crate::geometry::testworld::BoxWorld;
    use crate::harness::test_support::{harness, objectnav, test_config};
    use crate::state::{Action, Pose2};

    /// Walking into the west wall of a 6 x 4 m room (walls 0.1 m thick outside it, inner face x = 0)
    /// from x = 0.3 facing -x: the move is blocked, the contact is on the wall's face, and
    /// the cell just behind that face becomes occupied in the agent's map.
    #[test]
    fn a_located_bump_is_marked_in_the_map() {
        let sensors = BoxSensors::new(
            BoxWorld::room([0.0, 0.0], [6.0, 4.0], 0.1),
            &test_config().sim,
            Pose2::new(0.3, 2.0, std::f64::consts::PI),
        );
        let mut h = harness(sensors, objectnav("chair"));
        let behind_face = [-0.01, 2.0];
        let before = h.map().state_at(behind_face);
        let r = h.env_step(Action::MoveForward, false).expect("step");
        assert!(r.collided);
        let c = r.contact_xy.expect("the test world locates its contacts");
        assert!(c[0].abs() < 1e-9 && (c[1] - 2.0).abs() < 0.05, "{c:?}");
        assert_ne!(
            before,
            CellState::Occupied,
            "the wall was not mapped before the bump"
        );
        assert_eq!(h.map().state_at(behind_face), CellState::Occupied);
        assert_eq!(h.pose().x_m, 0.3, "a blocked move does not happen");
    }

    #[test]
    fn a_free_move_marks_nothing() {
        let sensors = BoxSensors::new(
            BoxWorld::room([0.0, 0.0], [6.0, 4.0], 0.1),
            &test_config().sim,
            Pose2::new(1.0, 2.0, 0.0),
        );
        let mut h = harness(sensors, objectnav("chair"));
        let occupied = h.map().occupied_cells();
        let r = h.env_step(Action::MoveForward, false).expect("step");
        assert!(!r.collided && r.contact_xy.is_none());
        assert_eq!(h.map().occupied_cells(), occupied);
    }
}
