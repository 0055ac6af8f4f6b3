//! The one place habitat coordinates become ours.
//!
//! Habitat's world is y up with the agent looking along its local -z; rotations are unit
//! quaternions stored `[x, y, z, w]`. Ours (docs/design.md §5) is z up with the floor in x/y
//! and yaw counter-clockwise from +x. The map is a rotation about x: (x, y, z)_habitat ->
//! (x, -z, y)_ours, which is right-handed (x cross -z = y); habitat's "forward" -z becomes our
//! +y, so an agent with the identity rotation faces yaw 90 degrees.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

/// A habitat pose in our frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OurPose {
    /// `[x, y]` on the floor plane, metres.
    pub xy: [f64; 2],
    /// Height (habitat's y), metres.
    pub z: f64,
    /// Heading, radians CCW from +x, in (-pi, pi].
    pub yaw_rad: f64,
}

/// A position in our frame, `[x, y, z]` (z up).
pub fn point_from_habitat(p: [f64; 3]) -> [f64; 3] {
    [p[0], -p[2], p[1]]
}

/// Position and rotation `[x, y, z, w]` in our frame. `None` for a rotation that is not a
/// quaternion (zero or non-finite norm).
pub fn pose_from_habitat(position: [f64; 3], rotation_xyzw: [f64; 4]) -> Option<OurPose> {
    let [x, y, z, w] = rotation_xyzw;
    let q = Quaternion::new(w, x, y, z);
    let norm = q.norm();
    if !(norm.is_finite() && norm > 1e-9) {
        return None;
    }
    let forward_habitat = UnitQuaternion::from_quaternion(q) * Vector3::new(0.0, 0.0, -1.0);
    let f = point_from_habitat([forward_habitat.x, forward_habitat.y, forward_habitat.z]);
    let p = point_from_habitat(position);
    Some(OurPose {
        xy: [p[0], p[1]],
        z: p[2],
        // A pitched or rolled start still has a heading: its forward vector's floor part.
        yaw_rad: f[1].atan2(f[0]),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI};

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-9
    }

    #[test]
    fn positions_swap_up_and_flip_forward() {
        // habitat (1, 2, 3): 1 m right, 2 m up, 3 m behind the origin's forward.
        assert_eq!(point_from_habitat([1.0, 2.0, 3.0]), [1.0, -3.0, 2.0]);
    }

    #[test]
    fn identity_rotation_faces_plus_y() {
        let p = pose_from_habitat([0.5, 0.1, -2.0], [0.0, 0.0, 0.0, 1.0]).unwrap();
        assert_eq!(p.xy, [0.5, 2.0]);
        assert!(close(p.z, 0.1));
        assert!(close(p.yaw_rad, FRAC_PI_2));
    }

    #[test]
    fn turning_left_about_up_turns_counter_clockwise() {
        // +90 deg about habitat's y (up), [x, y, z, w] = [0, sin 45, 0, cos 45]: habitat
        // forward -z turns to -x, which is our -x: yaw 180 deg.
        let p = pose_from_habitat([0.0; 3], [0.0, FRAC_1_SQRT_2, 0.0, FRAC_1_SQRT_2]).unwrap();
        assert!(close(p.yaw_rad.abs(), PI), "{}", p.yaw_rad);
        // -90 deg about y: forward +x, yaw 0.
        let p = pose_from_habitat([0.0; 3], [0.0, -FRAC_1_SQRT_2, 0.0, FRAC_1_SQRT_2]).unwrap();
        assert!(close(p.yaw_rad, 0.0), "{}", p.yaw_rad);
        // 180 deg about y ([0, 1, 0, 0]): forward +z habitat = our -y, yaw -90 deg.
        let p = pose_from_habitat([0.0; 3], [0.0, 1.0, 0.0, 0.0]).unwrap();
        assert!(close(p.yaw_rad, -FRAC_PI_2), "{}", p.yaw_rad);
    }

    #[test]
    fn unnormalised_quaternions_are_normalised_and_zero_is_refused() {
        let p = pose_from_habitat([0.0; 3], [0.0, 2.0, 0.0, 2.0]).unwrap();
        assert!(close(p.yaw_rad.abs(), PI));
        assert!(pose_from_habitat([0.0; 3], [0.0; 4]).is_none());
        assert!(pose_from_habitat([0.0; 3], [f64::NAN, 0.0, 0.0, 1.0]).is_none());
    }
}
