//! Uniform grid hash for radius queries. With the cell size equal to the query radius,
//! every point within the radius lies in the 3x3 block of cells around the query, so a
//! lookup touches at most nine buckets whatever the graph size.

use std::collections::HashMap;

#[derive(Debug, Clone)]
pub(crate) struct GridIndex<K: std::hash::Hash + Eq + Copy> {
    cell_m: f64,
    cells: HashMap<(K, i64, i64), Vec<u32>>,
}

impl<K: std::hash::Hash + Eq + Copy> GridIndex<K> {
    /// `cell_m` must be positive and finite; callers guard config values.
    pub fn new(cell_m: f64) -> Self {
        Self {
            cell_m,
            cells: HashMap::new(),
        }
    }

    fn cell(&self, xy: [f64; 2]) -> (i64, i64) {
        (
            (xy[0] / self.cell_m).floor() as i64,
            (xy[1] / self.cell_m).floor() as i64,
        )
    }

    pub fn insert(&mut self, key: K, xy: [f64; 2], item: u32) {
        let (cx, cy) = self.cell(xy);
        self.cells.entry((key, cx, cy)).or_default().push(item);
    }

    pub fn remove(&mut self, key: K, xy: [f64; 2], item: u32) {
        let (cx, cy) = self.cell(xy);
        if let Some(v) = self.cells.get_mut(&(key, cx, cy)) {
            v.retain(|&i| i != item);
            if v.is_empty() {
                self.cells.remove(&(key, cx, cy));
            }
        }
    }

    /// Moves an item whose position changed (a merged mean).
    pub fn relocate(&mut self, key: K, from: [f64; 2], to: [f64; 2], item: u32) {
        if self.cell(from) != self.cell(to) {
            self.remove(key, from, item);
            self.insert(key, to, item);
        }
    }

    /// Items in the 3x3 cells around `xy`: a superset of those within `cell_m`.
    pub fn near(&self, key: K, xy: [f64; 2]) -> impl Iterator<Item = u32> + '_ {
        let (cx, cy) = self.cell(xy);
        (-1..=1)
            .flat_map(move |dx| (-1..=1).map(move |dy| (cx + dx, cy + dy)))
            .filter_map(move |(x, y)| self.cells.get(&(key, x, y)))
            .flat_map(|v| v.iter().copied())
    }
}
