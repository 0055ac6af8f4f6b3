//! The agent map's elevation layer (with `map.climb_steps`): per cell, the lowest and
//! highest depth return at or below the obstacle band's top, relative to the map's floor,
//! and the planning view in which occupied cells that are climbable steps read as free
//! (engine/geometry/climb.rs decides which).

use super::cell_state::CellState;
use super::climb::{BRIDGE_M, CellHeights, ClimbInput, climbable};
use super::grid::GridSpec;
use super::stair_ends::{StairEnd, StairInput, stair_ends};

#[derive(Debug, Clone)]
pub(super) struct ElevationLayer {
    lo: Vec<f32>,
    hi: Vec<f32>,
    /// The map's cells with climbable steps made free; what every planner reads.
    view: Vec<CellState>,
    max_climb_m: f32,
    bridge_cells: u16,
    rise_per_bridged_cell_m: f32,
    /// The map revision `view` was computed for.
    revision: Option<u64>,
}

impl ElevationLayer {
    pub(super) fn new(len: usize, max_climb_m: f64, max_slope_deg: f64, cell_m: f64) -> Self {
        Self {
            lo: vec![f32::NAN; len],
            hi: vec![f32::NAN; len],
            view: vec![CellState::Unknown; len],
            max_climb_m: max_climb_m as f32,
            bridge_cells: (BRIDGE_M / cell_m).ceil().clamp(0.0, u16::MAX as f64) as u16,
            rise_per_bridged_cell_m: (cell_m * max_slope_deg.to_radians().tan()).max(0.0) as f32,
            revision: None,
        }
    }

    /// A return at height `z` (metres above the map's floor) in cell `i`.
    pub(super) fn record(&mut self, i: usize, z: f32) {
        // f32::min/max return the other value when one is NaN: the first return sets both.
        self.lo[i] = self.lo[i].min(z);
        self.hi[i] = self.hi[i].max(z);
    }

    pub(super) fn heights(&self, i: usize) -> CellHeights {
        CellHeights {
            lo: self.lo[i],
            hi: self.hi[i],
        }
    }

    /// The map grew: row `r` of width `old_w` moves to row `r + down` of width `new_w`,
    /// shifted right by `left` cells.
    pub(super) fn grow(
        &mut self,
        old_w: usize,
        new_w: usize,
        new_len: usize,
        left: usize,
        down: usize,
    ) {
        for v in [&mut self.lo, &mut self.hi] {
            let mut data = vec![f32::NAN; new_len];
            for (row, src) in v.chunks(old_w).enumerate() {
                let start = (row + down) * new_w + left;
                data[start..start + old_w].copy_from_slice(src);
            }
            *v = data;
        }
        self.revision = None;
    }

    /// Recompute the planning view when the map changed since the last time.
    pub(super) fn refresh(
        &mut self,
        width: usize,
        height: usize,
        cells: &[CellState],
        revision: u64,
    ) {
        if self.revision == Some(revision) && self.view.len() == cells.len() {
            return;
        }
        let steps = climbable(&ClimbInput {
            width,
            height,
            cells,
            lo: &self.lo,
            hi: &self.hi,
            max_climb_m: self.max_climb_m,
            bridge_cells: self.bridge_cells,
            rise_per_bridged_cell_m: self.rise_per_bridged_cell_m,
        });
        self.view.clear();
        self.view.extend(
            cells
                .iter()
                .zip(&steps)
                .map(|(c, s)| if *s { CellState::Free } else { *c }),
        );
        self.revision = Some(revision);
    }

    pub(super) fn view(&self) -> &[CellState] {
        &self.view
    }

    /// The far ends of the staircases in the planning view (refresh first).
    pub(super) fn stair_ends(
        &self,
        spec: &GridSpec,
        rise_m: f32,
        min_cells: usize,
        body: Option<(usize, f32)>,
    ) -> Vec<StairEnd> {
        stair_ends(&StairInput {
            spec,
            cells: &self.view,
            hi: &self.hi,
            max_climb_m: self.max_climb_m,
            bridge_cells: self.bridge_cells,
            rise_per_bridged_cell_m: self.rise_per_bridged_cell_m,
            rise_m,
            min_cells,
            body,
        })
    }
}
