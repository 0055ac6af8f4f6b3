//! Two-storey houses (`generate --storeys 2`): one rectangular outline for both floors; the
//! ground floor is a hall along a long outer wall (the staircase stands in it, against that
//! wall) plus living room, kitchen and a bathroom or office; the upper floor is tiled on its
//! own (a landing holding the stairwell and the top of the stairs, bedrooms, a bathroom).
//! Doors per storey, furniture off the steps, the stairwell and both strips.

use super::gen_spec::{GenStorey, GenWorld, r2};
use super::grid::{FloorPlan, Footprint, NavGrid};
use super::house::{
    DOOR_KEEPOUT_M, FURNITURE_GAP_M, Furniture, House, Room, footprints_apart, furnish_with,
    place_doors, snap,
};
use super::rng::SplitMix64;
use super::stairs_place::{Band, Rect, StairPlan, place_stair, rect_footprint};
use super::storey_split::split_keeping;
use crate::scenario::StairShape;

/// Wall height of generated houses (as `House::to_world` writes it).
const WALL_HEIGHT_M: f64 = 2.5;
/// The upper floor's height: the wall plus a 0.3 m slab.
pub const UPPER_FLOOR_Z_M: f64 = WALL_HEIGHT_M + 0.3;

#[derive(Debug, Clone)]
pub struct StoreyedHouse {
    /// Storey 0 (ground) and storey 1 (upper): each floor's rooms, doors and furniture.
    pub floors: [House; 2],
    pub stair: StairPlan,
    /// Index of the ground-floor room holding the stairs and of the upper room they reach.
    pub stair_rooms: [usize; 2],
}

impl StoreyedHouse {
    pub fn z(&self, storey: usize) -> f64 {
        if storey == 0 { 0.0 } else { UPPER_FLOOR_Z_M }
    }

    /// What the agent cannot walk through on `storey` besides walls and furniture: the
    /// steps below (solid boxes), the stairwell and its railing above.
    pub fn stair_obstacles(&self, storey: usize) -> Vec<Footprint> {
        let rects = if storey == 0 {
            self.stair.block_rects()
        } else {
            self.stair.stairwell()
        };
        rects.into_iter().map(rect_footprint).collect()
    }

    /// Where furniture may not stand on `storey`: the stair's boxes and the strip at its
    /// end there.
    pub fn keep_out(&self, storey: usize) -> Vec<Rect> {
        let (mut rects, strip) = if storey == 0 {
            (self.stair.block_rects(), self.stair.foot_strip())
        } else {
            (self.stair.stairwell(), self.stair.top_strip())
        };
        rects.push(strip);
        rects
    }

    pub fn floor_plan(&self, storey: usize) -> FloorPlan {
        let mut plan = self.floors[storey].floor_plan();
        plan.obstacles.extend(self.stair_obstacles(storey));
        plan
    }

    /// The stair's end on `storey`: where the agent stands at its foot or top.
    pub fn stair_end(&self, storey: usize) -> [f64; 2] {
        if storey == 0 {
            self.stair.foot_point()
        } else {
            self.stair.top_point()
        }
    }

    /// Words for the stair: "straight" or "L-shaped".
    pub fn stair_words(&self) -> &'static str {
        match self.stair.spec.shape {
            StairShape::Straight => "straight",
            StairShape::L => "L-shaped",
        }
    }

    /// The `world:` section: both floors' rooms and objects tagged with their storey.
    pub fn to_world(&self, furnished: bool) -> GenWorld {
        let mut world = self.floors[0].to_world(furnished);
        let upper = self.floors[1].to_world(furnished);
        world.rooms.extend(upper.rooms.into_iter().map(|mut r| {
            r.storey = 1;
            r
        }));
        world.doors.extend(upper.doors);
        world.objects.extend(upper.objects.into_iter().map(|mut o| {
            o.storey = 1;
            o
        }));
        world.storeys = vec![
            GenStorey { z: 0.0 },
            GenStorey {
                z: r2(UPPER_FLOOR_Z_M),
            },
        ];
        world.stairs = vec![self.stair.spec.clone()];
        world
    }
}

/// Whether every room of a floor, and the stair's end there, is reachable.
pub fn floor_connected(
    plan: &FloorPlan,
    rooms: &[Room],
    stair_end: [f64; 2],
    clearance_m: f64,
    cell_m: f64,
) -> bool {
    let grid = NavGrid::build(plan, clearance_m, cell_m);
    let mut seeds: Vec<Option<usize>> = vec![None; rooms.len()];
    for idx in 0..grid.len() {
        if grid.is_free(idx)
            && let Some(r) = rooms.iter().position(|r| r.contains(grid.centre_of(idx)))
            && seeds[r].is_none()
        {
            seeds[r] = Some(idx);
        }
    }
    seeds.push(grid.index_of(stair_end).filter(|&i| grid.is_free(i)));
    let Some(Some(first)) = seeds.first().copied() else {
        return false;
    };
    let field = grid.distance_field(&[first]);
    seeds
        .iter()
        .all(|c| c.is_some_and(|c| field[c].is_finite()))
}

/// Name rooms by type across both floors ("bedroom", "bedroom 2"); a name given is kept.
fn name_rooms(floors: &mut [Vec<Room>; 2]) {
    let mut seen: Vec<(String, usize)> = Vec::new();
    for room in floors.iter_mut().flatten() {
        if !room.name.is_empty() {
            continue;
        }
        let words = room.words();
        let n = seen.iter_mut().find(|(w, _)| *w == words).map(|(_, n)| {
            *n += 1;
            *n
        });
        room.name = match n {
            Some(n) => format!("{words} {n}"),
            None => {
                seen.push((words.clone(), 1));
                words
            }
        };
    }
}

fn room(rect: [f64; 4], room_type: &str, name: &str) -> Room {
    Room {
        name: name.to_string(),
        room_type: room_type.to_string(),
        rect,
        called: None,
    }
}

/// Types by area, largest first (the rest are `fill`).
fn typed(rects: &[[f64; 4]], types: &[&str], fill: &str) -> Vec<Room> {
    let mut order: Vec<usize> = (0..rects.len()).collect();
    order.sort_by(|&a, &b| {
        let area = |r: &[f64; 4]| (r[2] - r[0]) * (r[3] - r[1]);
        area(&rects[b]).total_cmp(&area(&rects[a])).then(a.cmp(&b))
    });
    let mut rooms: Vec<Room> = rects.iter().map(|r| room(*r, fill, "")).collect();
    for (slot, &i) in order.iter().enumerate() {
        if let Some(t) = types.get(slot) {
            rooms[i].room_type = t.to_string();
        }
    }
    rooms
}

/// Doors away from the stair (a doorway onto the side of a flight or the stairwell is
/// blocked); a few tries of the random spanning tree.
fn doors_clear_of(
    rng: &mut SplitMix64,
    rooms: &[Room],
    stair: &[Rect],
) -> Option<Vec<super::house::Door>> {
    for _ in 0..12 {
        let Some(doors) = place_doors(rng, rooms) else {
            continue;
        };
        let clear = doors.iter().all(|d| {
            stair
                .iter()
                .all(|r| rect_footprint(*r).distance(d.at) >= DOOR_KEEPOUT_M)
        });
        if clear {
            return Some(doors);
        }
    }
    None
}

/// Furniture by room type as in one-storey houses, kept off `keep_out`, and only where the
/// floor stays connected (the stair's end included).
fn furnish_floor(
    rng: &mut SplitMix64,
    house: &mut House,
    keep_out: &[Rect],
    stair_obstacles: &[Footprint],
    stair_end: [f64; 2],
    clearance_m: f64,
) {
    let keep: Vec<Footprint> = keep_out.iter().map(|r| rect_footprint(*r)).collect();
    let off_the_stairs = |cand: &Furniture| {
        let fp = cand.footprint();
        keep.iter()
            .all(|k| footprints_apart(&fp, k, FURNITURE_GAP_M))
    };
    let floor_stays_connected = |house: &House| {
        let mut plan = house.floor_plan();
        plan.obstacles.extend_from_slice(stair_obstacles);
        floor_connected(&plan, &house.rooms, stair_end, clearance_m, 0.1)
    };
    furnish_with(rng, house, off_the_stairs, floor_stays_connected);
}

/// The hall band along the south or north wall, climbing east or west, by the seed.
fn hall_band(rng: &mut SplitMix64, w: f64, h: f64) -> Band {
    let width = snap(rng.range(2.6, 3.2));
    let north = rng.chance(0.5);
    let west = rng.chance(0.5);
    let (oy, vy) = if north { (h, -1.0) } else { (0.0, 1.0) };
    let (ox, ux) = if west { (w, -1.0) } else { (0.0, 1.0) };
    Band {
        origin: [ox, oy],
        u: [ux, 0.0],
        v: [0.0, vy],
        length: w,
        width,
    }
}

/// One two-storey house; retries its layout until both floors tile, connect and furnish.
pub fn generate_storeyed_house(rng: &mut SplitMix64, clearance_m: f64) -> Option<StoreyedHouse> {
    for _ in 0..50 {
        let (w, h) = (snap(rng.range(8.0, 11.0)), snap(rng.range(6.2, 8.4)));
        let band = hall_band(rng, w, h);
        let Some(spec) = place_stair(rng, &band, UPPER_FLOOR_Z_M) else {
            continue;
        };
        let stair = StairPlan {
            spec,
            rise_m: UPPER_FLOOR_Z_M,
        };
        let hall = band.rect();
        let rest = if band.v[1] > 0.0 {
            [0.0, hall[3], w, h]
        } else {
            [0.0, 0.0, w, hall[1]]
        };
        let k0 = 2 + rng.index(2);
        let Some(rects0) = split_keeping(rng, rest, k0, None) else {
            continue;
        };
        let extra = if rng.chance(0.5) {
            "bathroom"
        } else {
            "office"
        };
        let mut ground = vec![room(hall, "hallway", "")];
        ground.extend(typed(&rects0, &["living_room", "kitchen", extra], "office"));
        let keep = stair.upper_keep();
        let k1 = 3 + rng.index(3);
        let Some(rects1) = split_keeping(rng, [0.0, 0.0, w, h], k1, Some(keep)) else {
            continue;
        };
        let centre = [(keep[0] + keep[2]) / 2.0, (keep[1] + keep[3]) / 2.0];
        let Some(landing) = rects1.iter().position(|r| {
            centre[0] > r[0] && centre[0] < r[2] && centre[1] > r[1] && centre[1] < r[3]
        }) else {
            continue;
        };
        let others: Vec<[f64; 4]> = (0..rects1.len())
            .filter(|&i| i != landing)
            .map(|i| rects1[i])
            .collect();
        let third = if rng.chance(0.5) { "office" } else { "bedroom" };
        let mut upper_types = vec!["bedroom", "bedroom", third];
        upper_types.truncate(others.len() - 1);
        upper_types.push("bathroom");
        let mut upper = typed(&others, &upper_types, "bedroom");
        upper.insert(
            landing,
            Room {
                called: Some("landing"),
                ..room(rects1[landing], "hallway", "landing")
            },
        );
        let mut floors = [ground, upper];
        name_rooms(&mut floors);
        let [ground, upper] = floors;
        let Some(doors0) = doors_clear_of(rng, &ground, &stair.block_rects()) else {
            continue;
        };
        let Some(doors1) = doors_clear_of(rng, &upper, &stair.stairwell()) else {
            continue;
        };
        let mut house = StoreyedHouse {
            floors: [
                House {
                    rooms: ground,
                    doors: doors0,
                    objects: Vec::new(),
                },
                House {
                    rooms: upper,
                    doors: doors1,
                    objects: Vec::new(),
                },
            ],
            stair,
            stair_rooms: [0, landing],
        };
        let mut ok = true;
        for k in 0..2 {
            let (keep_out, obstacles, end) = (
                house.keep_out(k),
                house.stair_obstacles(k),
                house.stair_end(k),
            );
            furnish_floor(
                rng,
                &mut house.floors[k],
                &keep_out,
                &obstacles,
                end,
                clearance_m,
            );
            ok &= floor_connected(
                &house.floor_plan(k),
                &house.floors[k].rooms,
                end,
                clearance_m,
                0.05,
            );
        }
        if ok {
            return Some(house);
        }
    }
    None
}
