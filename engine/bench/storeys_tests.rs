//! Two-storey houses by construction: the staircase stands inside a ground-floor room and
//! arrives inside an upper room, with free strips at both ends; no furniture on the steps,
//! the stairwell or the strips; the episode geodesic adds the stair's 3-D length.

use super::grid::{Footprint, NavGrid};
use super::rng::SplitMix64;
use super::stairs_place::{MAX_RISE_M, Rect, StairPlan};
use super::storey_episodes::FloorsContext;
use super::storeys::{StoreyedHouse, UPPER_FLOOR_Z_M, generate_storeyed_house};
use crate::scenario::StairShape;

const CLEARANCE_M: f64 = 0.15;
/// The least free strip the houses promise in front of the first step and beyond the last.
const STRIP_M: f64 = 0.6;

fn houses() -> Vec<StoreyedHouse> {
    (0..10)
        .map(|seed| {
            generate_storeyed_house(&mut SplitMix64::new(seed), CLEARANCE_M).expect("a house")
        })
        .collect()
}

/// `r` lies inside the wall faces of room rectangle `room` (0.05 m half walls).
fn inside_walls(r: Rect, room: [f64; 4]) -> bool {
    r[0] >= room[0] + 0.05 - 1e-9
        && r[1] >= room[1] + 0.05 - 1e-9
        && r[2] <= room[2] - 0.05 + 1e-9
        && r[3] <= room[3] - 0.05 + 1e-9
}

/// The strip of depth `depth` past the edge centred at `edge`, along `dir`.
fn strip(edge: [f64; 2], dir: [f64; 2], width: f64, depth: f64) -> Rect {
    let far = [edge[0] + dir[0] * depth, edge[1] + dir[1] * depth];
    let half = [dir[1].abs() * width / 2.0, dir[0].abs() * width / 2.0];
    [
        edge[0].min(far[0]) - half[0],
        edge[1].min(far[1]) - half[1],
        edge[0].max(far[0]) + half[0],
        edge[1].max(far[1]) + half[1],
    ]
}

/// Whether footprint `f` and rectangle `r` share floor (sampled on a 1 cm lattice over `r`).
fn overlaps(f: &Footprint, r: Rect) -> bool {
    let (nx, ny) = (
        ((r[2] - r[0]) / 0.01) as usize,
        ((r[3] - r[1]) / 0.01) as usize,
    );
    (0..=ny).any(|j| {
        (0..=nx).any(|i| f.distance([r[0] + i as f64 * 0.01, r[1] + j as f64 * 0.01]) == 0.0)
    })
}

#[test]
fn the_staircase_stands_in_a_ground_floor_room_and_arrives_in_an_upper_room() {
    let mut shapes = Vec::new();
    for (seed, h) in houses().iter().enumerate() {
        let s = &h.stair;
        shapes.push(s.spec.shape);
        assert!((UPPER_FLOOR_Z_M - (2.5 + 0.3)).abs() < 1e-12);
        assert!(s.step_rise_m() <= MAX_RISE_M && (0.25..=0.3).contains(&s.spec.tread));
        let hall = &h.floors[0].rooms[h.stair_rooms[0]];
        assert_eq!(hall.room_type, "hallway", "seed {seed}");
        // Every step and the landing inside the hall's walls, the first flight along a wall.
        let blocks = s.block_rects();
        assert!(
            blocks.iter().all(|b| inside_walls(*b, hall.rect)),
            "seed {seed}"
        );
        let first = blocks[0];
        let off_wall = [
            first[0] - hall.rect[0],
            first[1] - hall.rect[1],
            hall.rect[2] - first[2],
            hall.rect[3] - first[3],
        ];
        assert!(
            off_wall.iter().any(|d| (d - 0.15).abs() < 1e-6),
            "seed {seed}: {off_wall:?}"
        );
        // Free strips: 0.6 m before the first step (ground floor), beyond the last (upper).
        let d0 = s.first_direction();
        let foot = strip(s.spec.at, [-d0[0], -d0[1]], s.spec.width, STRIP_M);
        let top = strip(s.spec.top(), s.spec.last_direction(), s.spec.width, STRIP_M);
        assert!(
            inside_walls(foot, hall.rect),
            "seed {seed}: foot strip {foot:?}"
        );
        let landing = &h.floors[1].rooms[h.stair_rooms[1]];
        assert!(
            inside_walls(top, landing.rect),
            "seed {seed}: top strip {top:?}"
        );
        // The whole stairwell (with its railing) is inside that one upper room: no upper
        // wall stands over the stairs.
        assert!(
            s.stairwell().iter().all(|b| inside_walls(*b, landing.rect)),
            "seed {seed}"
        );
        for (k, r) in [(0, foot), (1, top)] {
            assert!(
                !h.floors[k]
                    .objects
                    .iter()
                    .any(|o| overlaps(&o.footprint(), r)),
                "seed {seed}: furniture on the strip of floor {k}"
            );
        }
    }
    assert!(shapes.contains(&StairShape::Straight) && shapes.contains(&StairShape::L));
}

#[test]
fn no_object_overlaps_a_stair_block_or_the_stairwell() {
    for (seed, h) in houses().iter().enumerate() {
        for o in &h.floors[0].objects {
            for b in h.stair.block_rects() {
                assert!(
                    !overlaps(&o.footprint(), b),
                    "seed {seed}: {} on a step",
                    o.category
                );
            }
        }
        for o in &h.floors[1].objects {
            for b in h.stair.stairwell() {
                assert!(
                    !overlaps(&o.footprint(), b),
                    "seed {seed}: {} over the stairwell",
                    o.category
                );
            }
        }
    }
}

/// The floor-to-floor cost of a straight stair of 16 risers, 0.25 m treads, 2.8 m: the flat
/// walk from the foot cell to the first step, hypot(4.0, 2.8), the flat walk off the top.
#[test]
fn the_cross_floor_geodesic_adds_the_stairs_three_dimensional_length() {
    // A straight stair made shorter stays inside its hall and landing.
    let mut h = houses()
        .into_iter()
        .find(|h| h.stair.spec.shape == StairShape::Straight)
        .expect("a straight stair among the houses");
    h.stair = StairPlan {
        spec: crate::scenario::StairSpec {
            steps: 16,
            tread: 0.25,
            ..h.stair.spec.clone()
        },
        rise_m: UPPER_FLOOR_Z_M,
    };
    for f in &mut h.floors {
        f.objects.clear();
    }
    let grids = [0, 1].map(|k| NavGrid::build(&h.floor_plan(k), CLEARANCE_M, 0.05));
    let ctx = FloorsContext::new(&h, &grids, 1.0, 4.0, true).expect("both ends free");
    let foot = grids[0].centre_of(ctx.ends[0]);
    let top_cell = grids[1].centre_of(ctx.ends[1]);
    let (at, top) = (h.stair.spec.at, h.stair.spec.top());
    let flat = (foot[0] - at[0]).hypot(foot[1] - at[1])
        + (top_cell[0] - top[0]).hypot(top_cell[1] - top[1]);
    let hand = flat + 4.0f64.hypot(2.8);
    assert!(
        (ctx.stair_m - hand).abs() < 1e-9,
        "{} vs {hand}",
        ctx.stair_m
    );
    // The stand-off points sit 0.35 m out from the steps, so the flat bits are ~0.7 m.
    assert!((flat - 0.7).abs() < 0.08, "{flat}");
    assert!(grids[0].is_free(ctx.ends[0]) && grids[1].is_free(ctx.ends[1]));
}
