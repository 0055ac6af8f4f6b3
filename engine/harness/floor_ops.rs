//! The harness's floor switching (state and rule in floors.rs): after a world action the
//! maps learn the body's height, and a forward move may swap the active map for another
//! floor's.

use super::core::{Harness, MIN_FRONTIER_CELLS};
use super::floors::{FLAT_M, FloorInfo, FloorMove, Floors, Parked, floor_move};
use crate::geometry::{AgentMap, GeometryError, frontiers};
use crate::record::EventNote;

impl Harness {
    pub fn floors(&self) -> &Floors {
        &self.floors
    }

    /// After a world action: the maps learn the body's height, and after a forward move the
    /// active map may change (see the module comment). A change is noted as `floor_changed`.
    pub(super) fn track_floor(
        &mut self,
        before: (crate::state::Pose2, f64),
        forward: bool,
        collided: bool,
    ) -> Result<(), GeometryError> {
        let (pose, z) = (self.body.pose(), self.body.z_m());
        self.map.set_body_z(z);
        self.coverage.set_body_z(z);
        if !forward || collided {
            return Ok(());
        }
        let moved = before.0.dist_to(pose.xy()) > FLAT_M;
        let flat = self
            .floors
            .settled_after(moved && (z - before.1).abs() < FLAT_M, z);
        let infos: Vec<FloorInfo> = self.floors.parked.iter().map(|p| p.info).collect();
        let from = self.floors.label();
        let step = floor_move(self.floors.active, &infos, z, flat);
        let (map, coverage, info, number) = match step {
            FloorMove::Stay => return Ok(()),
            FloorMove::Confirm => {
                self.floors.active.known = true;
                self.floors.active_number = Some(self.floors.found);
                self.floors.last_number = self.floors.found;
                self.floors.found += 1;
                self.note_floor(&from, z);
                return Ok(());
            }
            FloorMove::Return(i) => {
                let p = self.floors.parked.remove(i);
                (p.map, p.coverage, p.info, Some(p.number))
            }
            FloorMove::Found { known } => {
                let map = AgentMap::on_floor(&self.cfg.map, &self.cfg.sim, pose.xy(), z, z)?;
                let number = known.then(|| {
                    self.floors.found += 1;
                    self.floors.found - 1
                });
                (map.clone(), map, FloorInfo { z_m: z, known }, number)
            }
        };
        let old_map = std::mem::replace(&mut self.map, map);
        let old_coverage = std::mem::replace(&mut self.coverage, coverage);
        // A provisional map of the stairs is not kept: the floors at its ends are.
        if let (true, Some(n)) = (self.floors.active.known, self.floors.active_number) {
            let frontier_cells = frontiers(&old_map, MIN_FRONTIER_CELLS)
                .iter()
                .map(|f| f.size_cells)
                .sum();
            self.floors.parked.push(Parked {
                info: self.floors.active,
                number: n,
                map: old_map,
                coverage: old_coverage,
                frontier_cells,
            });
        }
        self.floors.active = info;
        self.floors.active_number = number;
        if let Some(n) = number {
            self.floors.last_number = n;
        }
        self.map.set_body_z(z);
        self.coverage.set_body_z(z);
        self.map.clear_footprint(pose)?;
        // The new active map may share the old one's revision number.
        *self.frontier_cache.borrow_mut() = None;
        *self.stairs_cache.borrow_mut() = None;
        self.note_floor(&from, z);
        Ok(())
    }

    fn note_floor(&mut self, from: &str, z: f64) {
        self.floors.changes += 1;
        let to = self.floors.label();
        self.record.note(
            EventNote::new("floor_changed").detail(format!("from {from} to {to} at z {z:.2} m")),
        );
    }
}
