//! The agent's occupancy map as the episode left it, kept in the run folder so the viewer
//! can draw the recorded poses on the scene (box worlds and mesh scenes alike: the map is
//! built from the agent's own depth frames, not from the scene's ground truth).
//!
//! `map.png`: one pixel per cell of the explored part of the grid (free light, occupied
//! dark, unknown transparent), the top row the highest y. `map.json`: where it lies,
//! `{"image": "map.png", "min_xy_m": [x, y], "cell_m": c, "width": w, "height": h}`.
//! After a run that walked more than one floor, each floor's map is kept too, as
//! `map-floor-N.png`, listed in map.json under `floors` (`[{number, z_m, min_xy_m, cell_m,
//! width, height}]`) with the floor the run ended on as `floor`.

use std::io::Cursor;

use serde_json::{Value, json};

use crate::geometry::{AgentMap, CellState};
use crate::harness::Harness;
use crate::record::{MAP_FILE, MAP_IMAGE, RunDir, floor_map_image};

const FREE: [u8; 4] = [252, 252, 250, 255];
const OCCUPIED: [u8; 4] = [52, 56, 64, 255];
const UNKNOWN: [u8; 4] = [0, 0, 0, 0];

/// Writes map.png and map.json for `h`'s map, and each floor's map after a run over several;
/// nothing when no cell is known yet.
pub(super) fn write_map(h: &Harness, run_dir: &RunDir) -> Result<(), String> {
    let Some((png, mut meta)) = map_png(h.map())? else {
        return Ok(());
    };
    run_dir
        .write_atomic(MAP_IMAGE, &png)
        .map_err(|e| format!("writing {MAP_IMAGE}: {e}"))?;
    meta["image"] = json!(MAP_IMAGE);
    let floors = h.floors();
    if h.map().climbs_steps() && floors.several() {
        let active = floors.active_number().map(|n| (n, floors.z_m(), h.map()));
        let mut listed = Vec::new();
        for (number, z_m, map) in floors.parked_maps().chain(active) {
            let Some((png, mut entry)) = map_png(map)? else {
                continue;
            };
            let file = floor_map_image(number);
            run_dir
                .write_atomic(&file, &png)
                .map_err(|e| format!("writing {file}: {e}"))?;
            entry["number"] = json!(number);
            entry["z_m"] = json!(z_m);
            listed.push(entry);
        }
        listed.sort_by_key(|e| e["number"].as_u64());
        meta["floors"] = Value::Array(listed);
        meta["floor"] = json!(floors.number());
    }
    run_dir
        .write_json(MAP_FILE, &meta)
        .map_err(|e| format!("writing {MAP_FILE}: {e}"))
}

/// The PNG of a map's explored part and where it lies (`min_xy_m`, `cell_m`, `width`,
/// `height`); None when no cell is known.
fn map_png(map: &AgentMap) -> Result<Option<(Vec<u8>, Value)>, String> {
    let spec = map.spec();
    let cells = map.cells();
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
        return Ok(None);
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
        .map_err(|e| format!("encoding a map image: {e}"))?;
    let min = spec.min_xy();
    let meta = json!({
        "min_xy_m": [min[0] + c0 as f64 * spec.cell_m, min[1] + r0 as f64 * spec.cell_m],
        "cell_m": spec.cell_m,
        "width": iw,
        "height": ih,
    });
    Ok(Some((png, meta)))
}
