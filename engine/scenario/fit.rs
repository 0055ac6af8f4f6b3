//! Geometric fit: the world's size, objects inside their rooms' walls, a start clear of
//! furniture. Footprints follow `python_tools/footprint.py` (oriented boxes, disks), so what
//! the loader accepts is what the world builds; meshes are sized only when loaded there.

use super::bounds;
use super::spec::Scenario;
use super::validate::{Checker, EDGE_TOL_M};
use super::world::{ObjectSpec, RoomSpec, Shape, WorldSpec};

/// The world's bounding box `[width, depth]` in metres, outer walls included; `None` while
/// a room corner is out of bounds (that is reported on the room).
pub(super) fn world_extent_m(world: &WorldSpec) -> Option<[f64; 2]> {
    let corners = world.rooms.iter().flat_map(|r| [r.min, r.max]);
    if world.rooms.is_empty()
        || !corners
            .clone()
            .flatten()
            .all(|v| bounds::COORD_M.contains(v))
    {
        return None;
    }
    let t = if bounds::WALL_THICKNESS_M.contains(world.wall.thickness) {
        world.wall.thickness
    } else {
        0.0
    };
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for p in corners {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    Some([hi[0] - lo[0] + t, hi[1] - lo[1] + t])
}

/// A footprint on the floor: an oriented box (half extents) or a disk.
enum Footprint {
    Rect {
        centre: [f64; 2],
        half: [f64; 2],
        yaw_rad: f64,
    },
    Disk {
        centre: [f64; 2],
        radius: f64,
    },
}

impl Footprint {
    /// The footprint of a box or cylinder whose values are all in bounds; `None` for meshes
    /// and for values already reported.
    fn of(object: &ObjectSpec) -> Option<Self> {
        let centre = object.at;
        if !centre.iter().all(|v| bounds::COORD_M.contains(*v))
            || !bounds::YAW_DEG.contains(object.yaw)
            || object.mesh.is_some()
        {
            return None;
        }
        if object.model.is_some() {
            // A library model fills its `size` box; without one its extent is known only
            // once loaded.
            let size = object.size?;
            return size[..2]
                .iter()
                .all(|v| bounds::OBJECT_EXTENT_M.contains(*v))
                .then(|| Footprint::Rect {
                    centre,
                    half: [size[0] / 2.0, size[1] / 2.0],
                    yaw_rad: object.yaw.to_radians(),
                });
        }
        match (object.shape?, object.size, object.radius) {
            (Shape::Box, Some(size), _)
                if size[..2]
                    .iter()
                    .all(|v| bounds::OBJECT_EXTENT_M.contains(*v)) =>
            {
                Some(Footprint::Rect {
                    centre,
                    half: [size[0] / 2.0, size[1] / 2.0],
                    yaw_rad: object.yaw.to_radians(),
                })
            }
            (Shape::Cylinder, _, Some(radius)) if bounds::CYLINDER_RADIUS_M.contains(radius) => {
                Some(Footprint::Disk { centre, radius })
            }
            _ => None,
        }
    }

    /// Half extents of the axis-aligned box around the footprint.
    fn aabb_half(&self) -> [f64; 2] {
        match *self {
            Footprint::Rect { half, yaw_rad, .. } => {
                let (c, s) = (yaw_rad.cos().abs(), yaw_rad.sin().abs());
                [c * half[0] + s * half[1], s * half[0] + c * half[1]]
            }
            Footprint::Disk { radius, .. } => [radius, radius],
        }
    }

    fn centre(&self) -> [f64; 2] {
        match *self {
            Footprint::Rect { centre, .. } | Footprint::Disk { centre, .. } => centre,
        }
    }

    /// Whether a disk at `p` of radius `r` overlaps the footprint (footprint.py's test).
    fn hits_disk(&self, p: [f64; 2], r: f64) -> bool {
        match *self {
            Footprint::Rect {
                centre,
                half,
                yaw_rad,
            } => {
                let (c, s) = (yaw_rad.cos(), yaw_rad.sin());
                let (dx, dy) = (p[0] - centre[0], p[1] - centre[1]);
                let (lx, ly) = (c * dx + s * dy, -s * dx + c * dy);
                let qx = lx - lx.clamp(-half[0], half[0]);
                let qy = ly - ly.clamp(-half[1], half[1]);
                qx * qx + qy * qy < r * r
            }
            Footprint::Disk { centre, radius } => {
                let (dx, dy) = (p[0] - centre[0], p[1] - centre[1]);
                dx * dx + dy * dy < (r + radius) * (r + radius)
            }
        }
    }
}

impl Checker {
    /// The rooms' bounding box bounds the maps built of the world.
    pub(super) fn world_extent(&mut self, world: &WorldSpec) {
        if let Some(extent) = world_extent_m(world)
            && extent.iter().any(|e| *e > bounds::WORLD_EXTENT_M)
        {
            self.issue(
                "world.rooms",
                format!(
                    "the rooms span {:.1} x {:.1} m (walls included); a world spans at most {} m per axis",
                    extent[0],
                    extent[1],
                    bounds::WORLD_EXTENT_M
                ),
            );
        }
    }

    /// A box or cylinder lies inside the walls of the room holding its centre.
    pub(super) fn fits_its_room(&mut self, i: usize, object: &ObjectSpec, world: &WorldSpec) {
        let Some(footprint) = Footprint::of(object) else {
            return;
        };
        let centre = footprint.centre();
        let Some(room) = world
            .rooms
            .iter()
            .find(|r| r.storey == object.storey && r.contains(centre))
        else {
            return;
        };
        let half_wall = if bounds::WALL_THICKNESS_M.contains(world.wall.thickness) {
            world.wall.thickness / 2.0
        } else {
            0.0
        };
        let inner = inner_faces(room, half_wall);
        let h = footprint.aabb_half();
        let lo = [centre[0] - h[0], centre[1] - h[1]];
        let hi = [centre[0] + h[0], centre[1] + h[1]];
        let inside =
            (0..2).all(|k| lo[k] >= inner.0[k] - EDGE_TOL_M && hi[k] <= inner.1[k] + EDGE_TOL_M);
        if !inside {
            self.issue(
                format!("world.objects[{i}]"),
                format!(
                    "`{}` covers x {:.3}..{:.3}, y {:.3}..{:.3}, which pokes out of room `{}` (inside its walls: x {:.3}..{:.3}, y {:.3}..{:.3})",
                    object.category,
                    lo[0],
                    hi[0],
                    lo[1],
                    hi[1],
                    room.name,
                    inner.0[0],
                    inner.1[0],
                    inner.0[1],
                    inner.1[1]
                ),
            );
        }
    }

    /// The agent's disk at the start overlaps no box or cylinder (walls are checked when the
    /// world is built, where door openings are known).
    pub(super) fn start_is_clear(&mut self, s: &Scenario) {
        let at = s.agent.start.at;
        let radius = s.config.sim.agent_radius_m;
        let valid_radius = super::bounds::config_bound("config.sim.agent_radius_m")
            .is_some_and(|b| b.range.contains(radius));
        if !valid_radius || !at.iter().all(|v| bounds::COORD_M.contains(*v)) {
            return;
        }
        let storey = s.world.storey_at(s.agent.start.z);
        for (i, object) in s.world.objects.iter().enumerate() {
            if Some(object.storey) != storey {
                continue;
            }
            if let Some(footprint) = Footprint::of(object)
                && footprint.hits_disk(at, radius)
            {
                self.issue(
                    "agent.start.at",
                    format!(
                        "the agent (radius {radius} m) at {at:?} overlaps world.objects[{i}] (`{}`)",
                        object.category
                    ),
                );
            }
        }
    }
}

/// `(lo, hi)` corners of the room's free floor: its rectangle minus half a wall each side.
fn inner_faces(room: &RoomSpec, half_wall: f64) -> ([f64; 2], [f64; 2]) {
    (
        [room.min[0] + half_wall, room.min[1] + half_wall],
        [room.max[0] - half_wall, room.max[1] - half_wall],
    )
}
