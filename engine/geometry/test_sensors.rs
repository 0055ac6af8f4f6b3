//! Test support: the harness's [`Sensors`] over a [`BoxWorld`], in Rust, so the harness,
//! every built-in tool and every check can be exercised by unit tests without an
//! interpreter. Objects are full-height labelled boxes; the detector reports the mask of
//! each object whose reported category is the query, and the verifier tells the truth.
//! Only compiled for tests.

use super::camera::Camera;
use super::testworld::{BoxWorld, KinematicAgent, SEG_NONE, render_frame};
use crate::state::{
    Action, DepthFrame, DepthQuery, DepthStats, Detection, Frame, Pose2, SensorError, SensorTimers,
    Sensors, SimConfig, StepResult, Verdict,
};

/// Fewest mask pixels the detector reports (a sliver at the image edge is not a hit).
const MIN_MASK_PX: usize = 20;

/// One object of the test world: its segmentation id, what it is, and what the detector
/// calls it (a look-alike is reported as another category).
#[derive(Debug, Clone)]
pub struct TestObject {
    pub id: i32,
    pub category: String,
    pub reported_as: String,
}

pub struct BoxSensors {
    world: BoxWorld,
    objects: Vec<TestObject>,
    agent: KinematicAgent,
    cam: Camera,
    sim: SimConfig,
    timers: SensorTimers,
    /// The feet height at a point (a staircase in a harness test); the floor at 0 else.
    ground: Option<fn([f64; 2]) -> f64>,
}

impl BoxSensors {
    pub fn new(world: BoxWorld, sim: &SimConfig, start: Pose2) -> Self {
        let mut agent = KinematicAgent::new(start);
        agent.sim = sim.clone();
        Self {
            world,
            objects: Vec::new(),
            agent,
            cam: Camera::from_sim(sim).expect("test camera"),
            sim: sim.clone(),
            timers: SensorTimers::default(),
            ground: None,
        }
    }

    /// The body's height follows `ground` (frames are still rendered from the floor: the
    /// harness's floor tracking is tested, not the picture).
    pub fn with_ground(mut self, ground: fn([f64; 2]) -> f64) -> Self {
        self.ground = Some(ground);
        self
    }

    fn z_m(&self) -> f64 {
        self.ground.map_or(0.0, |g| g(self.agent.pose.xy()))
    }

    /// Place an object: a labelled full-height box over `[min, max]`.
    pub fn with_object(self, category: &str, min: [f64; 2], max: [f64; 2]) -> Self {
        self.with_lookalike(category, category, min, max)
    }

    /// Place an object of `category` that the detector reports as `reported_as`.
    pub fn with_lookalike(
        mut self,
        category: &str,
        reported_as: &str,
        min: [f64; 2],
        max: [f64; 2],
    ) -> Self {
        let id = self.objects.len() as i32 + 1;
        self.world = self.world.with_labelled_box(min, max, id);
        self.objects.push(TestObject {
            id,
            category: category.into(),
            reported_as: reported_as.into(),
        });
        self
    }

    fn object(&self, id: i32) -> Option<&TestObject> {
        self.objects.iter().find(|o| o.id == id)
    }
}

fn box_of(frame: &Frame, id: i32) -> Option<Detection> {
    let w = frame.width as usize;
    let pixels: Vec<(usize, usize)> = frame
        .seg
        .iter()
        .enumerate()
        .filter(|(_, s)| **s == id)
        .map(|(i, _)| (i % w, i / w))
        .collect();
    if pixels.len() < MIN_MASK_PX {
        return None;
    }
    let (mut x1, mut y1, mut x2, mut y2) = (usize::MAX, usize::MAX, 0, 0);
    for &(u, v) in &pixels {
        x1 = x1.min(u);
        y1 = y1.min(v);
        x2 = x2.max(u);
        y2 = y2.max(v);
    }
    let (au, av) = pixels[pixels.len() / 2];
    Some(Detection {
        category: String::new(),
        score: 0.9,
        bbox_px: [x1 as f64, y1 as f64, (x2 + 1) as f64, (y2 + 1) as f64],
        area_px: pixels.len() as u64,
        anchor: Some([au as f64 + 0.5, av as f64 + 0.5]),
        answered_by: None,
        label: None,
    })
}

impl Sensors for BoxSensors {
    fn step(&mut self, action: Action) -> Result<StepResult, SensorError> {
        let collided = self.agent.step(&self.world, action);
        Ok(StepResult {
            collided,
            pose: self.agent.pose,
            contact_xy: self.agent.last_contact,
            z_m: self.z_m(),
            blocked_by: None,
        })
    }

    fn pose(&mut self) -> Result<Pose2, SensorError> {
        Ok(self.agent.pose)
    }

    fn height(&mut self) -> Result<f64, SensorError> {
        Ok(self.z_m())
    }

    fn render(&mut self) -> Result<Frame, SensorError> {
        self.timers.frames.observation += 1;
        Ok(render_frame(&self.world, &self.cam, self.agent.pose))
    }

    fn render_depth(&mut self, scale: u32) -> Result<DepthFrame, SensorError> {
        self.timers.frames.map_depth += 1;
        let full = render_frame(&self.world, &self.cam, self.agent.pose);
        let (w, h) = (full.width / scale, full.height / scale);
        let depth_m = (0..h)
            .flat_map(|j| (0..w).map(move |i| (i, j)))
            .map(|(i, j)| full.depth_at(i * scale, j * scale))
            .collect();
        Ok(DepthFrame {
            width: w,
            height: h,
            scale,
            depth_m,
        })
    }

    fn observations_use_egl(&self) -> bool {
        false
    }

    fn detect(
        &mut self,
        frame: &Frame,
        query: &str,
        inject: Option<&str>,
    ) -> Result<Vec<Detection>, SensorError> {
        match inject {
            None => {}
            Some("miss") => return Ok(Vec::new()),
            Some(other) => {
                return Err(SensorError {
                    message: format!("detect: unknown inject {other:?} in the test world"),
                    traceback: "test world".into(),
                });
            }
        }
        Ok(self
            .objects
            .iter()
            .filter(|o| o.reported_as.eq_ignore_ascii_case(query.trim()))
            .filter_map(|o| {
                box_of(frame, o.id).map(|d| Detection {
                    category: o.reported_as.clone(),
                    ..d
                })
            })
            .collect())
    }

    fn depth_stats(&mut self, frame: &Frame, query: DepthQuery) -> Result<DepthStats, SensorError> {
        let r = (query.patch / 2) as i64;
        let (cu, cv) = (query.pixel[0] as i64, query.pixel[1] as i64);
        let mut patch = Vec::new();
        for v in (cv - r).max(0)..=(cv + r).min(frame.height as i64 - 1) {
            for u in (cu - r).max(0)..=(cu + r).min(frame.width as i64 - 1) {
                patch.push(frame.depth_at(u as u32, v as u32) as f64);
            }
        }
        let (lo, hi) = (self.sim.depth_min_m as f32, self.sim.depth_max_m as f32);
        let valid = patch
            .iter()
            .filter(|d| **d as f32 > lo && (**d as f32) < hi)
            .count() as u32;
        let n = patch.len().max(1) as f64;
        let mean = patch.iter().sum::<f64>() / n;
        let std = (patch.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / n).sqrt();
        patch.sort_by(f64::total_cmp);
        let median = match patch.len() {
            0 => f64::NAN,
            k if k % 2 == 1 => patch[k / 2],
            k => (patch[k / 2 - 1] + patch[k / 2]) / 2.0,
        };
        Ok(DepthStats { median, std, valid })
    }

    fn verify(
        &mut self,
        frame: &Frame,
        box_px: [f64; 4],
        query: &str,
    ) -> Result<Verdict, SensorError> {
        let w = frame.width as usize;
        let mut counts = std::collections::BTreeMap::<i32, usize>::new();
        for (i, s) in frame.seg.iter().enumerate() {
            let (u, v) = ((i % w) as f64, (i / w) as f64);
            if *s != SEG_NONE && u >= box_px[0] && u < box_px[2] && v >= box_px[1] && v < box_px[3]
            {
                *counts.entry(*s).or_default() += 1;
            }
        }
        let seen = counts
            .into_iter()
            .max_by_key(|(_, n)| *n)
            .and_then(|(id, _)| self.object(id));
        let is_target = seen.is_some_and(|o| o.category.eq_ignore_ascii_case(query.trim()));
        let reason = match seen {
            Some(o) => format!("the box shows a {}", o.category),
            None => "the box shows no object".into(),
        };
        Ok(Verdict {
            is_target,
            confidence: 0.9,
            reason,
        })
    }

    fn raise_fault(&mut self, tool: &str) -> Result<(), SensorError> {
        Err(SensorError {
            message: format!("injected fault in {tool}"),
            traceback: format!("test world: raise_fault({tool:?})\ninjected fault in {tool}"),
        })
    }

    fn timers(&self) -> SensorTimers {
        self.timers
    }
}
