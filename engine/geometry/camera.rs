//! The pinhole camera of ARCH.md: square pixels, principal point at the image centre,
//! optical axis horizontal along the camera heading, mounted at the sensor height.

use nalgebra::{Isometry3, Matrix3, Point3, Translation3, UnitQuaternion, Vector3};

use super::GeometryError;
use crate::state::{Pose2, SimConfig};

/// Intrinsics and mounting height. Depth is z-depth (along the optical axis).
#[derive(Debug, Clone, PartialEq)]
pub struct Camera {
    pub width: u32,
    pub height: u32,
    pub fx: f64,
    pub fy: f64,
    pub cx: f64,
    pub cy: f64,
    pub height_m: f64,
    pub depth_min_m: f64,
    pub depth_max_m: f64,
}

/// A pixel position (continuous, `u` right, `v` down) and its z-depth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PixelDepth {
    pub u: f64,
    pub v: f64,
    pub depth_m: f64,
}

impl Camera {
    pub fn from_sim(sim: &SimConfig) -> Result<Self, GeometryError> {
        if sim.image_width == 0 || sim.image_height == 0 {
            return Err(GeometryError::InvalidCamera(format!(
                "image size must be positive, got {}x{}",
                sim.image_width, sim.image_height
            )));
        }
        if !(sim.hfov_deg > 0.0 && sim.hfov_deg < 180.0) {
            return Err(GeometryError::InvalidCamera(format!(
                "hfov must be in (0, 180) deg, got {}",
                sim.hfov_deg
            )));
        }
        if !(sim.depth_min_m > 0.0 && sim.depth_max_m > sim.depth_min_m) {
            return Err(GeometryError::InvalidCamera(format!(
                "depth range must satisfy 0 < min < max, got [{}, {}]",
                sim.depth_min_m, sim.depth_max_m
            )));
        }
        let w = sim.image_width as f64;
        let h = sim.image_height as f64;
        let f = (w / 2.0) / (sim.hfov_deg.to_radians() / 2.0).tan();
        Ok(Self {
            width: sim.image_width,
            height: sim.image_height,
            fx: f,
            fy: f,
            cx: w / 2.0,
            cy: h / 2.0,
            height_m: sim.sensor_height_m,
            depth_min_m: sim.depth_min_m,
            depth_max_m: sim.depth_max_m,
        })
    }

    pub fn intrinsics(&self) -> Matrix3<f64> {
        Matrix3::new(self.fx, 0.0, self.cx, 0.0, self.fy, self.cy, 0.0, 0.0, 1.0)
    }

    /// The rigid transform taking camera coordinates (x right, y down, z forward) to the
    /// world (z up). Its columns are right = (sin yaw, -cos yaw, 0), down = (0, 0, -1),
    /// forward = (cos yaw, sin yaw, 0), which is a proper rotation (det +1).
    pub fn world_from_camera(&self, camera_pose: Pose2) -> Isometry3<f64> {
        let (s, c) = camera_pose.yaw_rad.sin_cos();
        let rot = Matrix3::new(s, 0.0, c, -c, 0.0, s, 0.0, -1.0, 0.0);
        let rotation = UnitQuaternion::from_matrix(&rot);
        Isometry3::from_parts(
            Translation3::new(camera_pose.x_m, camera_pose.y_m, self.height_m),
            rotation,
        )
    }

    /// Camera coordinates of a pixel at z-depth `depth_m`.
    pub fn pixel_to_camera(&self, u: f64, v: f64, depth_m: f64) -> Point3<f64> {
        Point3::new(
            (u - self.cx) * depth_m / self.fx,
            (v - self.cy) * depth_m / self.fy,
            depth_m,
        )
    }

    /// World point of a pixel at z-depth `depth_m`, seen from `camera_pose`.
    pub fn pixel_to_world(&self, u: f64, v: f64, depth_m: f64, camera_pose: Pose2) -> Point3<f64> {
        self.world_from_camera(camera_pose) * self.pixel_to_camera(u, v, depth_m)
    }

    /// Where a world point appears in the image; `None` when it is behind the camera.
    /// The pixel may lie outside the image bounds (see [`Camera::in_image`]).
    pub fn world_to_pixel(&self, p: Point3<f64>, camera_pose: Pose2) -> Option<PixelDepth> {
        let pc = self
            .world_from_camera(camera_pose)
            .inverse_transform_point(&p);
        if pc.z <= 1e-9 {
            return None;
        }
        let uvw = self.intrinsics() * Vector3::new(pc.x, pc.y, pc.z);
        Some(PixelDepth {
            u: uvw.x / uvw.z,
            v: uvw.y / uvw.z,
            depth_m: pc.z,
        })
    }

    pub fn in_image(&self, px: &PixelDepth) -> bool {
        px.u >= 0.0 && px.v >= 0.0 && px.u < self.width as f64 && px.v < self.height as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cam() -> Camera {
        Camera::from_sim(&SimConfig::default()).unwrap()
    }

    #[test]
    fn focal_length_follows_the_hfov() {
        let c = cam();
        let expected = 320.0 / (39.5f64.to_radians()).tan();
        assert!((c.fx - expected).abs() < 1e-9 && c.fx == c.fy);
        assert_eq!((c.cx, c.cy), (320.0, 240.0));
    }

    #[test]
    fn centre_pixel_lands_ahead_at_sensor_height() {
        let c = cam();
        let pose = Pose2::new(1.0, -2.0, 0.7);
        let p = c.pixel_to_world(320.0, 240.0, 3.0, pose);
        assert!((p.x - (1.0 + 3.0 * 0.7f64.cos())).abs() < 1e-9);
        assert!((p.y - (-2.0 + 3.0 * 0.7f64.sin())).abs() < 1e-9);
        assert!((p.z - 0.88).abs() < 1e-9);
    }

    #[test]
    fn right_and_down_follow_the_convention() {
        let c = cam();
        // Facing +y, the camera's right is (sin yaw, -cos yaw) = +x.
        let pose = Pose2::new(0.0, 0.0, std::f64::consts::FRAC_PI_2);
        let p = c.pixel_to_world(420.0, 340.0, 2.0, pose);
        let xc = 100.0 * 2.0 / c.fx;
        let yc = 100.0 * 2.0 / c.fy;
        assert!((p.x - xc).abs() < 1e-9, "{p}");
        assert!((p.y - 2.0).abs() < 1e-9, "{p}");
        assert!((p.z - (0.88 - yc)).abs() < 1e-9, "{p}");
    }

    #[test]
    fn pixel_world_round_trip() {
        let c = cam();
        let pose = Pose2::new(-0.3, 4.2, -2.4);
        for (u, v, d) in [(0.5, 0.5, 0.1), (639.5, 479.0, 5.0), (100.2, 300.7, 2.3)] {
            let p = c.pixel_to_world(u, v, d, pose);
            let px = c.world_to_pixel(p, pose).unwrap();
            assert!(
                (px.u - u).abs() < 1e-9 && (px.v - v).abs() < 1e-9 && (px.depth_m - d).abs() < 1e-9
            );
            assert!(c.in_image(&px));
        }
        let behind = c.pixel_to_world(
            320.0,
            240.0,
            1.0,
            Pose2::new(-0.3, 4.2, -2.4 + std::f64::consts::PI),
        );
        assert!(c.world_to_pixel(behind, pose).is_none());
    }

    #[test]
    fn bad_config_is_an_error() {
        let sim = SimConfig {
            hfov_deg: 0.0,
            ..SimConfig::default()
        };
        assert!(Camera::from_sim(&sim).is_err());
        let sim = SimConfig {
            image_width: 0,
            ..SimConfig::default()
        };
        assert!(Camera::from_sim(&sim).is_err());
    }
}
