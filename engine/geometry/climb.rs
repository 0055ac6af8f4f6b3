//! Which occupied cells of the agent's map are steps it can climb. A depth hit between the
//! obstacle heights marks its cell occupied, so a stair's treads are obstacles to the plain
//! map. A cell whose hits form a surface (highest minus lowest within one climb) and that
//! joins the free floor through a chain of such surfaces, each top within one climb of the
//! last, is a step: the planner may treat it as free. Walls, furniture sides and a stair's
//! side faces have hits spanning more than a climb, so they stay obstacles.
//!
//! Free cells without hits (rays passed above them, e.g. the tread behind a riser seen from
//! below, or the treads right ahead that the camera's field of view misses) carry the height
//! of the surface the chain came from for a short bridge, so the chain does not break on a
//! tread the camera could not see; across a bridge of d metres the next surface may be one
//! climb plus d times the steepest slope higher (an unseen stretch of stairs).

use std::collections::{HashMap, VecDeque};

use super::cell_state::CellState;
use super::grid::four_neighbours;

/// How far (metres of hitless free cells) a surface's height carries: a little more than a
/// tread, so one unseen tread does not break a staircase.
pub const BRIDGE_M: f64 = 0.35;
/// Two heights of one cell's chain states closer than this count as the same.
const SAME_HEIGHT_M: f32 = 0.01;

/// One cell's recorded hit heights above the map's floor; NaN when nothing was hit there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CellHeights {
    pub lo: f32,
    pub hi: f32,
}

/// A row-major grid of states with per-cell hit heights (the inputs of [`climbable`]).
pub struct ClimbInput<'a> {
    pub width: usize,
    pub height: usize,
    pub cells: &'a [CellState],
    pub lo: &'a [f32],
    pub hi: &'a [f32],
    /// The highest step the agent climbs (and descends), metres.
    pub max_climb_m: f32,
    /// Hitless free cells a surface's height carries across.
    pub bridge_cells: u16,
    /// How much higher (or lower) a surface may be per bridged cell: cell size times the
    /// tangent of the steepest slope walked.
    pub rise_per_bridged_cell_m: f32,
}

impl ClimbInput<'_> {
    /// The top of the surface the hits of cell `i` form, if they form one.
    fn surface(&self, i: usize) -> Option<f32> {
        let (lo, hi) = (self.lo[i], self.hi[i]);
        // Written so NaN (no hits) is not a surface.
        (hi - lo <= self.max_climb_m).then_some(hi)
    }
}

/// Occupied cells that are climbable steps (true), by the flood fill from the free cells
/// described in the module comment. Cells of any other state are false.
pub fn climbable(input: &ClimbInput<'_>) -> Vec<bool> {
    let n = input.width * input.height;
    assert!(
        input.cells.len() == n && input.lo.len() == n && input.hi.len() == n,
        "climb grids must all hold width x height cells"
    );
    let mut out = vec![false; n];
    let mut seen = Seen::new(n);
    let mut queue = VecDeque::new();
    // Every free cell starts a chain: at its own surface when it has hits (the agent's
    // footprint on a tread), else on the floor.
    for (i, c) in input.cells.iter().enumerate() {
        if *c != CellState::Free {
            continue;
        }
        let h = if input.hi[i].is_nan() {
            0.0
        } else {
            input.surface(i).unwrap_or(input.hi[i])
        };
        if seen.insert(i, h, input.bridge_cells) {
            queue.push_back((i, h, input.bridge_cells));
        }
    }
    while let Some((i, h, left)) = queue.pop_front() {
        for j in four_neighbours(i, input.width, n).into_iter().flatten() {
            let next = match (input.cells[j], input.surface(j)) {
                (CellState::Unknown, _) => None,
                (CellState::Occupied, Some(top)) | (CellState::Free, Some(top)) => {
                    let bridged = f32::from(input.bridge_cells - left);
                    let reach = input.max_climb_m + bridged * input.rise_per_bridged_cell_m;
                    ((top - h).abs() <= reach).then_some((top, input.bridge_cells))
                }
                (CellState::Occupied, None) => None,
                (CellState::Free, None) if input.hi[j].is_nan() && left > 0 => Some((h, left - 1)),
                (CellState::Free, None) => None,
            };
            let Some((top, l)) = next else { continue };
            if input.cells[j] == CellState::Occupied {
                out[j] = true;
            }
            if seen.insert(j, top, l) {
                queue.push_back((j, top, l));
            }
        }
    }
    out
}

/// The chain states (height, bridge left) each cell was reached with: one inline, the rare
/// further ones (a free cell between treads reached at two heights) in a side table.
struct Seen {
    first: Vec<(f32, u16)>,
    more: HashMap<usize, Vec<(f32, u16)>>,
}

impl Seen {
    fn new(n: usize) -> Self {
        Self {
            first: vec![(f32::NAN, 0); n],
            more: HashMap::new(),
        }
    }

    /// Record a state; false when one at the same height with at least as much bridge left
    /// was recorded already (nothing new can come of it).
    fn insert(&mut self, i: usize, h: f32, left: u16) -> bool {
        let covers = |s: &(f32, u16)| (s.0 - h).abs() < SAME_HEIGHT_M && s.1 >= left;
        if self.first[i].0.is_nan() {
            self.first[i] = (h, left);
            return true;
        }
        if covers(&self.first[i]) {
            return false;
        }
        let list = self.more.entry(i).or_default();
        if list.iter().any(covers) {
            return false;
        }
        list.push((h, left));
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use CellState::{Free, Occupied, Unknown};

    const NAN: f32 = f32::NAN;

    /// A one-row corridor: each cell's state and (lo, hi) hits.
    fn row(cells: &[(CellState, f32, f32)], bridge: u16) -> Vec<bool> {
        let states: Vec<CellState> = cells.iter().map(|c| c.0).collect();
        let lo: Vec<f32> = cells.iter().map(|c| c.1).collect();
        let hi: Vec<f32> = cells.iter().map(|c| c.2).collect();
        climbable(&ClimbInput {
            width: cells.len(),
            height: 1,
            cells: &states,
            lo: &lo,
            hi: &hi,
            max_climb_m: 0.2,
            bridge_cells: bridge,
            rise_per_bridged_cell_m: 0.0,
        })
    }

    /// Floor, then `steps` treads of two cells each rising `riser` m, each tread's cells hit
    /// from its riser's foot (the riser face) to its top.
    fn staircase(steps: usize, riser: f32) -> Vec<(CellState, f32, f32)> {
        let mut cells = vec![(Free, NAN, NAN), (Free, 0.0, 0.02)];
        for k in 1..=steps {
            let top = k as f32 * riser;
            cells.push((Occupied, (top - riser).max(0.1), top));
            cells.push((Occupied, top, top));
        }
        cells
    }

    #[test]
    fn a_staircase_of_0_175_m_risers_is_climbable_to_the_top() {
        let cells = staircase(16, 0.175);
        let c = row(&cells, 7);
        assert!(c[2..].iter().all(|&b| b), "{c:?}");
        assert!(!c[0] && !c[1], "free cells are not steps");
    }

    #[test]
    fn a_0_31_m_riser_is_not_climbable() {
        let c = row(&staircase(3, 0.31), 7);
        // The first riser face spans 0.1..0.31 (a 0.21 m spread) and its top is 0.31 m up.
        assert!(c.iter().all(|&b| !b), "{c:?}");
    }

    #[test]
    fn a_tall_riser_halfway_stops_the_chain_there() {
        let mut cells = staircase(3, 0.175);
        cells.push((Occupied, 0.525, 0.9));
        cells.push((Occupied, 0.9, 0.9));
        let c = row(&cells, 7);
        assert!(c[2..8].iter().all(|&b| b), "{c:?}");
        assert!(
            !c[8] && !c[9],
            "the 0.375 m riser and the tread above it: {c:?}"
        );
    }

    #[test]
    fn a_tables_side_and_a_wall_are_not_climbable() {
        // A table's side seen from the floor: hits 0.1..0.75; its top seen from above at
        // 0.75; a wall 0.1..1.8 beyond.
        let cells = [
            (Free, NAN, NAN),
            (Occupied, 0.1, 0.75),
            (Occupied, 0.74, 0.75),
            (Free, NAN, NAN),
            (Occupied, 0.1, 1.8),
        ];
        assert!(row(&cells, 7).iter().all(|&b| !b));
        // A table top alone next to the floor is no step either: 0.75 m up.
        let top_only = [(Free, NAN, NAN), (Occupied, 0.74, 0.75)];
        assert!(row(&top_only, 7).iter().all(|&b| !b));
    }

    #[test]
    fn a_surface_without_a_way_from_the_floor_is_not_climbable() {
        // A low step (0.15 m) reachable only through unknown space.
        let cells = [(Free, NAN, NAN), (Unknown, NAN, NAN), (Occupied, 0.1, 0.15)];
        assert!(row(&cells, 7).iter().all(|&b| !b));
    }

    #[test]
    fn an_unseen_tread_is_bridged_but_only_for_the_bridge_length() {
        // Tread 1 hit at its riser only, then three hitless free cells (the tread's top the
        // camera passed over), then the next riser.
        let cells = [
            (Free, NAN, NAN),
            (Occupied, 0.1, 0.175),
            (Free, NAN, NAN),
            (Free, NAN, NAN),
            (Free, NAN, NAN),
            (Occupied, 0.2, 0.35),
        ];
        let c = row(&cells, 7);
        assert!(c[1] && c[5], "{c:?}");
        assert!(
            !row(&cells, 2)[5],
            "a bridge of 2 cells does not reach over 3"
        );
    }

    #[test]
    fn treads_too_close_to_see_are_bridged_at_the_steepest_slope() {
        // The agent's footprint on a tread at 0.175 m, then five hitless cells (the next
        // tread, under the camera's field of view), then the riser after it at 0.525 m: one
        // climb plus 5 x 0.05 m x tan 45 deg = 0.45 m reaches 0.35 m up; a 0.5 m wall foot
        // higher still does not.
        let cells = |top: f32| {
            let mut c = vec![(Free, 0.175, 0.175)];
            c.extend([(Free, NAN, NAN); 5]);
            c.push((Occupied, top - 0.15, top));
            c
        };
        let run = |top: f32| {
            let c = cells(top);
            let states: Vec<CellState> = c.iter().map(|c| c.0).collect();
            let lo: Vec<f32> = c.iter().map(|c| c.1).collect();
            let hi: Vec<f32> = c.iter().map(|c| c.2).collect();
            climbable(&ClimbInput {
                width: c.len(),
                height: 1,
                cells: &states,
                lo: &lo,
                hi: &hi,
                max_climb_m: 0.2,
                bridge_cells: 7,
                rise_per_bridged_cell_m: 0.05,
            })[6]
        };
        assert!(run(0.525));
        assert!(!run(0.7));
    }

    #[test]
    fn the_chain_starts_at_the_agents_footprint_on_a_tread() {
        // The map's floor is below; the agent stands on a tread at 1.4 m (its footprint is
        // free with hits there), the next tread up is 1.575 m.
        let cells = [
            (Free, 1.39, 1.4),
            (Occupied, 1.4, 1.575),
            (Occupied, 1.575, 1.575),
        ];
        let c = row(&cells, 7);
        assert!(c[1] && c[2], "{c:?}");
    }

    #[test]
    fn a_grid_runs_in_two_dimensions_without_diagonal_leaks() {
        // 3 x 3: free top-left corner, the step only diagonally adjacent to it.
        let states = [
            Free, Occupied, Unknown, Occupied, Unknown, Unknown, Unknown, Unknown, Occupied,
        ];
        let lo = [NAN, 0.1, NAN, 0.1, NAN, NAN, NAN, NAN, 0.1];
        let hi = [NAN, 1.0, NAN, 1.0, NAN, NAN, NAN, NAN, 0.15];
        let c = climbable(&ClimbInput {
            width: 3,
            height: 3,
            cells: &states,
            lo: &lo,
            hi: &hi,
            max_climb_m: 0.2,
            bridge_cells: 7,
            rise_per_bridged_cell_m: 0.05,
        });
        assert!(c.iter().all(|&b| !b), "{c:?}");
    }
}
