//! The agent map plus the executor's own obstacle marks (cells it bumped into that the depth
//! sensor missed), seen as one occupancy for collision queries.

use crate::geometry::{AgentMap, CellState, GridSpec, OccupancyView};

pub struct MarkedMap<'a> {
    pub map: &'a AgentMap,
    pub marks: &'a [[i64; 2]],
}

impl OccupancyView for MarkedMap<'_> {
    fn lattice(&self) -> &GridSpec {
        self.map.spec()
    }
    fn occupied_global(&self, g: [i64; 2]) -> bool {
        self.map.state_global(g) == CellState::Occupied || self.marks.contains(&g)
    }
}
