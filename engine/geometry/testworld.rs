//! Test support: a ground-truth world of full-height boxes on a fine grid, a depth renderer
//! consistent with the ARCH camera convention, and a kinematic agent that collides with it.
//! Only compiled for tests.

use super::camera::Camera;
use super::grid::GridSpec;
use crate::state::{Action, Frame, Pose2, SimConfig};

pub const WALL_HEIGHT_M: f64 = 2.5;

#[derive(Debug, Clone)]
pub struct BoxWorld {
    pub spec: GridSpec,
    pub occ: Vec<bool>,
    /// Per cell: the object id painted there (segmentation), 0 for walls and free space.
    pub label: Vec<i32>,
}

impl BoxWorld {
    pub fn new(cell_m: f64, min: [f64; 2], max: [f64; 2]) -> Self {
        let spec = GridSpec::covering(cell_m, min, max).expect("test world bounds");
        Self {
            spec,
            occ: vec![false; spec.len()],
            label: vec![0; spec.len()],
        }
    }

    /// Mark every cell whose centre lies inside `[min, max]`.
    pub fn with_box(self, min: [f64; 2], max: [f64; 2]) -> Self {
        self.with_labelled_box(min, max, 0)
    }

    /// A box whose cells carry segmentation id `id` (an object the detector can see).
    pub fn with_labelled_box(mut self, min: [f64; 2], max: [f64; 2], id: i32) -> Self {
        for i in 0..self.spec.len() {
            let c = self.spec.center(self.spec.cell_at(i));
            if c[0] >= min[0] && c[0] <= max[0] && c[1] >= min[1] && c[1] <= max[1] {
                self.occ[i] = true;
                self.label[i] = id;
            }
        }
        self
    }

    fn label_at(&self, xy: [f64; 2]) -> i32 {
        match self.spec.cell_of(xy) {
            Some(c) => self.label[self.spec.index(c)],
            None => 0,
        }
    }

    /// An empty rectangular room with walls of `thickness` just outside `[min, max]`.
    pub fn room(min: [f64; 2], max: [f64; 2], thickness: f64) -> Self {
        let t = thickness;
        Self::new(
            0.05,
            [min[0] - 1.0, min[1] - 1.0],
            [max[0] + 1.0, max[1] + 1.0],
        )
        .with_box([min[0] - t, min[1] - t], [max[0] + t, min[1]])
        .with_box([min[0] - t, max[1]], [max[0] + t, max[1] + t])
        .with_box([min[0] - t, min[1] - t], [min[0], max[1] + t])
        .with_box([max[0], min[1] - t], [max[0] + t, max[1] + t])
    }

    pub fn occupied(&self, xy: [f64; 2]) -> bool {
        match self.spec.cell_of(xy) {
            Some(c) => self.occ[self.spec.index(c)],
            None => false,
        }
    }

    pub fn occupied_near(&self, xy: [f64; 2], r: f64) -> bool {
        let h = self.spec.cell_m;
        let n = (r / h).ceil() as i64;
        (-n..=n).any(|dy| {
            (-n..=n).any(|dx| self.occupied([xy[0] + dx as f64 * h, xy[1] + dy as f64 * h]))
        })
    }

    /// Does a disk touch any occupied cell square?
    /// The point of the first occupied cell the disk overlaps that is nearest its centre.
    pub fn disk_contact(&self, xy: [f64; 2], radius: f64) -> Option<[f64; 2]> {
        let h = self.spec.cell_m;
        let lo = self.spec.global_cell([xy[0] - radius, xy[1] - radius]);
        let hi = self.spec.global_cell([xy[0] + radius, xy[1] + radius]);
        for gy in lo[1]..=hi[1] {
            for gx in lo[0]..=hi[0] {
                let Some(c) = self.spec.local_of_global([gx, gy]) else {
                    continue;
                };
                if !self.occ[self.spec.index(c)] {
                    continue;
                }
                let qx = xy[0].clamp(gx as f64 * h, (gx + 1) as f64 * h);
                let qy = xy[1].clamp(gy as f64 * h, (gy + 1) as f64 * h);
                if (qx - xy[0]).hypot(qy - xy[1]) < radius {
                    return Some([qx, qy]);
                }
            }
        }
        None
    }
}

/// Render the z-depth image a camera at `pose` sees: full-height boxes and a floor.
pub fn render_depth(world: &BoxWorld, cam: &Camera, pose: Pose2) -> Frame {
    let mut frame = render_frame(world, cam, pose);
    frame.rgb.clear();
    frame.seg.clear();
    frame
}

/// Segmentation of pixels that see no object (floor, walls, nothing).
pub const SEG_NONE: i32 = -1;

/// Render what a camera at `pose` sees: z-depth, segmentation (the hit box's id where it
/// is an object, [`SEG_NONE`] elsewhere) and a grey image shaded by depth.
pub fn render_frame(world: &BoxWorld, cam: &Camera, pose: Pose2) -> Frame {
    let (w, h) = (cam.width as usize, cam.height as usize);
    let (s, c) = pose.yaw_rad.sin_cos();
    let mut depth = vec![cam.depth_max_m as f32; w * h];
    let mut seg = vec![SEG_NONE; w * h];
    for u in 0..w {
        let a = (u as f64 - cam.cx) / cam.fx;
        // Ray direction per unit of z-depth.
        let dir = [c + a * s, s - a * c];
        let step = world.spec.cell_m / 4.0 / dir[0].hypot(dir[1]);
        let mut t = cam.depth_min_m * 0.5;
        let mut wall = f64::INFINITY;
        let mut hit = 0;
        while t <= cam.depth_max_m {
            let xy = [pose.x_m + t * dir[0], pose.y_m + t * dir[1]];
            if world.occupied(xy) {
                wall = t;
                hit = world.label_at(xy);
                break;
            }
            t += step;
        }
        for v in 0..h {
            let b = (v as f64 - cam.cy) / cam.fy;
            let floor = if b > 0.0 {
                cam.height_m / b
            } else {
                f64::INFINITY
            };
            let wall_here = if cam.height_m - b * wall <= WALL_HEIGHT_M {
                wall
            } else {
                f64::INFINITY
            };
            let d = floor.min(wall_here).clamp(cam.depth_min_m, cam.depth_max_m);
            depth[v * w + u] = d as f32;
            if wall_here <= floor && hit > 0 {
                seg[v * w + u] = hit;
            }
        }
    }
    let rgb = depth
        .iter()
        .flat_map(|d| {
            let g = (255.0 * (1.0 - *d as f64 / cam.depth_max_m)).clamp(0.0, 255.0) as u8;
            [g, g, g]
        })
        .collect();
    Frame {
        width: cam.width,
        height: cam.height,
        rgb,
        depth_m: depth,
        seg,
    }
}

/// A kinematic agent: forward moves are blocked (no motion) when the disk would collide
/// anywhere along the move; turns always succeed.
#[derive(Debug, Clone)]
pub struct KinematicAgent {
    pub pose: Pose2,
    pub sim: SimConfig,
    pub steps: u32,
    pub collisions: u32,
    /// Where the last blocked move touched an obstacle.
    pub last_contact: Option<[f64; 2]>,
}

impl KinematicAgent {
    pub fn new(pose: Pose2) -> Self {
        Self {
            pose,
            sim: SimConfig::default(),
            steps: 0,
            collisions: 0,
            last_contact: None,
        }
    }

    /// Apply an action; returns whether it collided.
    pub fn step(&mut self, world: &BoxWorld, action: Action) -> bool {
        self.steps += 1;
        self.last_contact = None;
        let turn = self.sim.turn_deg.to_radians();
        match action {
            Action::TurnLeft => {
                self.pose = Pose2::new(self.pose.x_m, self.pose.y_m, self.pose.yaw_rad + turn)
            }
            Action::TurnRight => {
                self.pose = Pose2::new(self.pose.x_m, self.pose.y_m, self.pose.yaw_rad - turn)
            }
            Action::Stop => {}
            Action::MoveForward => {
                let (s, c) = self.pose.yaw_rad.sin_cos();
                let n = 10;
                for k in 1..=n {
                    let f = self.sim.forward_step_m * k as f64 / n as f64;
                    let xy = [self.pose.x_m + f * c, self.pose.y_m + f * s];
                    if let Some(c) = world.disk_contact(xy, self.sim.agent_radius_m) {
                        self.last_contact = Some(c);
                        self.collisions += 1;
                        return true;
                    }
                }
                let f = self.sim.forward_step_m;
                self.pose = Pose2::new(
                    self.pose.x_m + f * c,
                    self.pose.y_m + f * s,
                    self.pose.yaw_rad,
                );
            }
        }
        false
    }
}
