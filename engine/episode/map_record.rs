//! The agent's occupancy map as the episode left it, kept in the run folder so the viewer
//! can draw the recorded poses on the scene (box worlds and mesh scenes alike: the map is
//! built from the agent's own depth frames, not from the scene's ground truth).
//!
//! `map.png`: one pixel per cell of the explored part of the grid (free light, occupied
//! dark, unknown transparent), the top row the highest y. `map.json`: where it lies,
//! `{"image": "map.png", "min_xy_m": [x, y], "cell_m": c, "width": w, "height": h}`.

use std::io::Cursor;

use serde_json::json;

use crate::geometry::CellState;
use crate::harness::Harness;
use crate::record::{MAP_FILE, MAP_IMAGE, RunDir};

const FREE: [u8; 4] = [252, 252, 250, 255];
const OCCUPIED: [u8; 4] = [52, 56, 64, 255];
const UNKNOWN: [u8; 4] = [0, 0, 0, 0];

/// Writes map.png and map.json for `h`'s map; nothing when no cell is known yet.
pub(super) fn write_map(h: &Harness, run_dir: &RunDir) -> Result<(), String> {
    let spec = h.map().spec();
    let cells = h.map().cells();
    let w = spec.width;
    if w == 0 || cells.len() != w * spec.height {
        return Err(format!(
            "the map is {}x{} cells but holds {}",
            w,
            spec.height,
            cells.len()
        ));
    }
    let known = |c: &CellState| *c != CellState::Unknown;
    let (mut c0, mut c1, mut r0, mut r1) = (usize::MAX, 0, usize::MAX, 0);
    for (r, row) in cells.chunks(w).enumerate() {
        if let (Some(first), Some(last)) = (row.iter().position(known), row.iter().rposition(known))
        {
            c0 = c0.min(first);
            c1 = c1.max(last);
            r0 = r0.min(r);
            r1 = r1.max(r);
        }
    }
    if c0 > c1 {
        return Ok(());
    }
    let (iw, ih) = (c1 - c0 + 1, r1 - r0 + 1);
    let mut img = image::RgbaImage::new(iw as u32, ih as u32);
    for r in r0..=r1 {
        let y = (r1 - r) as u32;
        for c in c0..=c1 {
            let px = match cells[r * w + c] {
                CellState::Free => FREE,
                CellState::Occupied => OCCUPIED,
                CellState::Unknown => UNKNOWN,
            };
            img.put_pixel((c - c0) as u32, y, image::Rgba(px));
        }
    }
    let mut png = Vec::new();
    img.write_to(&mut Cursor::new(&mut png), image::ImageFormat::Png)
        .map_err(|e| format!("encoding {MAP_IMAGE}: {e}"))?;
    let min = spec.min_xy();
    let meta = json!({
        "image": MAP_IMAGE,
        "min_xy_m": [min[0] + c0 as f64 * spec.cell_m, min[1] + r0 as f64 * spec.cell_m],
        "cell_m": spec.cell_m,
        "width": iw,
        "height": ih,
    });
    run_dir
        .write_atomic(MAP_IMAGE, &png)
        .map_err(|e| format!("writing {MAP_IMAGE}: {e}"))?;
    run_dir
        .write_json(MAP_FILE, &meta)
        .map_err(|e| format!("writing {MAP_FILE}: {e}"))
}
