//! Pixel targets: `navigate_to {observation_id, pixel: [u, v]}` is the floor point a pixel of
//! a recorded view shows. Depth is the patch `query_depth` reads, back-projected through the
//! view's recorded camera pose. A pixel outside the image, without a valid depth, or on a
//! wall is refused with what was measured, so the planner can choose again.

use serde_json::{Value, json};

use crate::geometry::CellState;
use crate::harness::Harness;
use crate::tool_api::Feedback;
use crate::validate::{RejectReason, Rejection};

/// A pixel resolved to the floor point it shows.
#[derive(Debug, Clone, PartialEq)]
pub struct PixelPoint {
    pub observation_id: String,
    pub pixel: [u32; 2],
    pub depth_m: f64,
    pub depth_std_m: f64,
    /// World point (x, y, z) of the pixel at the patch's median depth.
    pub point: [f64; 3],
    /// Distance from the point to the nearest occupied map cell, when one is within the
    /// search radius.
    pub wall_m: Option<f64>,
}

impl PixelPoint {
    pub fn xy(&self) -> [f64; 2] {
        [self.point[0], self.point[1]]
    }

    /// What the feedback reports of the resolution.
    pub fn describe(&self, fb: Feedback) -> Feedback {
        fb.with("observation_id", self.observation_id.clone())
            .with("pixel", json!(self.pixel))
            .with("depth_m", self.depth_m)
            .with("depth_std_m", self.depth_std_m)
            .with("resolved_xy", json!(self.xy()))
            .with("point_height_m", self.point[2])
            .with("wall_distance_m", json!(self.wall_m))
            .evidence(self.observation_id.clone())
    }
}

/// True when the arguments name a pixel target.
pub fn is_pixel_target(args: &Value) -> bool {
    args.get("pixel").is_some()
}

/// The floor point under `args.pixel` of `args.observation_id`, or why it is not one.
pub fn resolve_pixel(h: &mut Harness, args: &Value) -> Result<PixelPoint, Rejection> {
    let invalid = |d: String| Rejection::new(RejectReason::InvalidArguments, d);
    let ob = args
        .get("observation_id")
        .and_then(Value::as_str)
        .ok_or_else(|| invalid("a pixel target needs the observation_id of its view".into()))?
        .to_string();
    let [u, v]: [i64; 2] = serde_json::from_value(args["pixel"].clone())
        .map_err(|e| invalid(format!("pixel must be [u, v] integers: {e}")))?;
    let Some(meta) = h.views().meta(&ob).cloned() else {
        return Err(Rejection::new(
            RejectReason::UnknownObservation,
            format!("no observation `{ob}`"),
        ));
    };
    let Some(frame) = h.views().frame(&ob) else {
        return Err(Rejection::new(
            RejectReason::StaleObservation,
            format!(
                "the depth of `{ob}` is no longer kept (only recent full views are); pick a pixel in a current view"
            ),
        ));
    };
    let (w, ht) = (frame.width as i64, frame.height as i64);
    if !(0..w).contains(&u) || !(0..ht).contains(&v) {
        return Err(Rejection::new(
            RejectReason::PixelOutsideImage,
            format!(
                "pixel ({u}, {v}) is outside the {w} x {ht} image of {ob} (0 <= u < {w}, 0 <= v < {ht})"
            ),
        ));
    }
    let pixel = [u as u32, v as u32];
    let seed = h.seed();
    let stats = h.measure_depth(&frame, pixel, 0.0, seed).map_err(|e| {
        Rejection::new(
            RejectReason::DepthUnavailable,
            format!("reading depth at pixel ({u}, {v}) of {ob}: {}", e.message),
        )
    })?;
    let cfg = h.cfg();
    let (lo, hi) = (cfg.sim.depth_min_m, cfg.sim.depth_max_m);
    let patch = cfg.stop.depth_patch_px;
    let at = format!("pixel ({u}, {v}) of {ob}");
    if stats.valid == 0 {
        return Err(Rejection::new(
            RejectReason::PixelBeyondDepth,
            format!(
                "no depth return at {at}: 0 of the {patch}x{patch} patch's readings lie inside the sensor's range {lo:.2}-{hi:.2} m"
            ),
        ));
    }
    // A median at a clip means most of the patch saw nothing in range (as ground_target).
    if stats.median >= hi - 1e-3 {
        return Err(Rejection::new(
            RejectReason::PixelBeyondDepth,
            format!(
                "depth {:.2} m at {at} is at the sensor's max {hi:.1} m: farther than it measures",
                stats.median
            ),
        ));
    }
    if stats.median <= lo + 1e-3 {
        return Err(Rejection::new(
            RejectReason::PixelBeyondDepth,
            format!(
                "depth {:.2} m at {at} is at the sensor's min {lo:.2} m: nearer than it measures",
                stats.median
            ),
        ));
    }
    let p = h
        .map()
        .camera()
        .pixel_to_world(u as f64, v as f64, stats.median, meta.camera_pose);
    let xy = [p.x, p.y];
    let floor_band = cfg.map.obstacle_min_height_m;
    if p.z.abs() >= floor_band {
        let (how, side) = if p.z > 0.0 {
            (p.z, "above")
        } else {
            (-p.z, "below")
        };
        return Err(Rejection::new(
            RejectReason::PixelOnWall,
            format!(
                "{at} shows a surface at ({:.2}, {:.2}) {how:.2} m {side} the floor (depth {:.2} m): a wall or an object, not floor (floor is within {floor_band:.2} m); pick a floor pixel",
                p.x, p.y, stats.median
            ),
        ));
    }
    let need = cfg.sim.agent_radius_m + cfg.map.inflation_margin_m;
    let wall_m = nearest_occupied_m(h, xy, need + cfg.map.cell_m);
    if let Some(d) = wall_m.filter(|d| *d < need) {
        return Err(Rejection::new(
            RejectReason::PixelOnWall,
            format!(
                "the floor point ({:.2}, {:.2}) of {at} is {d:.2} m from an occupied cell; the agent needs {need:.2} m",
                p.x, p.y
            ),
        ));
    }
    Ok(PixelPoint {
        observation_id: ob,
        pixel,
        depth_m: stats.median,
        depth_std_m: stats.std,
        point: [p.x, p.y, p.z],
        wall_m,
    })
}

/// Distance from `xy` to the nearest occupied cell (its square, not its centre) within
/// `radius_m`; `None` when there is none that close.
fn nearest_occupied_m(h: &Harness, xy: [f64; 2], radius_m: f64) -> Option<f64> {
    let map = h.map();
    let spec = map.spec();
    let c = spec.cell_m;
    let lo = spec.global_cell([xy[0] - radius_m, xy[1] - radius_m]);
    let hi = spec.global_cell([xy[0] + radius_m, xy[1] + radius_m]);
    let mut best: Option<f64> = None;
    for gy in lo[1]..=hi[1] {
        for gx in lo[0]..=hi[0] {
            if map.state_global([gx, gy]) != CellState::Occupied {
                continue;
            }
            let dx = (gx as f64 * c - xy[0])
                .max(xy[0] - (gx + 1) as f64 * c)
                .max(0.0);
            let dy = (gy as f64 * c - xy[1])
                .max(xy[1] - (gy + 1) as f64 * c)
                .max(0.0);
            let d = dx.hypot(dy);
            if d <= radius_m && best.is_none_or(|b| d < b) {
                best = Some(d);
            }
        }
    }
    best
}
