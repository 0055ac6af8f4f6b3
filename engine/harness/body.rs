//! The agent's body as the harness tracks it: pose, the environment steps spent, the
//! trajectory. Only the harness moves it, one world action at a time.

use crate::state::Pose2;

#[derive(Debug, Clone)]
pub struct Body {
    pose: Pose2,
    /// Feet height, metres.
    z_m: f64,
    steps: u32,
    max_steps: u32,
    trajectory: Vec<[f64; 3]>,
    rotation_steps: u32,
    collisions: u32,
}

impl Body {
    pub(super) fn new(pose: Pose2, z_m: f64, max_steps: u32) -> Self {
        Self {
            pose,
            z_m,
            steps: 0,
            max_steps,
            trajectory: vec![[pose.x_m, pose.y_m, z_m]],
            rotation_steps: 0,
            collisions: 0,
        }
    }

    pub fn pose(&self) -> Pose2 {
        self.pose
    }
    /// Height of the feet: the floor or stair the agent stands on, metres.
    pub fn z_m(&self) -> f64 {
        self.z_m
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
    pub(super) fn stepped(&mut self, pose: Pose2, z_m: f64, rotation: bool, collided: bool) {
        self.steps += 1;
        if rotation {
            self.rotation_steps += 1;
        }
        if collided {
            self.collisions += 1;
        }
        self.pose = pose;
        self.z_m = z_m;
        self.trajectory.push([pose.x_m, pose.y_m, z_m]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_trajectory_follows_the_feet_up_a_step() {
        let mut body = Body::new(Pose2::new(1.0, 2.0, 0.0), 0.0, 10);
        body.stepped(Pose2::new(1.25, 2.0, 0.0), 0.175, false, false);
        body.stepped(Pose2::new(1.25, 2.0, 0.5), 0.175, true, false);
        assert_eq!(body.z_m(), 0.175);
        assert_eq!(
            body.trajectory(),
            &[[1.0, 2.0, 0.0], [1.25, 2.0, 0.175], [1.25, 2.0, 0.175]]
        );
    }
}
