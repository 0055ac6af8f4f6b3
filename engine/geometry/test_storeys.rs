//! Hand-built two-storey span fields for tests, their stairs the scenario's own
//! `StairSpec::blocks`: floors at 0 and 2.8 m, the stairwell cut out of the upper floor with
//! a railing ring around it except on the arrival edge, the lower floor hidden under the
//! solid steps (as the multi-storey contract's world builds them).

use super::{SpanField, SpanId, SpanLayer};
use crate::scenario::{StairBlock, StairShape, StairSpec};

pub(crate) const CELL: f64 = 0.05;
pub(crate) const UPPER: f64 = 2.8;
pub(crate) const CLIMB: f64 = 0.2;

fn inside(b: &StairBlock, p: [f64; 2]) -> bool {
    (b.min[0]..b.max[0]).contains(&p[0]) && (b.min[1]..b.max[1]).contains(&p[1])
}

/// Past the last step's far edge, within its width: where the railing opens.
fn arrival(stair: &StairSpec, last: &StairBlock, p: [f64; 2]) -> bool {
    let d = stair.last_direction();
    let beyond = if d[0] != 0.0 {
        (p[0] - (last.min[0] + last.max[0]) / 2.0) * d[0] > 0.0
            && (last.min[1]..last.max[1]).contains(&p[1])
    } else {
        (p[1] - (last.min[1] + last.max[1]) / 2.0) * d[1] > 0.0
            && (last.min[0]..last.max[0]).contains(&p[0])
    };
    beyond && !inside(last, p)
}

/// A `w` x `h` house (cells of 5 cm, corner at the origin) with `stair` between its floors.
pub(crate) fn two_storeys(stair: &StairSpec, w: usize, h: usize) -> SpanField {
    two_storeys_with(stair, w, h, |_| false)
}

/// [`two_storeys`] with the upper floor not standable where `blocked` (under or against
/// furniture).
pub(crate) fn two_storeys_with(
    stair: &StairSpec,
    w: usize,
    h: usize,
    blocked: impl Fn([f64; 2]) -> bool,
) -> SpanField {
    let blocks = stair.blocks(UPPER);
    let rise = UPPER / f64::from(stair.steps);
    // An L's landing is the block after its first flight; it is level (grade 0).
    let landing = (stair.shape == StairShape::L).then(|| stair.first_flight() as usize);
    let centre = |i: usize| [((i % w) as f64 + 0.5) * CELL, ((i / w) as f64 + 0.5) * CELL];
    let block_at = |p: [f64; 2]| blocks.iter().position(|b| inside(b, p));
    let n = w * h;
    let (mut low, mut low_grade) = (vec![0.0f32; n], vec![0.0f32; n]);
    let (mut up, up_grade) = (vec![UPPER as f32; n], vec![0.0f32; n]);
    for i in 0..n {
        let p = centre(i);
        if let Some(k) = block_at(p) {
            low[i] = blocks[k].top as f32;
            low_grade[i] = if landing == Some(k) {
                0.0
            } else {
                (rise / stair.tread) as f32
            };
            up[i] = f32::NAN;
            continue;
        }
        let near_well = (-1..=1).any(|dy: i32| {
            (-1..=1).any(|dx: i32| {
                block_at([p[0] + f64::from(dx) * CELL, p[1] + f64::from(dy) * CELL]).is_some()
            })
        });
        if blocked(p) || (near_well && !arrival(stair, blocks.last().unwrap(), p)) {
            up[i] = f32::NAN; // furniture or the railing
        }
    }
    let layers = vec![
        SpanLayer {
            height: low,
            grade: low_grade,
        },
        SpanLayer {
            height: up,
            grade: up_grade,
        },
    ];
    SpanField::new([0.0, 0.0], CELL, w, h, layers).unwrap()
}

pub(crate) fn span(f: &SpanField, p: [f64; 3]) -> SpanId {
    f.span_near(f.cell_of([p[0], p[1]]).unwrap(), p[2], 0.01)
        .unwrap()
}

/// The reference scenario's stair: 16 risers along +x from [0.5, 0.65], 1 m wide.
pub(crate) fn straight(steps: u32, tread: f64) -> StairSpec {
    StairSpec {
        storey: 0,
        shape: StairShape::Straight,
        at: [0.5, 0.65],
        yaw: 0.0,
        width: 1.0,
        steps,
        tread,
        landing_after: None,
        turn: None,
    }
}
