//! Procedural multi-room houses: axis-aligned rooms tiling a rectangular footprint (guillotine
//! splits), doors on shared walls forming a spanning tree (plus the odd loop) so every room is
//! reachable, and furniture by room type placed against walls, in corners or free-standing,
//! never blocking a doorway.

use super::catalog::{Body, Item, Place, items_for};
use super::gen_spec::{GenDoor, GenObject, GenRoom, GenWall, GenWorld, r2};
use super::grid::{FloorPlan, Footprint, NavGrid, Opening};
use super::rng::SplitMix64;

pub const WALL_THICKNESS_M: f64 = 0.1;
pub const DOOR_WIDTH_M: f64 = 0.9;
pub(super) const MIN_ROOM_SIDE_M: f64 = 2.6;
/// Minimum shared wall for a door (door plus frame on both sides).
const MIN_SHARED_M: f64 = 1.5;
/// Furniture keeps this clear of door centres so doorways stay passable.
pub(super) const DOOR_KEEPOUT_M: f64 = 1.1;
/// Gap between pieces of furniture.
pub(super) const FURNITURE_GAP_M: f64 = 0.3;

#[derive(Debug, Clone)]
pub struct Room {
    pub name: String,
    pub room_type: String,
    /// [x0, y0, x1, y1]
    pub rect: [f64; 4],
    /// What instructions call it when not its type ("landing" for an upper hallway).
    pub called: Option<&'static str>,
}

impl Room {
    pub fn contains(&self, p: [f64; 2]) -> bool {
        p[0] > self.rect[0] && p[0] < self.rect[2] && p[1] > self.rect[1] && p[1] < self.rect[3]
    }
    pub(super) fn area(&self) -> f64 {
        (self.rect[2] - self.rect[0]) * (self.rect[3] - self.rect[1])
    }
    pub(super) fn aspect(&self) -> f64 {
        let (w, h) = (self.rect[2] - self.rect[0], self.rect[3] - self.rect[1]);
        w.max(h) / w.min(h)
    }
    /// Words for instructions: "living room".
    pub fn words(&self) -> String {
        match self.called {
            Some(words) => words.to_string(),
            None => self.room_type.replace('_', " "),
        }
    }
}

#[derive(Debug, Clone)]
pub struct Door {
    pub rooms: [usize; 2],
    pub at: [f64; 2],
    pub opening: Opening,
}

#[derive(Debug, Clone)]
pub struct Furniture {
    pub category: String,
    pub body: Body,
    pub at: [f64; 2],
    pub yaw_deg: f64,
    pub color: [f64; 3],
    pub room: usize,
}

impl Furniture {
    pub fn footprint(&self) -> Footprint {
        match self.body {
            Body::Box { along, depth, .. } => Footprint::Rect {
                cx: self.at[0],
                cy: self.at[1],
                hx: along / 2.0,
                hy: depth / 2.0,
                yaw_rad: self.yaw_deg.to_radians(),
            },
            Body::Cylinder { radius, .. } => Footprint::Circle {
                cx: self.at[0],
                cy: self.at[1],
                r: radius,
            },
            Body::Mesh { scale, sx, sy, .. } => Footprint::Rect {
                cx: self.at[0],
                cy: self.at[1],
                hx: sx * scale / 2.0,
                hy: sy * scale / 2.0,
                yaw_rad: self.yaw_deg.to_radians(),
            },
        }
    }

    /// The scenario object; `furnished`: a mesh (pybullet_data's table) becomes a box of its
    /// footprint, which the library then draws as a model of its category.
    pub(super) fn to_spec(&self, furnished: bool) -> GenObject {
        let color = Some(self.color.map(r2));
        let base = GenObject {
            category: self.category.clone(),
            shape: None,
            size: None,
            radius: None,
            height: None,
            mesh: None,
            at: self.at.map(r2),
            yaw: self.yaw_deg,
            scale: None,
            color,
            storey: 0,
        };
        match self.body {
            Body::Box {
                along,
                depth,
                height,
            } => GenObject {
                shape: Some("box".into()),
                size: Some([along, depth, height].map(r2)),
                ..base
            },
            Body::Cylinder { radius, height } => GenObject {
                shape: Some("cylinder".into()),
                radius: Some(r2(radius)),
                height: Some(r2(height)),
                ..base
            },
            Body::Mesh { scale, sx, sy, .. } if furnished => GenObject {
                shape: Some("box".into()),
                size: Some([sx * scale, sy * scale, URDF_TABLE_HEIGHT_M * scale].map(r2)),
                ..base
            },
            Body::Mesh { path, scale, .. } => GenObject {
                mesh: Some(path.into()),
                scale: Some(r2(scale)),
                ..base
            },
        }
    }
}

/// Height of pybullet_data's table.urdf top at scale 1 (its AABB reaches z = 0.626 m).
const URDF_TABLE_HEIGHT_M: f64 = 0.63;

#[derive(Debug, Clone)]
pub struct House {
    pub rooms: Vec<Room>,
    pub doors: Vec<Door>,
    pub objects: Vec<Furniture>,
}

impl House {
    pub fn floor_plan(&self) -> FloorPlan {
        FloorPlan {
            rooms: self.rooms.iter().map(|r| r.rect).collect(),
            openings: self.doors.iter().map(|d| d.opening.clone()).collect(),
            wall_thickness_m: WALL_THICKNESS_M,
            obstacles: self.objects.iter().map(Furniture::footprint).collect(),
        }
    }

    pub fn room_at(&self, p: [f64; 2]) -> Option<usize> {
        self.rooms.iter().position(|r| r.contains(p))
    }

    /// The `world:` section; `furnished`: with library furniture (see [`Furniture::to_spec`]).
    pub fn to_world(&self, furnished: bool) -> GenWorld {
        GenWorld {
            wall: GenWall {
                height: 2.5,
                thickness: WALL_THICKNESS_M,
                color: [0.85, 0.85, 0.8],
            },
            storeys: Vec::new(),
            stairs: Vec::new(),
            rooms: self
                .rooms
                .iter()
                .map(|r| GenRoom {
                    name: r.name.clone(),
                    room_type: r.room_type.clone(),
                    min: [r2(r.rect[0]), r2(r.rect[1])],
                    max: [r2(r.rect[2]), r2(r.rect[3])],
                    storey: 0,
                })
                .collect(),
            doors: self
                .doors
                .iter()
                .map(|d| GenDoor {
                    between: [
                        self.rooms[d.rooms[0]].name.clone(),
                        self.rooms[d.rooms[1]].name.clone(),
                    ],
                    at: d.at.map(r2),
                    width: DOOR_WIDTH_M,
                })
                .collect(),
            objects: self.objects.iter().map(|o| o.to_spec(furnished)).collect(),
            furniture: furnished.then_some("library"),
        }
    }
}

/// 0.1 m snapping keeps room corners and doors on short decimals.
pub(super) fn snap(v: f64) -> f64 {
    (v * 10.0).round() / 10.0
}

/// Split the footprint into `k` rooms; None if a split would make a room too small.
fn tile(rng: &mut SplitMix64, k: usize) -> Option<Vec<[f64; 4]>> {
    let area = k as f64 * rng.range(11.0, 17.0);
    let aspect = rng.range(1.0, 1.6);
    let w = snap((area * aspect).sqrt()).max(MIN_ROOM_SIDE_M);
    let h = snap(area / w).max(MIN_ROOM_SIDE_M);
    let mut rects = vec![[0.0, 0.0, w, h]];
    while rects.len() < k {
        let (idx, _) = rects
            .iter()
            .enumerate()
            .filter(|(_, r)| (r[2] - r[0]).max(r[3] - r[1]) >= 2.0 * MIN_ROOM_SIDE_M)
            .max_by(|a, b| area_of(a.1).total_cmp(&area_of(b.1)))?;
        let r = rects.swap_remove(idx);
        let vertical = (r[2] - r[0]) >= (r[3] - r[1]);
        let (lo, hi) = if vertical { (r[0], r[2]) } else { (r[1], r[3]) };
        let cut = snap(lo + (hi - lo) * rng.range(0.35, 0.65))
            .clamp(lo + MIN_ROOM_SIDE_M, hi - MIN_ROOM_SIDE_M);
        if vertical {
            rects.push([r[0], r[1], cut, r[3]]);
            rects.push([cut, r[1], r[2], r[3]]);
        } else {
            rects.push([r[0], r[1], r[2], cut]);
            rects.push([r[0], cut, r[2], r[3]]);
        }
    }
    // A canonical order (bottom-left first) so names do not depend on split order.
    rects.sort_by(|a, b| a[1].total_cmp(&b[1]).then(a[0].total_cmp(&b[0])));
    Some(rects)
}

fn area_of(r: &[f64; 4]) -> f64 {
    (r[2] - r[0]) * (r[3] - r[1])
}

fn assign_types(rng: &mut SplitMix64, rects: &[[f64; 4]]) -> Vec<Room> {
    let k = rects.len();
    let mut rooms: Vec<Room> = rects
        .iter()
        .map(|r| Room {
            name: String::new(),
            room_type: String::new(),
            rect: *r,
            called: None,
        })
        .collect();
    let mut order: Vec<usize> = (0..k).collect();
    order.sort_by(|&a, &b| rooms[b].area().total_cmp(&rooms[a].area()).then(a.cmp(&b)));
    let mut types: Vec<&str> = Vec::new();
    let mut pool = vec!["kitchen", "bedroom"];
    rng.shuffle(&mut pool);
    match k {
        2 => types.extend(["living_room", pool[0]]),
        3 => types.extend(["living_room", pool[0], pool[1]]),
        4 => types.extend(["living_room", pool[0], pool[1], "bathroom"]),
        _ => {
            let extra = if rng.chance(0.5) { "office" } else { "bedroom" };
            types.extend(["living_room", pool[0], pool[1], extra, "bathroom"]);
        }
    }
    // Largest room is the living room, smallest the bathroom; a long thin room (if any, and
    // the house has five rooms) becomes the hallway instead of the optional extra room.
    for (slot, &room) in order.iter().enumerate() {
        rooms[room].room_type = types.get(slot).copied().unwrap_or("bedroom").to_string();
    }
    if k >= 5
        && let Some(&thin) = order[1..k - 1]
            .iter()
            .max_by(|&&a, &&b| rooms[a].aspect().total_cmp(&rooms[b].aspect()))
        && rooms[thin].aspect() >= 1.8
    {
        rooms[thin].room_type = "hallway".into();
    }
    let mut seen: Vec<(String, usize)> = Vec::new();
    for room in &mut rooms {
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
    rooms
}

/// The segment two rooms share: (vertical, constant, lo, hi).
fn shared_edge(a: &[f64; 4], b: &[f64; 4]) -> Option<(bool, f64, f64, f64)> {
    let eq = |u: f64, v: f64| (u - v).abs() < 1e-6;
    if eq(a[2], b[0]) || eq(a[0], b[2]) {
        let c = if eq(a[2], b[0]) { a[2] } else { a[0] };
        let (lo, hi) = (a[1].max(b[1]), a[3].min(b[3]));
        return (hi - lo >= MIN_SHARED_M).then_some((true, c, lo, hi));
    }
    if eq(a[3], b[1]) || eq(a[1], b[3]) {
        let c = if eq(a[3], b[1]) { a[3] } else { a[1] };
        let (lo, hi) = (a[0].max(b[0]), a[2].min(b[2]));
        return (hi - lo >= MIN_SHARED_M).then_some((false, c, lo, hi));
    }
    None
}

pub(super) fn place_doors(rng: &mut SplitMix64, rooms: &[Room]) -> Option<Vec<Door>> {
    let mut edges = Vec::new();
    for a in 0..rooms.len() {
        for b in a + 1..rooms.len() {
            if let Some(e) = shared_edge(&rooms[a].rect, &rooms[b].rect) {
                edges.push((a, b, e));
            }
        }
    }
    rng.shuffle(&mut edges);
    // Kruskal over shuffled edges: a random spanning tree, then extra doors make loops.
    let mut comp: Vec<usize> = (0..rooms.len()).collect();
    fn find(c: &mut [usize], x: usize) -> usize {
        let mut r = x;
        while c[r] != r {
            r = c[r];
        }
        c[x] = r;
        r
    }
    let mut doors = Vec::new();
    for (a, b, (vertical, c, lo, hi)) in edges {
        let (ra, rb) = (find(&mut comp, a), find(&mut comp, b));
        let tree = ra != rb;
        if !tree && !rng.chance(0.25) {
            continue;
        }
        comp[ra] = rb;
        let margin = ((hi - lo - DOOR_WIDTH_M) / 2.0 - 0.1).clamp(0.0, 0.6);
        let (dlo, dhi) = (
            lo + DOOR_WIDTH_M / 2.0 + margin,
            hi - DOOR_WIDTH_M / 2.0 - margin,
        );
        let along = if dhi > dlo {
            (rng.range(dlo, dhi) * 20.0).round() / 20.0
        } else {
            (lo + hi) / 2.0
        };
        let along = along.clamp(lo + DOOR_WIDTH_M / 2.0, hi - DOOR_WIDTH_M / 2.0);
        let at = if vertical { [c, along] } else { [along, c] };
        let opening = Opening {
            vertical,
            constant: c,
            lo: along - DOOR_WIDTH_M / 2.0,
            hi: along + DOOR_WIDTH_M / 2.0,
        };
        doors.push(Door {
            rooms: [a, b],
            at,
            opening,
        });
    }
    let root = find(&mut comp, 0);
    (0..rooms.len())
        .all(|r| find(&mut comp, r) == root)
        .then_some(doors)
}

pub(super) fn jitter(rng: &mut SplitMix64, c: [f64; 3]) -> [f64; 3] {
    c.map(|v| r2((v + rng.range(-0.05, 0.05)).clamp(0.0, 1.0)))
}

/// Candidate pose for `item` in `room`: centre and yaw (degrees).
pub(super) fn propose(rng: &mut SplitMix64, item: &Item, room: &Room) -> ([f64; 2], f64) {
    let t = WALL_THICKNESS_M / 2.0 + 0.03;
    let [x0, y0, x1, y1] = room.rect;
    let (along, depth) = match item.body {
        Body::Box { along, depth, .. } => (along, depth),
        Body::Cylinder { radius, .. } => (2.0 * radius, 2.0 * radius),
        Body::Mesh { scale, sx, sy, .. } => (sx * scale, sy * scale),
    };
    match item.place {
        Place::Wall => {
            let side = rng.index(4);
            let (ha, hd) = (along / 2.0, depth / 2.0);
            match side {
                0 => ([rng.range(x0 + t + ha, x1 - t - ha), y0 + t + hd], 0.0),
                1 => ([rng.range(x0 + t + ha, x1 - t - ha), y1 - t - hd], 180.0),
                2 => ([x0 + t + hd, rng.range(y0 + t + ha, y1 - t - ha)], 90.0),
                _ => ([x1 - t - hd, rng.range(y0 + t + ha, y1 - t - ha)], -90.0),
            }
        }
        Place::Corner => {
            let r = along.max(depth) / 2.0 + t;
            let cx = if rng.chance(0.5) { x0 + r } else { x1 - r };
            let cy = if rng.chance(0.5) { y0 + r } else { y1 - r };
            ([cx, cy], 0.0)
        }
        Place::Free => {
            let m = along.max(depth) / 2.0 + 0.6;
            let yaw = if rng.chance(0.5) { 0.0 } else { 90.0 };
            (
                [
                    rng.range(x0 + m, (x1 - m).max(x0 + m)),
                    rng.range(y0 + m, (y1 - m).max(y0 + m)),
                ],
                yaw,
            )
        }
    }
}

pub(super) fn fits(house: &House, cand: &Furniture) -> bool {
    let room = &house.rooms[cand.room];
    let fp = cand.footprint();
    // Inside the room: every corner of the inflated footprint's bounding box.
    let probe = |p: [f64; 2]| fp.distance(p) < 1e-9;
    let c = fp.centre();
    let [x0, y0, x1, y1] = room.rect;
    let inset = WALL_THICKNESS_M / 2.0;
    for edge in [
        [x0 + inset, c[1]],
        [x1 - inset, c[1]],
        [c[0], y0 + inset],
        [c[0], y1 - inset],
    ] {
        if probe(edge) {
            return false;
        }
    }
    if !room.contains(c) {
        return false;
    }
    if house
        .doors
        .iter()
        .any(|d| fp.distance(d.at) < DOOR_KEEPOUT_M)
    {
        return false;
    }
    house.objects.iter().all(|o| {
        let other = o.footprint();
        // Conservative: sample the candidate's boundary against the other footprint.
        let oc = other.centre();
        fp.distance(oc) > 0.0
            && other.distance(c) > 0.0
            && footprints_apart(&fp, &other, FURNITURE_GAP_M)
    })
}

/// Whether two footprints are at least `gap` apart (sampled on a 5 cm lattice over the
/// smaller one's bounding square; exact enough for furniture spacing).
pub(super) fn footprints_apart(a: &Footprint, b: &Footprint, gap: f64) -> bool {
    let reach = |f: &Footprint| match *f {
        Footprint::Rect { hx, hy, .. } => hx.hypot(hy),
        Footprint::Circle { r, .. } => r,
    };
    let (ca, cb) = (a.centre(), b.centre());
    if (ca[0] - cb[0]).hypot(ca[1] - cb[1]) > reach(a) + reach(b) + gap {
        return true;
    }
    let ra = reach(a);
    let n = ((2.0 * ra) / 0.05).ceil() as i64;
    for j in 0..=n {
        for i in 0..=n {
            let p = [ca[0] - ra + i as f64 * 0.05, ca[1] - ra + j as f64 * 0.05];
            if a.distance(p) < 1e-9 && b.distance(p) < gap {
                return false;
            }
        }
    }
    true
}

/// Every room interior reachable from every other at the given clearance.
pub fn all_rooms_connected(house: &House, clearance_m: f64, cell_m: f64) -> bool {
    let grid = NavGrid::build(&house.floor_plan(), clearance_m, cell_m);
    let mut per_room: Vec<Option<usize>> = vec![None; house.rooms.len()];
    for idx in 0..grid.len() {
        if grid.is_free(idx)
            && let Some(r) = house.room_at(grid.centre_of(idx))
            && per_room[r].is_none()
        {
            per_room[r] = Some(idx);
        }
    }
    let Some(Some(first)) = per_room.first().copied() else {
        return false;
    };
    let field = grid.distance_field(&[first]);
    per_room
        .iter()
        .all(|c| c.is_some_and(|c| field[c].is_finite()))
}

fn furnish(rng: &mut SplitMix64, house: &mut House, clearance_m: f64) {
    // A coarse check keeps placement fast; the final 5 cm check happens in generate.
    furnish_with(
        rng,
        house,
        |_| true,
        |h| all_rooms_connected(h, clearance_m, 0.1),
    );
}

/// Furniture by room type: each item by its chance, up to 25 proposals, the first that
/// fits its room, passes `allowed` and leaves the house `connected` stays.
pub(super) fn furnish_with(
    rng: &mut SplitMix64,
    house: &mut House,
    allowed: impl Fn(&Furniture) -> bool,
    connected: impl Fn(&House) -> bool,
) {
    for room_idx in 0..house.rooms.len() {
        let room_type = house.rooms[room_idx].room_type.clone();
        for item in items_for(&room_type) {
            if !rng.chance(item.p) {
                continue;
            }
            for _attempt in 0..25 {
                let (at, yaw_deg) = propose(rng, item, &house.rooms[room_idx]);
                let cand = Furniture {
                    category: item.category.to_string(),
                    body: item.body,
                    at: [(at[0] * 20.0).round() / 20.0, (at[1] * 20.0).round() / 20.0],
                    yaw_deg,
                    color: item.color,
                    room: room_idx,
                };
                if !fits(house, &cand) || !allowed(&cand) {
                    continue;
                }
                let color = jitter(rng, cand.color);
                house.objects.push(Furniture { color, ..cand });
                if connected(house) {
                    break;
                }
                house.objects.pop();
            }
        }
    }
}

/// One house; retries its own layout until it tiles, connects and furnishes.
pub fn generate_house(rng: &mut SplitMix64, clearance_m: f64) -> Option<House> {
    for _ in 0..50 {
        let k = 2 + rng.index(4);
        let Some(rects) = tile(rng, k) else { continue };
        let rooms = assign_types(rng, &rects);
        let Some(doors) = place_doors(rng, &rooms) else {
            continue;
        };
        let mut house = House {
            rooms,
            doors,
            objects: Vec::new(),
        };
        furnish(rng, &mut house, clearance_m);
        if all_rooms_connected(&house, clearance_m, 0.05) {
            return Some(house);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn houses_tile_connect_and_furnish() {
        for seed in 0..6 {
            let mut rng = SplitMix64::new(seed);
            let house = generate_house(&mut rng, 0.15).expect("a house");
            assert!((2..=5).contains(&house.rooms.len()));
            assert!(house.doors.len() + 1 >= house.rooms.len());
            assert!(house.rooms.iter().any(|r| r.room_type == "living_room"));
            assert!(!house.objects.is_empty());
            for o in &house.objects {
                assert!(
                    house.rooms[o.room].contains(o.at),
                    "{} outside its room",
                    o.category
                );
            }
            assert!(all_rooms_connected(&house, 0.15, 0.05));
        }
    }
}
