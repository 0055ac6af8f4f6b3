//! geometry subsystem: grids on a fixed lattice, the pinhole camera, the agent's occupancy
//! map, fast marching distance fields, frontiers, collision queries and view novelty.

mod camera;
mod cell_state;
mod climb;
mod collision;
mod elevation;
mod error;
mod fmm;
mod frontier;
mod grid;
mod inflate;
mod novelty;
mod occupancy;
mod path;
mod raster;
mod span_field;
#[cfg(test)]
mod span_field_tests;
mod span_march;
mod stair_ends;
#[cfg(test)]
pub(crate) mod test_sensors;
#[cfg(test)]
pub(crate) mod test_storeys;
#[cfg(test)]
pub(crate) mod testworld;

pub use camera::{Camera, PixelDepth};
pub use climb::{BRIDGE_M, CellHeights, ClimbInput, climbable};
pub use collision::{OccupancyView, disk_free, line_of_sight, sweep_free};
pub use error::GeometryError;
pub use fmm::{
    EXACT_INIT_RADIUS_CELLS, FmmOrder, MarchBound, distance_field, fast_march, fast_march_until,
};
pub use frontier::{Frontier, frontiers, frontiers_in};
pub use grid::GridSpec;
pub use inflate::{InflatedGrid, Traversability};
pub use novelty::{ViewNovelty, in_view, view_novelty};
pub use occupancy::{
    AgentMap, CellState, DEFAULT_PIXEL_STRIDE, GROW_BLOCK_CELLS, INITIAL_SIDE_M, IntegrateStats,
    MAX_CELLS,
};
pub use path::{descend, path_length};
pub use raster::{bresenham, disk_kernel};
pub use span_field::{SpanField, SpanId, SpanLayer};
pub use stair_ends::{StairEnd, StairInput, stair_ends};
