//! The agent's body as the harness tracks it: pose, the environment steps spent, the
//! trajectory. Only the harness moves it, one world action at a time.

use crate::state::Pose2;

#[derive(Debug, Clone)]
pub struct Body {
    pose: Pose2,
    steps: u32,
    max_steps: u32,
    trajectory: Vec<[f64; 3]>,
    rotation_steps: u32,
    collisions: u32,
}

impl Body {
    pub(super) fn new(pose: Pose2, max_steps: u32) -> Self {
        Self {
            pose,
            steps: 0,
            max_steps,
            trajectory: vec![[pose.x_m, pose.y_m, 0.0]],
            rotation_steps: 0,
            collisions: 0,
        }
    }

    pub fn pose(&self) -> Pose2 {
        self.pose
    }
    pub fn steps(&self) -> u32 {
        self.steps
    }
    pub fn max_steps(&self) -> u32 {
        self.max_steps
    }
    pub fn budget_left(&self) -> u32 {
        self.max_steps.saturating_sub(self.steps)
    }
    pub fn trajectory(&self) -> &[[f64; 3]] {
        &self.trajectory
    }
    /// Steps spent turning for observations (their share of all steps is reported).
    pub fn rotation_steps(&self) -> u32 {
        self.rotation_steps
    }
    pub fn collisions(&self) -> u32 {
        self.collisions
    }

    /// One world action happened: the step counts, the pose is where the world says.
    pub(super) fn stepped(&mut self, pose: Pose2, rotation: bool, collided: bool) {
        self.steps += 1;
        if rotation {
            self.rotation_steps += 1;
        }
        if collided {
            self.collisions += 1;
        }
        self.pose = pose;
        self.trajectory.push([pose.x_m, pose.y_m, 0.0]);
    }
}
