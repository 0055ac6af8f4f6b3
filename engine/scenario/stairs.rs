//! The plan geometry of a staircase (`world.stairs`): where its steps and landing lie and
//! how high each is. `python_tools/world_layout.py` builds the same boxes; the generator
//! and the validator read the footprint from here.

use super::world::{StairShape, StairSpec, StairTurn};

/// One solid block of a staircase: a step or the landing of an L shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StairBlock {
    /// Footprint `[x, y]` corners, axis-aligned, metres.
    pub min: [f64; 2],
    pub max: [f64; 2],
    /// Height of its top above the lower storey's floor, metres.
    pub top: f64,
}

/// Unit vector of an axis-aligned climb direction in degrees (rounded to the nearest
/// quarter turn: the validator refuses other angles).
fn axis(yaw_deg: f64) -> [f64; 2] {
    match ((yaw_deg / 90.0).round() as i64).rem_euclid(4) {
        0 => [1.0, 0.0],
        1 => [0.0, 1.0],
        2 => [-1.0, 0.0],
        _ => [0.0, -1.0],
    }
}

fn rect(centre: [f64; 2], along: [f64; 2], length: f64, width: f64) -> ([f64; 2], [f64; 2]) {
    let half = [
        (along[0].abs() * length + along[1].abs() * width) / 2.0,
        (along[1].abs() * length + along[0].abs() * width) / 2.0,
    ];
    (
        [centre[0] - half[0], centre[1] - half[1]],
        [centre[0] + half[0], centre[1] + half[1]],
    )
}

impl StairSpec {
    /// Risers of the first flight (all of them for a straight stair).
    pub fn first_flight(&self) -> u32 {
        match self.shape {
            StairShape::Straight => self.steps,
            StairShape::L => self.landing_after.unwrap_or(self.steps / 2),
        }
    }

    /// The direction the last flight climbs.
    pub fn last_direction(&self) -> [f64; 2] {
        let d = axis(self.yaw);
        match (self.shape, self.turn.unwrap_or_default()) {
            (StairShape::Straight, _) => d,
            (StairShape::L, StairTurn::Left) => [-d[1], d[0]],
            (StairShape::L, StairTurn::Right) => [d[1], -d[0]],
        }
    }

    /// The steps (box i's top at (i + 1) * rise; the last one level with the upper floor)
    /// and, for an L shape, the square landing at the first flight's height, in climbing
    /// order. `rise_total` is the upper storey's floor height minus the lower one's.
    pub fn blocks(&self, rise_total: f64) -> Vec<StairBlock> {
        let rise = rise_total / f64::from(self.steps.max(1));
        let d = axis(self.yaw);
        let mut out = Vec::new();
        let n1 = self.first_flight();
        let at = |origin: [f64; 2], dir: [f64; 2], s: f64| {
            [origin[0] + dir[0] * s, origin[1] + dir[1] * s]
        };
        for i in 0..n1 {
            let c = at(self.at, d, (f64::from(i) + 0.5) * self.tread);
            let (min, max) = rect(c, d, self.tread, self.width);
            out.push(StairBlock {
                min,
                max,
                top: f64::from(i + 1) * rise,
            });
        }
        if self.shape == StairShape::L {
            let landing = at(self.at, d, f64::from(n1) * self.tread + self.width / 2.0);
            let (min, max) = rect(landing, d, self.width, self.width);
            out.push(StairBlock {
                min,
                max,
                top: f64::from(n1) * rise,
            });
            let d2 = self.last_direction();
            let foot = at(landing, d2, self.width / 2.0);
            for j in 0..self.steps - n1 {
                let c = at(foot, d2, (f64::from(j) + 0.5) * self.tread);
                let (min, max) = rect(c, d2, self.tread, self.width);
                out.push(StairBlock {
                    min,
                    max,
                    top: f64::from(n1 + j + 1) * rise,
                });
            }
        }
        out
    }

    /// Centre of the far edge of the last step, where the upper floor begins, `[x, y]`.
    pub fn top(&self) -> [f64; 2] {
        let d = self.last_direction();
        match self.blocks(1.0).pop() {
            Some(b) => [
                (b.min[0] + b.max[0]) / 2.0 + d[0] * self.tread / 2.0,
                (b.min[1] + b.max[1]) / 2.0 + d[1] * self.tread / 2.0,
            ],
            None => self.at,
        }
    }

    /// Horizontal length of the walking line through the middle of the steps, metres: the
    /// flights plus, for an L shape, half the landing on each side of the turn.
    pub fn run_m(&self) -> f64 {
        let treads = f64::from(self.steps) * self.tread;
        match self.shape {
            StairShape::Straight => treads,
            StairShape::L => treads + self.width,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stair(shape: StairShape) -> StairSpec {
        StairSpec {
            storey: 0,
            shape,
            at: [1.0, 2.0],
            yaw: 90.0,
            width: 1.0,
            steps: 16,
            tread: 0.25,
            landing_after: Some(8),
            turn: Some(StairTurn::Right),
        }
    }

    #[test]
    fn a_straight_stair_climbs_its_rise_over_steps_times_tread() {
        let s = stair(StairShape::Straight);
        let b = s.blocks(2.8);
        assert_eq!(b.len(), 16);
        assert!((b[0].top - 0.175).abs() < 1e-12);
        assert!((b[15].top - 2.8).abs() < 1e-12);
        assert_eq!(b[0].min, [0.5, 2.0]);
        assert_eq!(b[0].max, [1.5, 2.25]);
        assert_eq!(s.top(), [1.0, 6.0]);
        assert_eq!(s.run_m(), 4.0);
    }

    #[test]
    fn an_l_stair_turns_at_a_landing_level_with_its_first_flight() {
        let s = stair(StairShape::L);
        let b = s.blocks(2.8);
        assert_eq!(b.len(), 17);
        // Landing: y from 2 + 8 * 0.25 = 4 to 5, at the first flight's height.
        assert_eq!((b[8].min, b[8].max), ([0.5, 4.0], [1.5, 5.0]));
        assert!((b[8].top - 1.4).abs() < 1e-12);
        // Turning right from +y climbs +x, starting at the landing's east edge.
        assert_eq!((b[9].min, b[9].max), ([1.5, 4.0], [1.75, 5.0]));
        assert_eq!(s.top(), [3.5, 4.5]);
        assert_eq!(s.run_m(), 5.0);
    }
}
