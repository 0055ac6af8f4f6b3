//! Where a generated house's staircase stands: in the ground floor's hall (a band along one
//! long outer wall), the first flight's side 0.1 m off that wall, straight or L-shaped (the
//! landing in the hall's end corner, the second flight turned inward); the areas furniture
//! and upper-floor walls must leave free (the steps, the stairwell with its railing, a strip
//! in front of the first step and beyond the last); and the stair's walking line and length.
//! The boxes themselves come from `StairSpec::blocks`, the one geometry definition.

use super::gen_spec::r2;
use super::grid::Footprint;
use super::rng::SplitMix64;
use crate::scenario::{StairShape, StairSpec, StairTurn};

/// Free floor left in front of the first step and beyond the last (the brief's least is
/// 0.6 m; 0.8 m leaves the agent room to turn there).
pub const STAIR_STRIP_M: f64 = 0.8;
/// Gap between the flight's side and the wall face it runs along.
const WALL_GAP_M: f64 = 0.1;
/// Half the wall thickness: a room's wall face is this far inside its rectangle.
const HALF_WALL_M: f64 = 0.05;
/// The upper floor's railing around the stairwell, counted as this much extra footprint.
pub const RAILING_M: f64 = 0.1;
/// Where the agent stands to take the stairs: this far out from the first step's edge (and
/// beyond the last step's), inside the strips.
pub const STAND_OFF_M: f64 = 0.35;
/// Steepest rise per step a generated stair gets (habitat climbs 0.2 m).
pub const MAX_RISE_M: f64 = 0.18;

/// A band of the floor plan in its own frame: `u` along its length from `origin`, `v`
/// across it away from the outer wall (the wall at v = 0).
#[derive(Debug, Clone, Copy)]
pub struct Band {
    pub origin: [f64; 2],
    pub u: [f64; 2],
    pub v: [f64; 2],
    pub length: f64,
    pub width: f64,
}

impl Band {
    pub fn at(&self, u: f64, v: f64) -> [f64; 2] {
        [
            self.origin[0] + u * self.u[0] + v * self.v[0],
            self.origin[1] + u * self.u[1] + v * self.v[1],
        ]
    }

    /// The band as a room rectangle `[x0, y0, x1, y1]`.
    pub fn rect(&self) -> [f64; 4] {
        let (a, b) = (self.at(0.0, 0.0), self.at(self.length, self.width));
        [
            a[0].min(b[0]),
            a[1].min(b[1]),
            a[0].max(b[0]),
            a[1].max(b[1]),
        ]
    }
}

fn yaw_deg(d: [f64; 2]) -> f64 {
    let y = d[1].atan2(d[0]).to_degrees().round();
    if y < 0.0 { y + 360.0 } else { y }
}

/// A staircase for `band` climbing `rise_m`: 16-18 risers (each at most [`MAX_RISE_M`]),
/// 0.25-0.3 m treads, 0.9 or 1.0 m wide; L-shaped when the seed says so and the band is
/// wide enough for a second flight of at least three steps. None if the band is too short.
pub fn place_stair(rng: &mut SplitMix64, band: &Band, rise_m: f64) -> Option<StairSpec> {
    let least = (rise_m / MAX_RISE_M).ceil() as u32;
    let steps = least.max(16) + rng.index(3) as u32;
    let tread = [0.25, 0.27, 0.3][rng.index(3)];
    let width = [0.9, 1.0][rng.index(2)];
    let want_l = rng.chance(0.5);
    let side = HALF_WALL_M + WALL_GAP_M;
    let v_mid = side + width / 2.0;
    // Room at either end: the wall face, the strip, a margin.
    let end = HALF_WALL_M + STAIR_STRIP_M + 0.05;
    let n2 = ((band.width - 2.0 * side - width) / tread)
        .floor()
        .min(f64::from(steps / 2));
    if want_l && n2 >= 3.0 {
        let n2 = n2 as u32;
        let n1 = steps - n2;
        let u0 = band.length - side - width - f64::from(n1) * tread;
        if u0 >= end {
            let d = band.u;
            let left = [-d[1], d[0]];
            let turn = if (left[0] - band.v[0]).abs() + (left[1] - band.v[1]).abs() < 1e-9 {
                StairTurn::Left
            } else {
                StairTurn::Right
            };
            return Some(StairSpec {
                storey: 0,
                shape: StairShape::L,
                at: band.at(u0, v_mid).map(r2),
                yaw: yaw_deg(d),
                width,
                steps,
                tread,
                landing_after: Some(n1),
                turn: Some(turn),
            });
        }
    }
    let run = f64::from(steps) * tread;
    let room = band.length - 2.0 * end - run;
    if room < 0.0 {
        return None;
    }
    let u0 = ((end + rng.range(0.0, room)) * 20.0).floor() / 20.0;
    Some(StairSpec {
        storey: 0,
        shape: StairShape::Straight,
        at: band.at(u0.max(end), v_mid).map(r2),
        yaw: yaw_deg(band.u),
        width,
        steps,
        tread,
        landing_after: None,
        turn: None,
    })
}

/// `[x0, y0, x1, y1]` of an axis-aligned box.
pub type Rect = [f64; 4];

pub fn rect_footprint(r: Rect) -> Footprint {
    Footprint::Rect {
        cx: (r[0] + r[2]) / 2.0,
        cy: (r[1] + r[3]) / 2.0,
        hx: (r[2] - r[0]) / 2.0,
        hy: (r[3] - r[1]) / 2.0,
        yaw_rad: 0.0,
    }
}

pub fn grow(r: Rect, by: f64) -> Rect {
    [r[0] - by, r[1] - by, r[2] + by, r[3] + by]
}

/// The rectangle swept from the segment of width `width` centred at `edge` (perpendicular
/// to `dir`) a distance `depth` along `dir`.
fn strip(edge: [f64; 2], dir: [f64; 2], width: f64, depth: f64) -> Rect {
    let far = [edge[0] + dir[0] * depth, edge[1] + dir[1] * depth];
    let across = [dir[1].abs() * width / 2.0, dir[0].abs() * width / 2.0];
    [
        edge[0].min(far[0]) - across[0],
        edge[1].min(far[1]) - across[1],
        edge[0].max(far[0]) + across[0],
        edge[1].max(far[1]) + across[1],
    ]
}

/// The stair's geometry as the generator uses it: boxes, strips, walking line, length.
#[derive(Debug, Clone)]
pub struct StairPlan {
    pub spec: StairSpec,
    pub rise_m: f64,
}

impl StairPlan {
    pub fn first_direction(&self) -> [f64; 2] {
        let r = self.spec.yaw.to_radians();
        [r.cos().round(), r.sin().round()]
    }

    /// Footprints of the steps and the landing (`StairSpec::blocks`).
    pub fn block_rects(&self) -> Vec<Rect> {
        self.spec
            .blocks(self.rise_m)
            .iter()
            .map(|b| [b.min[0], b.min[1], b.max[0], b.max[1]])
            .collect()
    }

    /// The free strip in front of the first step (ground floor).
    pub fn foot_strip(&self) -> Rect {
        let d = self.first_direction();
        strip(self.spec.at, [-d[0], -d[1]], self.spec.width, STAIR_STRIP_M)
    }

    /// The free strip beyond the last step (upper floor).
    pub fn top_strip(&self) -> Rect {
        strip(
            self.spec.top(),
            self.spec.last_direction(),
            self.spec.width,
            STAIR_STRIP_M,
        )
    }

    /// The stairwell with its railing: the upper floor's hole, one box per block.
    pub fn stairwell(&self) -> Vec<Rect> {
        self.block_rects()
            .into_iter()
            .map(|r| grow(r, RAILING_M))
            .collect()
    }

    /// Bounding box of the stairwell and the top strip: no upper-floor wall may cross it.
    pub fn upper_keep(&self) -> Rect {
        let mut all = self.stairwell();
        all.push(self.top_strip());
        all.into_iter()
            .reduce(|a, b| {
                [
                    a[0].min(b[0]),
                    a[1].min(b[1]),
                    a[2].max(b[2]),
                    a[3].max(b[3]),
                ]
            })
            .unwrap_or([0.0; 4])
    }

    /// Where the agent stands at the foot (ground floor) and at the top (upper floor).
    pub fn foot_point(&self) -> [f64; 2] {
        let d = self.first_direction();
        let a = self.spec.at;
        [a[0] - d[0] * STAND_OFF_M, a[1] - d[1] * STAND_OFF_M]
    }

    pub fn top_point(&self) -> [f64; 2] {
        let (t, d) = (self.spec.top(), self.spec.last_direction());
        [t[0] + d[0] * STAND_OFF_M, t[1] + d[1] * STAND_OFF_M]
    }

    /// The walking line from the first step's edge to the last step's, `[x, y]`: through
    /// the landing's centre for an L.
    pub fn walking_line(&self) -> Vec<[f64; 2]> {
        let mut line = vec![self.spec.at];
        if self.spec.shape == StairShape::L {
            let blocks = self.spec.blocks(self.rise_m);
            let landing = blocks[self.spec.first_flight() as usize];
            line.push([
                (landing.min[0] + landing.max[0]) / 2.0,
                (landing.min[1] + landing.max[1]) / 2.0,
            ]);
        }
        line.push(self.spec.top());
        line
    }

    /// Length of the walk from the first step's edge to the last step's in 3-D: each
    /// flight's hypot(run, rise), plus the landing's width for an L (half in, half out).
    pub fn length_3d_m(&self) -> f64 {
        let s = &self.spec;
        let rise = self.rise_m / f64::from(s.steps);
        let flight = |n: u32| (f64::from(n) * s.tread).hypot(f64::from(n) * rise);
        match s.shape {
            StairShape::Straight => flight(s.steps),
            StairShape::L => {
                let n1 = s.first_flight();
                flight(n1) + s.width + flight(s.steps - n1)
            }
        }
    }

    /// Rise of one step, metres.
    pub fn step_rise_m(&self) -> f64 {
        self.rise_m / f64::from(self.spec.steps)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn south_band() -> Band {
        Band {
            origin: [0.0, 0.0],
            u: [1.0, 0.0],
            v: [0.0, 1.0],
            length: 9.0,
            width: 3.0,
        }
    }

    #[test]
    fn placed_stairs_keep_their_rise_tread_and_strips_inside_the_band() {
        for seed in 0..40 {
            let band = south_band();
            let spec = place_stair(&mut SplitMix64::new(seed), &band, 2.8).expect("fits");
            let plan = StairPlan { spec, rise_m: 2.8 };
            assert!(plan.step_rise_m() <= MAX_RISE_M, "seed {seed}");
            assert!((0.25..=0.3).contains(&plan.spec.tread));
            let hall = band.rect();
            let inner = grow(hall, -HALF_WALL_M);
            let mut inside = plan.block_rects();
            inside.push(plan.foot_strip());
            for r in inside {
                assert!(
                    r[0] >= inner[0] - 1e-9
                        && r[1] >= inner[1] - 1e-9
                        && r[2] <= inner[2] + 1e-9
                        && r[3] <= inner[3] + 1e-9,
                    "seed {seed}: {r:?} leaves the hall {inner:?}"
                );
            }
            // Against the outer wall (y = 0): the first flight's side is 0.1 m off its face.
            let first = plan.block_rects()[0];
            assert!((first[1] - 0.15).abs() < 1e-9, "seed {seed}: {first:?}");
        }
    }

    #[test]
    fn stair_length_is_the_hypotenuse_of_each_flight_plus_the_landing() {
        let straight = StairPlan {
            spec: StairSpec {
                storey: 0,
                shape: StairShape::Straight,
                at: [1.0, 0.65],
                yaw: 0.0,
                width: 1.0,
                steps: 16,
                tread: 0.25,
                landing_after: None,
                turn: None,
            },
            rise_m: 2.8,
        };
        // 16 x 0.25 = 4.0 m run, 2.8 m rise: hypot = 4.8826 m.
        assert!((straight.length_3d_m() - 4.0f64.hypot(2.8)).abs() < 1e-12);
        let l = StairPlan {
            spec: StairSpec {
                shape: StairShape::L,
                landing_after: Some(10),
                turn: Some(StairTurn::Left),
                ..straight.spec.clone()
            },
            rise_m: 2.8,
        };
        // Flights of 10 and 6 risers (0.175 m): hypot(2.5, 1.75) + 1.0 + hypot(1.5, 1.05).
        let hand = 2.5f64.hypot(1.75) + 1.0 + 1.5f64.hypot(1.05);
        assert!((l.length_3d_m() - hand).abs() < 1e-12);
        assert_eq!(l.walking_line().len(), 3);
        let mid = l.walking_line()[1];
        assert!(
            (mid[0] - 4.0).abs() < 1e-12 && (mid[1] - 0.65).abs() < 1e-12,
            "{mid:?}"
        );
    }
}
