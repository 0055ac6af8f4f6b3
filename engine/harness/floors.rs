//! One agent map (and coverage map) per floor. The obstacle band of a map is relative to its
//! floor, so a map built downstairs cannot describe the floor above: after a forward move
//! the harness decides whether the body has reached another floor and swaps maps.
//!
//! A floor is known once the body walked flat ground there (a forward move that kept its
//! height). On the way up or down a staircase, once the body is `SWITCH_M` or more from the
//! active floor, a provisional map of the stairs at the body's height takes over (the map
//! of the floor left behind would put everything ahead above its obstacle band); the first
//! flat move then lands on a known floor within `SAME_FLOOR_M` or founds a new one, and the
//! provisional map is dropped.

use crate::geometry::AgentMap;

/// Distance from the active floor at which the body is on another one, metres.
pub const SWITCH_M: f64 = 1.8;
/// A known floor this close to the body's height is the floor it stands on, metres.
pub const SAME_FLOOR_M: f64 = 0.5;
/// Heights closer than this are the same (the world reports the support's top exactly).
pub(super) const FLAT_M: f64 = 1e-6;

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

/// The switching rule of the module comment. `flat`: the move went somewhere and kept the
/// body's height.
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
    if dz >= SWITCH_M {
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
}

/// The floors other than the active one, and how the active one is labelled.
#[derive(Debug, Clone)]
pub struct Floors {
    pub(super) parked: Vec<Parked>,
    pub(super) active: FloorInfo,
    /// Known floors are numbered in the order they were found (the start's is 0).
    pub(super) active_number: Option<usize>,
    pub(super) found: usize,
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
            found: 1,
        }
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
