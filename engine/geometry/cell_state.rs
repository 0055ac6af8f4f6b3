//! What the agent's map knows of one cell (its own file: the map, the elevation layer and
//! the climbable rule all speak of it).

use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[repr(u8)]
pub enum CellState {
    Unknown = 0,
    Free = 1,
    Occupied = 2,
}
