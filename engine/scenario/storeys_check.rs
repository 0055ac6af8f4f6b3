//! Checks of a house with storeys and stairs: floor heights in order, every storey index
//! names a storey, every staircase leads from a room of its storey to a room of the next.

use super::bounds::Range;
use super::validate::Checker;
use super::world::{StairShape, WorldSpec};
use super::{RoomSpec, StairBlock};

/// Metres of slab between a storey's walls and the floor above: the least gap over the wall
/// height between two storeys' floors.
pub const SLAB_MIN_M: f64 = 0.05;
const STAIR_WIDTH_M: Range = Range::closed(0.5, 3.0);
const STAIR_TREAD_M: Range = Range::closed(0.15, 1.0);
const STAIR_STEPS: Range = Range::closed(2.0, 64.0);
const STOREYS_MAX: usize = 8;

impl Checker {
    pub(super) fn storeys(&mut self, world: &WorldSpec) {
        if !self.at_most("world.storeys", world.storeys.len(), STOREYS_MAX) {
            return;
        }
        if world.mesh.is_some() && !(world.storeys.is_empty() && world.stairs.is_empty()) {
            self.issue(
                "world.storeys",
                "a mesh world's floors come from its mesh; storeys and stairs are for built houses",
            );
            return;
        }
        for (i, s) in world.storeys.iter().enumerate() {
            let path = format!("world.storeys[{i}].z");
            if i == 0 && s.z != 0.0 {
                self.issue(
                    &path,
                    format!("the lowest storey's floor is z = 0, got {}", s.z),
                );
            }
            if let Some(below) = i.checked_sub(1).map(|k| world.storeys[k].z) {
                let least = below + world.wall.height + SLAB_MIN_M;
                if s.z.is_nan() || s.z < least - 1e-9 {
                    self.issue(
                        &path,
                        format!(
                            "{} is less than the storey below ({below}) plus the wall height ({}) and a {SLAB_MIN_M} m slab",
                            s.z, world.wall.height
                        ),
                    );
                }
            }
        }
        let count = world.storeys.len().max(1);
        let mut index = |path: String, storey: usize| {
            if storey >= count {
                self.issue(
                    path,
                    format!("storey {storey} does not exist (world.storeys has {count})"),
                );
            }
        };
        for (i, r) in world.rooms.iter().enumerate() {
            index(format!("world.rooms[{i}].storey"), r.storey);
        }
        for (i, o) in world.objects.iter().enumerate() {
            index(format!("world.objects[{i}].storey"), o.storey);
        }
        for i in 0..world.stairs.len() {
            self.stair(world, i);
        }
    }

    fn stair(&mut self, world: &WorldSpec, i: usize) {
        let s = &world.stairs[i];
        let path = format!("world.stairs[{i}]");
        let (Some(z0), Some(z1)) = (world.storey_z(s.storey), world.storey_z(s.storey + 1)) else {
            self.issue(
                format!("{path}.storey"),
                format!(
                    "a staircase climbs from storey {} to storey {}, which world.storeys lacks",
                    s.storey,
                    s.storey + 1
                ),
            );
            return;
        };
        let ok = self.within(&format!("{path}.width"), s.width, STAIR_WIDTH_M, "m")
            & self.within(&format!("{path}.tread"), s.tread, STAIR_TREAD_M, "m")
            & self.within_count(&format!("{path}.steps"), u64::from(s.steps), STAIR_STEPS)
            & self.point(&format!("{path}.at"), s.at);
        if (s.yaw / 90.0 - (s.yaw / 90.0).round()).abs() > 1e-9 {
            self.issue(
                format!("{path}.yaw"),
                format!(
                    "stairs climb along an axis (0, 90, 180 or 270), got {}",
                    s.yaw
                ),
            );
        }
        if s.shape == StairShape::Straight {
            for (key, given) in [
                ("turn", s.turn.is_some()),
                ("landing_after", s.landing_after.is_some()),
            ] {
                if given {
                    self.issue(format!("{path}.{key}"), "applies to shape l");
                }
            }
        } else if let Some(n) = s.landing_after
            && (n == 0 || n >= s.steps)
        {
            self.issue(
                format!("{path}.landing_after"),
                format!("must leave risers on both flights: 1..{}, got {n}", s.steps),
            );
        }
        if !ok {
            return;
        }
        let lower: Vec<&RoomSpec> = world
            .rooms
            .iter()
            .filter(|r| r.storey == s.storey)
            .collect();
        let upper: Vec<&RoomSpec> = world
            .rooms
            .iter()
            .filter(|r| r.storey == s.storey + 1)
            .collect();
        let blocks: Vec<StairBlock> = s.blocks(z1 - z0);
        for b in &blocks {
            let c = [(b.min[0] + b.max[0]) / 2.0, (b.min[1] + b.max[1]) / 2.0];
            if !lower.iter().any(|r| r.contains(c)) {
                self.issue(
                    &path,
                    format!(
                        "a step centred at {c:?} is not inside a room of storey {}",
                        s.storey
                    ),
                );
                return;
            }
        }
        let top = s.top();
        let d = s.last_direction();
        let beyond = [top[0] + d[0] * 0.05, top[1] + d[1] * 0.05];
        if !upper.iter().any(|r| r.contains(beyond)) {
            self.issue(
                &path,
                format!(
                    "the stairs arrive at {top:?}, which is not inside a room of storey {}",
                    s.storey + 1
                ),
            );
        }
    }

    /// The rooms of the storey whose floor is at `z` (every room of a mesh world: none).
    pub(super) fn rooms_at_height(
        &mut self,
        path: &str,
        world: &WorldSpec,
        z: f64,
    ) -> Vec<RoomSpec> {
        if world.mesh.is_some() {
            return Vec::new();
        }
        match world.storey_at(z) {
            Some(k) => world
                .rooms
                .iter()
                .filter(|r| r.storey == k)
                .cloned()
                .collect(),
            None => {
                let heights: Vec<f64> = if world.storeys.is_empty() {
                    vec![0.0]
                } else {
                    world.storeys.iter().map(|s| s.z).collect()
                };
                self.issue(
                    path,
                    format!("no storey has its floor at z = {z} (storeys at {heights:?})"),
                );
                Vec::new()
            }
        }
    }
}
