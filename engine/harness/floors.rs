//! One agent map (and coverage map) per floor. The obstacle band of a map is relative to its
//! floor, so a map built downstairs cannot describe the floor above: after a forward move
//! the harness decides whether the body has reached another floor and swaps maps.
//!
//! A floor is known once the body walked flat ground there: `SETTLE_MOVES` forward moves in
//! a row that kept its height (fewer fit on a stair's tread sideways, or across a landing).
//! On the way up or down a staircase, once the body is `SWITCH_M` or more from the
//! active floor, a provisional map of the stairs at the body's height takes over (the map
//! of the floor left behind would put everything ahead above its obstacle band); the first
//! flat move then lands on a known floor within `SAME_FLOOR_M` or founds a new one, and the
//! provisional map is dropped.

use crate::geometry::AgentMap;

/// Distance from the active floor at which the body is on another one, metres.
pub const SWITCH_M: f64 = 1.8;
/// On a provisional map of the stairs, the body this far from its height gets a new one:
/// the old map's obstacle band, fixed to the height it began at, would take the ceiling
/// over the flight's foot for a wall, metres.
pub const STAIRS_SWITCH_M: f64 = 0.6;
/// A known floor this close to the body's height is the floor it stands on, metres.
pub const SAME_FLOOR_M: f64 = 0.5;
/// Heights closer than this are the same (the world reports the support's top exactly).
pub(super) const FLAT_M: f64 = 1e-6;
/// Flat forward moves in a row that make the ground a floor (1.25 m of 0.25 m moves). Three
/// (0.75 m) fit across an L stair's landing, a square of the stair's width walked corner to
/// corner, and founded the landing of an 18-step stair as a floor at 2.02 m; a path that
/// wanders on a landing can still take five (docs/storeys.md).
pub const SETTLE_MOVES: u32 = 5;
/// A frontier whose surfaces reach this far above or below its map's floor is up or down
/// a staircase (two risers; a rug or a threshold is far less), metres.
pub const STAIRS_RISE_M: f64 = 0.3;

/// "up" or "down" for a frontier on a staircase (see [`STAIRS_RISE_M`]), from its rise.
pub fn stairs_direction(rise_m: Option<f64>) -> Option<&'static str> {
    match rise_m {
        Some(r) if r >= STAIRS_RISE_M => Some("up"),
        Some(r) if r <= -STAIRS_RISE_M => Some("down"),
        _ => None,
    }
}

/// A floor as the switching rule sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FloorInfo {
    pub z_m: f64,
    /// Walked flat there (else a provisional map of the stairs).
    pub known: bool,
}

/// What to do with the maps after a forward move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FloorMove {
    Stay,
    /// The provisional map's height is a floor after all.
    Confirm,
    /// Back to the parked floor with this index.
    Return(usize),
    /// A new map at the body's height, known (flat ground) or provisional (stairs).
    Found {
        known: bool,
    },
}

/// The switching rule of the module comment. `flat`: the body has settled on flat ground
/// (`SETTLE_MOVES` flat moves in a row).
pub fn floor_move(active: FloorInfo, parked: &[FloorInfo], body_z_m: f64, flat: bool) -> FloorMove {
    let dz = (body_z_m - active.z_m).abs();
    let known_near = || {
        parked
            .iter()
            .enumerate()
            .filter(|(_, f)| f.known && (f.z_m - body_z_m).abs() <= SAME_FLOOR_M)
            .min_by(|a, b| {
                let (da, db) = ((a.1.z_m - body_z_m).abs(), (b.1.z_m - body_z_m).abs());
                da.total_cmp(&db)
            })
            .map(|(i, _)| i)
    };
    if flat {
        if active.known && dz < SWITCH_M {
            return FloorMove::Stay;
        }
        if !active.known && dz < FLAT_M {
            return known_near().map_or(FloorMove::Confirm, FloorMove::Return);
        }
        return known_near().map_or(FloorMove::Found { known: true }, FloorMove::Return);
    }
    let switch = if active.known {
        SWITCH_M
    } else {
        STAIRS_SWITCH_M
    };
    if dz >= switch {
        return known_near().map_or(FloorMove::Found { known: false }, FloorMove::Return);
    }
    FloorMove::Stay
}

/// A floor's maps while the agent is elsewhere.
#[derive(Debug, Clone)]
pub(super) struct Parked {
    pub(super) info: FloorInfo,
    pub(super) number: usize,
    pub(super) map: AgentMap,
    pub(super) coverage: AgentMap,
    /// Frontier cells its map had when the agent left (the map does not change while
    /// parked), counted once there.
    pub(super) frontier_cells: usize,
}

/// A floor the agent is not on, as the planner sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParkedFloor {
    pub z_m: f64,
    pub frontier_cells: usize,
}

/// The floors other than the active one, and how the active one is labelled.
#[derive(Debug, Clone)]
pub struct Floors {
    pub(super) parked: Vec<Parked>,
    pub(super) active: FloorInfo,
    /// Known floors are numbered in the order they were found (the start's is 0).
    pub(super) active_number: Option<usize>,
    /// The number of the known floor the agent was on last (on the stairs: the one it left).
    pub(super) last_number: usize,
    pub(super) found: usize,
    /// The start's floor height, metres.
    pub(super) start_z_m: f64,
    /// Map swaps so far (`floor_changed` events).
    pub(super) changes: u32,
    /// Flat forward moves in a row, and the height they kept.
    pub(super) flat_run: u32,
    pub(super) flat_z_m: f64,
}

impl Floors {
    pub(super) fn new(start_z_m: f64) -> Self {
        Self {
            parked: Vec::new(),
            active: FloorInfo {
                z_m: start_z_m,
                known: true,
            },
            active_number: Some(0),
            last_number: 0,
            found: 1,
            start_z_m,
            changes: 0,
            flat_run: 0,
            flat_z_m: start_z_m,
        }
    }

    /// Count a forward move; true once the ground has been flat for `SETTLE_MOVES` of them.
    pub(super) fn settled_after(&mut self, flat: bool, z_m: f64) -> bool {
        if !flat {
            self.flat_run = 0;
        } else if self.flat_run > 0 && (z_m - self.flat_z_m).abs() < FLAT_M {
            self.flat_run += 1;
        } else {
            self.flat_run = 1;
            self.flat_z_m = z_m;
        }
        self.flat_run >= SETTLE_MOVES
    }

    /// The active map is a provisional one of the stairs, not of a floor.
    pub fn on_stairs(&self) -> bool {
        !self.active.known
    }

    /// Height of the active map's floor (a provisional map's: the body's when it began).
    pub fn z_m(&self) -> f64 {
        self.active.z_m
    }

    pub fn start_z_m(&self) -> f64 {
        self.start_z_m
    }

    pub fn changes(&self) -> u32 {
        self.changes
    }

    /// The number of the floor memory files what the agent sees under: the active floor's,
    /// or on the stairs the one it left.
    pub fn number(&self) -> usize {
        self.active_number.unwrap_or(self.last_number)
    }

    /// The floor with this number is not the one the agent stands on (on the stairs, every
    /// floor is elsewhere).
    pub fn elsewhere(&self, number: usize) -> bool {
        self.active_number != Some(number)
    }

    /// Height of the known floor with this number, if it has been walked.
    pub fn z_of(&self, number: usize) -> Option<f64> {
        if self.active_number == Some(number) {
            return Some(self.active.z_m);
        }
        self.parked
            .iter()
            .find(|p| p.info.known && p.number == number)
            .map(|p| p.info.z_m)
    }

    /// Heights of the floors walked so far (known ones), lowest first.
    pub fn known_z_m(&self) -> Vec<f64> {
        let mut z: Vec<f64> = self
            .parked
            .iter()
            .map(|p| p.info)
            .chain(std::iter::once(self.active))
            .filter(|f| f.known)
            .map(|f| f.z_m)
            .collect();
        z.sort_by(f64::total_cmp);
        z
    }

    /// The known floors the agent is not on, with the frontier cells each has left.
    pub fn parked(&self) -> Vec<ParkedFloor> {
        self.parked
            .iter()
            .filter(|p| p.info.known)
            .map(|p| ParkedFloor {
                z_m: p.info.z_m,
                frontier_cells: p.frontier_cells,
            })
            .collect()
    }

    /// The maps of the known floors the agent is not on: (number, height, map).
    pub fn parked_maps(&self) -> impl Iterator<Item = (usize, f64, &AgentMap)> {
        self.parked
            .iter()
            .filter(|p| p.info.known)
            .map(|p| (p.number, p.info.z_m, &p.map))
    }

    /// The active floor's number, unless the active map is a provisional one of the stairs.
    pub fn active_number(&self) -> Option<usize> {
        self.active_number
    }

    /// More than one floor has been visited (the text the planner sees names the floor).
    pub fn several(&self) -> bool {
        self.found > 1 || !self.active.known
    }

    /// "floor 1 (z 2.80 m)", or "stairs (z 1.93 m)" on a provisional map.
    pub fn label(&self) -> String {
        label(self.active_number, self.active.z_m)
    }
}

fn label(number: Option<usize>, z_m: f64) -> String {
    match number {
        Some(n) => format!("floor {n} (z {z_m:.2} m)"),
        None => format!("stairs (z {z_m:.2} m)"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GROUND: FloorInfo = FloorInfo {
        z_m: 0.0,
        known: true,
    };

    #[test]
    fn flat_ground_near_the_floor_and_the_lower_stairs_keep_the_map() {
        assert_eq!(floor_move(GROUND, &[], 0.0, true), FloorMove::Stay);
        assert_eq!(floor_move(GROUND, &[], 1.75, false), FloorMove::Stay);
        // A mezzanine 1 m up is still within the band of the floor's map.
        assert_eq!(floor_move(GROUND, &[], 1.0, true), FloorMove::Stay);
    }

    #[test]
    fn high_on_the_stairs_a_provisional_map_takes_over_and_the_landing_founds_a_floor() {
        assert_eq!(
            floor_move(GROUND, &[], 1.925, false),
            FloorMove::Found { known: false }
        );
        let stairs = FloorInfo {
            z_m: 1.925,
            known: false,
        };
        // Still climbing: the provisional map stays.
        assert_eq!(floor_move(stairs, &[GROUND], 2.1, false), FloorMove::Stay);
        // 0.6 m on, the stairs get a fresh provisional map at the body's height.
        assert_eq!(
            floor_move(stairs, &[GROUND], 2.55, false),
            FloorMove::Found { known: false }
        );
        // Flat at 2.8 m: a new floor; flat at the provisional height: that is the floor.
        assert_eq!(
            floor_move(stairs, &[GROUND], 2.8, true),
            FloorMove::Found { known: true }
        );
        assert_eq!(
            floor_move(stairs, &[GROUND], 1.925, true),
            FloorMove::Confirm
        );
    }

    #[test]
    fn going_back_down_returns_to_the_known_floor() {
        let upper = FloorInfo {
            z_m: 2.8,
            known: true,
        };
        let stairs = FloorInfo {
            z_m: 0.875,
            known: false,
        };
        assert_eq!(
            floor_move(upper, &[GROUND], 0.875, false),
            FloorMove::Found { known: false }
        );
        assert_eq!(
            floor_move(stairs, &[GROUND], 0.0, true),
            FloorMove::Return(0)
        );
        // Down the stairs straight onto a known floor's height.
        assert_eq!(
            floor_move(upper, &[GROUND], 0.3, false),
            FloorMove::Return(0)
        );
        // Up again: the upper floor is known, within 0.5 m of 2.45.
        assert_eq!(
            floor_move(GROUND, &[upper], 2.45, false),
            FloorMove::Return(0)
        );
    }

    #[test]
    fn labels_name_the_floor_and_its_height() {
        assert_eq!(label(Some(1), 2.8), "floor 1 (z 2.80 m)");
        assert_eq!(label(None, 1.925), "stairs (z 1.93 m)");
        assert!(!Floors::new(0.0).several());
    }
}
