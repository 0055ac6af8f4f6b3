//! Where the stairs the agent's map has seen lead: the walkable cells (planning view) whose
//! surfaces rise above or fall below the map's floor by a staircase's height, reached from
//! the floor through gradual steps. A staircase down is seen from above as free cells below
//! the floor, fully known, so it is no frontier; this is how a planner finds it.
//!
//! Heights spread from the floor's cells like the climb chain of climb.rs: a free neighbour
//! with hits joins when its surface is within one climb (plus the slope allowance across
//! hitless cells) of the last; a hitless free cell carries the height for a short bridge.
//! A drop, or a table top, is never reached, so it is no stair. A bed's top can be: rays
//! passing over it carve hitless free cells the chain bridges at the steepest slope. So a
//! staircase up must show its treads: the surfaces seen past the rise span at least
//! `MIN_FLIGHT_SPAN_M` (a bed's or a sofa's top is one level). Going down, the floor below is
//! often all the camera sees, so the rule is for stairs up only.

use std::collections::{HashMap, VecDeque};

use super::cell_state::CellState;
use super::grid::{GridSpec, four_neighbours};

/// One staircase's far end as seen: the band of cells within `END_BAND_M` of its most
/// extreme height.
#[derive(Debug, Clone, PartialEq)]
pub struct StairEnd {
    /// Centre of the end band, world metres.
    pub xy: [f64; 2],
    /// Centres of the end band's cells. Going down, the band runs on over the hitless cells
    /// the camera carved above the flight, so where in it to go is the caller's choice (the
    /// harness takes the farthest point the agent fits).
    pub band: Vec<[f64; 2]>,
    /// Height of the far end above (+) or below (-) the map's floor, metres.
    pub rise_m: f64,
    /// Cells of the staircase (every cell past the rise threshold).
    pub size_cells: usize,
}

/// Inputs of [`stair_ends`]: the map's planning view and its cells' highest hits.
pub struct StairInput<'a> {
    pub spec: &'a GridSpec,
    pub cells: &'a [CellState],
    /// Highest return per cell above the map's floor; NaN where nothing was hit.
    pub hi: &'a [f32],
    pub max_climb_m: f32,
    pub bridge_cells: u16,
    pub rise_per_bridged_cell_m: f32,
    /// A cell this far above or below the floor is on stairs, metres.
    pub rise_m: f32,
    /// Fewer cells past `rise_m` than this are no staircase (a step, a sensor speck).
    pub min_cells: usize,
    /// The agent's cell and its feet's height above the floor: partway down (or up) a
    /// flight, on a map of another height, the chain starts there too.
    pub body: Option<(usize, f32)>,
}

/// Seen surfaces of a staircase up span at least this (under one riser), metres.
const MIN_FLIGHT_SPAN_M: f32 = 0.1;
/// Cells within this of a staircase's most extreme height are its end, metres.
const END_BAND_M: f32 = 0.2;
/// A hitless cell reached twice at heights closer than this is reached once.
const SAME_HEIGHT_M: f32 = 0.01;
/// The longest hitless stretch a chain going down crosses (the depth camera's range).
const DOWN_BRIDGE_MAX_M: f64 = 5.0;

/// The staircases' far ends, largest first.
pub fn stair_ends(input: &StairInput<'_>) -> Vec<StairEnd> {
    let heights = spread_heights(input);
    let w = input.spec.width;
    let on_stairs = |i: usize| heights[i].is_some_and(|z| z.abs() >= input.rise_m);
    let mut seen = vec![false; heights.len()];
    let mut out = Vec::new();
    for start in 0..heights.len() {
        if seen[start] || !on_stairs(start) {
            continue;
        }
        seen[start] = true;
        let mut queue = VecDeque::from([start]);
        let mut members = Vec::new();
        while let Some(i) = queue.pop_front() {
            members.push(i);
            for j in four_neighbours(i, w, heights.len()).into_iter().flatten() {
                if !seen[j] && on_stairs(j) {
                    seen[j] = true;
                    queue.push_back(j);
                }
            }
        }
        if members.len() < input.min_cells {
            continue;
        }
        let height = |i: &usize| heights[*i].unwrap_or(0.0);
        let extreme =
            members.iter().map(height).fold(
                0.0f32,
                |best, z| if z.abs() > best.abs() { z } else { best },
            );
        if extreme > 0.0 && seen_span(&members, input.hi, height) < MIN_FLIGHT_SPAN_M {
            continue;
        }
        let band: Vec<&usize> = members
            .iter()
            .filter(|i| (height(i) - extreme).abs() <= END_BAND_M)
            .collect();
        let band: Vec<[f64; 2]> = band
            .iter()
            .map(|i| input.spec.center(input.spec.cell_at(**i)))
            .collect();
        let n = band.len() as f64;
        let xy = [
            band.iter().map(|p| p[0]).sum::<f64>() / n,
            band.iter().map(|p| p[1]).sum::<f64>() / n,
        ];
        out.push(StairEnd {
            xy,
            band,
            rise_m: f64::from(extreme),
            size_cells: members.len(),
        });
    }
    out.sort_by_key(|e| std::cmp::Reverse(e.size_cells));
    out
}

/// Height range of the members that were hit (hitless ones carry a chain's height).
fn seen_span(members: &[usize], hi: &[f32], height: impl Fn(&usize) -> f32) -> f32 {
    let seen = members.iter().filter(|i| !hi[**i].is_nan()).map(height);
    let (lo, top) = seen.fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, top), z| {
        (lo.min(z), top.max(z))
    });
    (top - lo).max(0.0)
}

/// Each free cell's surface height as reached from the floor (None: not reached). A cell
/// with hits has its own height; a hitless one may be crossed at several heights (a ray's
/// carve over one tread and the next), so it keeps every height it was reached at and
/// reports the most extreme.
///
/// Going down, a bridge over hitless cells is not cut short: a camera that looks level sees
/// a flight of stairs below it hardly at all (the flight falls about as steeply as its
/// lowest ray), only the floor past its foot, so the next surface may lie any distance on,
/// as long as it is no steeper below than the steepest slope walked. Going up, the bridge
/// is the climb rule's (the treads up are seen, and climb.rs made them free).
fn spread_heights(input: &StairInput<'_>) -> Vec<Option<f32>> {
    let n = input.cells.len();
    assert!(
        n == input.spec.len() && input.hi.len() == n,
        "stair grids must all hold width x height cells"
    );
    let free = |i: usize| input.cells[i] == CellState::Free;
    let down_cells = (DOWN_BRIDGE_MAX_M / input.spec.cell_m).ceil() as u16;
    let mut height: Vec<Option<f32>> = vec![None; n];
    // Hitless cells: (height, cells bridged so far) of each visit.
    let mut crossed: HashMap<usize, Vec<(f32, u16)>> = HashMap::new();
    let mut queue = VecDeque::new();
    // The floor: free cells hit within one climb of it (the floor's own returns).
    for (i, (h, &z)) in height.iter_mut().zip(input.hi).enumerate() {
        if free(i) && z.abs() <= input.max_climb_m {
            *h = Some(z);
            queue.push_back((i, z, 0u16));
        }
    }
    if let Some((i, z)) = input.body
        && i < n
        && height[i].is_none()
    {
        height[i] = Some(z);
        queue.push_back((i, z, 0));
    }
    while let Some((i, z, bridged)) = queue.pop_front() {
        for j in four_neighbours(i, input.spec.width, n)
            .into_iter()
            .flatten()
        {
            if !free(j) {
                continue;
            }
            let top = input.hi[j];
            if top.is_nan() {
                if bridged >= down_cells {
                    continue;
                }
                let states = crossed.entry(j).or_default();
                if states
                    .iter()
                    .any(|s| (s.0 - z).abs() < SAME_HEIGHT_M && s.1 <= bridged + 1)
                {
                    continue;
                }
                states.push((z, bridged + 1));
                if height[j].is_none_or(|h| z.abs() > h.abs()) {
                    height[j] = Some(z);
                }
                queue.push_back((j, z, bridged + 1));
                continue;
            }
            if height[j].is_some() {
                continue;
            }
            let slope =
                |cells: u16| input.max_climb_m + f32::from(cells) * input.rise_per_bridged_cell_m;
            let up = top >= z && bridged <= input.bridge_cells && top - z <= slope(bridged);
            let down = top < z && z - top <= slope(bridged);
            if up || down {
                height[j] = Some(top);
                queue.push_back((j, top, 0));
            }
        }
    }
    height
}

#[cfg(test)]
mod tests {
    use super::*;
    use CellState::{Free, Occupied};

    const NAN: f32 = f32::NAN;

    /// A corridor three cells wide along x: per column its state and surface height.
    fn corridor(columns: &[(CellState, f32)]) -> Vec<StairEnd> {
        corridor_sloped(columns, 0.0)
    }

    fn corridor_sloped(columns: &[(CellState, f32)], rise_per_cell: f32) -> Vec<StairEnd> {
        corridor_bridged(columns, rise_per_cell, 2)
    }

    fn corridor_bridged(
        columns: &[(CellState, f32)],
        rise_per_cell: f32,
        bridge_cells: u16,
    ) -> Vec<StairEnd> {
        let spec = GridSpec::new(0.05, [0, 0], columns.len(), 3).unwrap();
        let mut cells = Vec::new();
        let mut hi = Vec::new();
        for _ in 0..3 {
            for c in columns {
                cells.push(c.0);
                hi.push(c.1);
            }
        }
        stair_ends(&StairInput {
            spec: &spec,
            cells: &cells,
            hi: &hi,
            max_climb_m: 0.2,
            bridge_cells,
            rise_per_bridged_cell_m: rise_per_cell,
            rise_m: 0.3,
            min_cells: 6,
            body: None,
        })
    }

    #[test]
    fn stairs_down_end_at_their_lowest_band_and_stairs_up_at_their_top() {
        // Floor, then treads 0.15 m apart down to -0.9 m, one cell each.
        let mut down = vec![(Free, NAN), (Free, 0.0)];
        down.extend((1..=6).map(|k| (Free, -0.15 * k as f32)));
        let ends = corridor(&down);
        assert_eq!(ends.len(), 1, "{ends:?}");
        assert!((ends[0].rise_m + 0.9).abs() < 1e-6, "{ends:?}");
        // The band within 0.2 m of -0.9: the cells at -0.9 and -0.75 (columns 7 and 6).
        assert!((ends[0].xy[0] - 0.05 * 7.0).abs() < 1e-9, "{ends:?}");
        // Treads up (climbable, so free in the planning view).
        let up: Vec<_> = (0..8).map(|k| (Free, 0.15 * k as f32)).collect();
        let ends = corridor(&up);
        assert!((ends[0].rise_m - 1.05).abs() < 1e-6, "{ends:?}");
    }

    #[test]
    fn a_beds_top_is_no_stairs_up_but_the_floor_below_a_flight_is_stairs_down() {
        // Floor, seven hitless cells (rays passing over the bed), then its 0.55 m top: the
        // bridge reaches it (0.2 + 7 x 0.05 m), but one seen level is no flight.
        let over = |top: &[f32]| {
            let mut c = vec![(Free, 0.0)];
            c.extend([(Free, NAN); 7]);
            c.extend(top.iter().flat_map(|&z| [(Free, z); 5]));
            c
        };
        assert!(corridor_bridged(&over(&[0.55, 0.55]), 0.05, 7).is_empty());
        // Treads seen past the bridge are a flight.
        let ends = corridor_bridged(&over(&[0.55, 0.7]), 0.05, 7);
        assert_eq!(ends.len(), 1, "{ends:?}");
        // Down, the floor at the flight's foot may be the one level seen.
        let ends = corridor_bridged(&over(&[-0.55, -0.55]), 0.05, 7);
        assert_eq!(ends.len(), 1, "{ends:?}");
    }

    #[test]
    fn a_drop_and_a_lone_step_are_no_stairs() {
        // Floor, then free cells 1 m below (the floor under a balcony): not reached.
        let drop = [
            (Free, 0.0),
            (Free, 0.0),
            (Free, -1.0),
            (Free, -1.0),
            (Free, -1.0),
        ];
        assert!(corridor(&drop).is_empty());
        // One step up to 0.35 m beyond a 0.2 m one: 3 cells past 0.3 m, fewer than 6.
        let step = [(Free, 0.0), (Free, 0.2), (Free, 0.35), (Occupied, NAN)];
        assert!(corridor(&step).is_empty());
    }

    #[test]
    fn a_flight_seen_only_at_its_foot_is_bridged_down_at_the_steepest_slope() {
        // The top tread, ten hitless cells (the flight under the camera's lowest ray), then
        // the floor below: 0.5 m down over 0.5 m is 45 degrees, within 0.2 + 10 x 0.05.
        let foot = |z: f32| {
            let mut c = vec![(Free, 0.0), (Free, -0.15)];
            c.extend([(Free, NAN); 10]);
            c.extend([(Free, z); 4]);
            c
        };
        let ends = corridor_sloped(&foot(-0.6), 0.05);
        assert_eq!(ends.len(), 1, "{ends:?}");
        assert!((ends[0].rise_m + 0.6).abs() < 1e-6, "{ends:?}");
        // Steeper than that is a drop, and up the same bridge is too long.
        assert!(corridor_sloped(&foot(-1.0), 0.05).is_empty());
        assert!(corridor_sloped(&foot(0.6), 0.05).is_empty());
    }
}
