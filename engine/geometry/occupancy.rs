//! The agent's own occupancy map, built from depth frames. Unknown until seen; a depth
//! return between the obstacle heights marks its cell occupied; the 2-D trace of every ray up
//! to its hit (or to where it leaves the obstacle height band) is free. Occupied is sticky:
//! later free rays never erase it (grazing rays along a wall would otherwise eat the wall);
//! only the agent's own footprint clears cells, because the agent is physically there.

use serde::Serialize;

use super::GeometryError;
use super::camera::Camera;
use super::climb::CellHeights;
use super::elevation::ElevationLayer;
use super::grid::GridSpec;
use super::raster::bresenham;
use super::stair_ends::StairEnd;
use crate::state::{DepthFrame, Frame, MapConfig, Observation, Pose2, SimConfig};

pub use super::cell_state::CellState;

/// Side of the square the map starts with, around the first pose.
pub const INITIAL_SIDE_M: f64 = 20.0;
/// The map grows by whole blocks of this many cells per side, so growth is rare.
pub const GROW_BLOCK_CELLS: usize = 100;
/// Upper bound on the number of cells (a 200 m square at 5 cm) to fail cleanly on garbage poses.
pub const MAX_CELLS: usize = 4000 * 4000;
/// Every `DEFAULT_PIXEL_STRIDE`-th pixel in u and v is projected (160x120 rays for 640x480).
pub const DEFAULT_PIXEL_STRIDE: u32 = 4;

/// What one frame integration did, for logs and tests.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct IntegrateStats {
    pub rays: usize,
    pub obstacle_hits: usize,
    pub newly_known: usize,
    pub skipped_invalid: usize,
}

#[derive(Debug, Clone)]
pub struct AgentMap {
    spec: GridSpec,
    cells: Vec<CellState>,
    camera: Camera,
    cfg: MapConfig,
    agent_radius_m: f64,
    pixel_stride: u32,
    known: usize,
    occupied: usize,
    revision: u64,
    /// Height of the floor this map is of (its obstacle band is relative to it), metres.
    floor_z_m: f64,
    /// Height of the agent's feet, so the camera's height above this map's floor is known.
    body_z_m: f64,
    /// Hit heights and the climbable-step view, with `map.climb_steps` only.
    elevation: Option<ElevationLayer>,
}

/// Depth samples of one frame: full size (`scale` 1) or reduced.
struct DepthSamples<'a> {
    width: u32,
    height: u32,
    scale: u32,
    depth_m: &'a [f32],
}

/// One ray's 2-D trace, in global cells: free from the camera cell to `end`, with `end`
/// itself free (`end_free`) or an obstacle (`hit`), or neither (the ray was cut short).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Ray {
    /// Image column: all of a column's pixels share one horizontal bearing.
    column: u32,
    end: [i64; 2],
    end_free: bool,
    hit: bool,
    /// Height of the return above the map's floor; NaN when there was none (or it was
    /// above the obstacle band), so it does not enter the elevation layer.
    z: f32,
}

impl AgentMap {
    /// An all-unknown map of `INITIAL_SIDE_M` around `center_xy`.
    pub fn new(
        map: &MapConfig,
        sim: &SimConfig,
        center_xy: [f64; 2],
    ) -> Result<Self, GeometryError> {
        if !(center_xy[0].is_finite() && center_xy[1].is_finite()) {
            return Err(GeometryError::NonFinite {
                x: center_xy[0],
                y: center_xy[1],
            });
        }
        let probe = GridSpec::new(map.cell_m, [0, 0], 1, 1)?;
        let c = probe.global_cell(center_xy);
        let side = ((INITIAL_SIDE_M / map.cell_m).round() as usize).max(2);
        let half = (side / 2) as i64;
        let spec = GridSpec::new(map.cell_m, [c[0] - half, c[1] - half], side, side)?;
        Self::with_cells(map, sim, spec, vec![CellState::Unknown; spec.len()])
    }

    /// A map with given contents (ground-truth grids in tests and evaluation tools).
    pub fn with_cells(
        map: &MapConfig,
        sim: &SimConfig,
        spec: GridSpec,
        cells: Vec<CellState>,
    ) -> Result<Self, GeometryError> {
        if (spec.cell_m - map.cell_m).abs() > 1e-12 {
            return Err(GeometryError::InvalidMap(format!(
                "grid cell {} m differs from the configured {} m",
                spec.cell_m, map.cell_m
            )));
        }
        // Written so NaN heights fail too.
        let ordered = map.obstacle_min_height_m < map.obstacle_max_height_m;
        if !ordered {
            return Err(GeometryError::InvalidMap(format!(
                "obstacle heights must satisfy min < max, got [{}, {}]",
                map.obstacle_min_height_m, map.obstacle_max_height_m
            )));
        }
        if cells.len() != spec.len() {
            return Err(GeometryError::GridShape {
                width: spec.width,
                height: spec.height,
                expected: spec.len(),
                got: cells.len(),
            });
        }
        let known = cells.iter().filter(|c| **c != CellState::Unknown).count();
        let occupied = cells.iter().filter(|c| **c == CellState::Occupied).count();
        let elevation = map.climb_steps.then(|| {
            ElevationLayer::new(spec.len(), sim.max_climb_m, sim.max_slope_deg, spec.cell_m)
        });
        let mut m = Self {
            spec,
            cells,
            camera: Camera::from_sim(sim)?,
            cfg: map.clone(),
            agent_radius_m: sim.agent_radius_m,
            pixel_stride: DEFAULT_PIXEL_STRIDE,
            known,
            occupied,
            revision: 0,
            floor_z_m: 0.0,
            body_z_m: 0.0,
            elevation,
        };
        m.refresh_elevation();
        Ok(m)
    }

    /// An all-unknown map of the floor at height `floor_z_m`, the agent's feet at `body_z_m`.
    pub fn on_floor(
        map: &MapConfig,
        sim: &SimConfig,
        center_xy: [f64; 2],
        floor_z_m: f64,
        body_z_m: f64,
    ) -> Result<Self, GeometryError> {
        let mut m = Self::new(map, sim, center_xy)?;
        m.floor_z_m = floor_z_m;
        m.body_z_m = body_z_m;
        Ok(m)
    }

    /// Height of the floor this map is of, metres.
    pub fn floor_z_m(&self) -> f64 {
        self.floor_z_m
    }

    /// The agent's feet are at `z_m` now: depth integrates from its camera there.
    pub fn set_body_z(&mut self, z_m: f64) {
        self.body_z_m = z_m;
    }

    /// The camera's height above this map's floor.
    pub fn eye_height_m(&self) -> f64 {
        self.camera.height_m + (self.body_z_m - self.floor_z_m)
    }

    /// Climbable steps read as free (`map.climb_steps`).
    pub fn climbs_steps(&self) -> bool {
        self.elevation.is_some()
    }

    /// The lowest and highest return recorded at `xy` (NaN: none, or no elevation layer).
    pub fn heights_at(&self, xy: [f64; 2]) -> CellHeights {
        match (self.spec.cell_of(xy), &self.elevation) {
            (Some(c), Some(e)) => e.heights(self.spec.index(c)),
            _ => CellHeights {
                lo: f32::NAN,
                hi: f32::NAN,
            },
        }
    }

    /// How far above (positive) or below the map's floor the surfaces seen in `cells`
    /// (local cells) reach: the recorded height of the largest magnitude, 0 where nothing
    /// was hit. None without an elevation layer. A frontier up or down a staircase reads
    /// its last seen tread here.
    pub fn surface_rise_m(&self, cells: &[[usize; 2]]) -> Option<f64> {
        let e = self.elevation.as_ref()?;
        let extreme = cells
            .iter()
            .map(|c| e.heights(self.spec.index(*c)).hi)
            .filter(|h| h.is_finite())
            .fold(
                0.0f32,
                |best, h| if h.abs() > best.abs() { h } else { best },
            );
        Some(f64::from(extreme))
    }

    /// Where the staircases seen lead (see stair_ends.rs): ends `rise_m` or more from the
    /// floor, of at least `min_cells` cells, reached from the floor or from the agent's feet
    /// at `body_xy`. Empty without an elevation layer.
    pub fn stair_ends(&self, rise_m: f64, min_cells: usize, body_xy: [f64; 2]) -> Vec<StairEnd> {
        let body = self
            .spec
            .cell_of(body_xy)
            .map(|c| (self.spec.index(c), (self.body_z_m - self.floor_z_m) as f32));
        match &self.elevation {
            Some(e) => e.stair_ends(&self.spec, rise_m as f32, min_cells, body),
            None => Vec::new(),
        }
    }

    /// The cells as sensed, climbable steps still occupied.
    pub fn sensed_cells(&self) -> &[CellState] {
        &self.cells
    }

    fn refresh_elevation(&mut self) {
        if let Some(e) = &mut self.elevation {
            e.refresh(
                self.spec.width,
                self.spec.height,
                &self.cells,
                self.revision,
            );
        }
    }

    pub fn set_pixel_stride(&mut self, stride: u32) {
        self.pixel_stride = stride.max(1);
    }

    /// Every `pixel_stride`-th camera pixel in u and v is projected.
    pub fn pixel_stride(&self) -> u32 {
        self.pixel_stride
    }

    pub fn spec(&self) -> &GridSpec {
        &self.spec
    }

    pub fn config(&self) -> &MapConfig {
        &self.cfg
    }

    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    pub fn agent_radius_m(&self) -> f64 {
        self.agent_radius_m
    }

    /// The cells as planners read them: with `map.climb_steps`, climbable steps are free.
    pub fn cells(&self) -> &[CellState] {
        match &self.elevation {
            Some(e) => e.view(),
            None => &self.cells,
        }
    }

    /// Bumped on every change, so consumers can skip re-checks when nothing changed.
    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// Cells seen free or occupied.
    pub fn explored_cells(&self) -> usize {
        self.known
    }

    pub fn occupied_cells(&self) -> usize {
        self.occupied
    }

    pub fn state(&self, cell: [usize; 2]) -> CellState {
        self.cells()[self.spec.index(cell)]
    }

    /// State of a global cell; everything outside the map is unknown.
    pub fn state_global(&self, g: [i64; 2]) -> CellState {
        match self.spec.local_of_global(g) {
            Some(c) => self.cells()[self.spec.index(c)],
            None => CellState::Unknown,
        }
    }

    pub fn state_at(&self, xy: [f64; 2]) -> CellState {
        match self.spec.cell_of(xy) {
            Some(c) => self.state(c),
            None => CellState::Unknown,
        }
    }

    /// Grow (by whole blocks) until the box `[min, max]` lies inside the map.
    pub fn ensure_contains(&mut self, min: [f64; 2], max: [f64; 2]) -> Result<(), GeometryError> {
        for p in [min, max] {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(GeometryError::NonFinite { x: p[0], y: p[1] });
            }
        }
        let lo = self.spec.global_cell(min);
        let hi = self.spec.global_cell(max);
        let cur_lo = self.spec.origin;
        let cur_hi = [
            cur_lo[0] + self.spec.width as i64 - 1,
            cur_lo[1] + self.spec.height as i64 - 1,
        ];
        let block = GROW_BLOCK_CELLS as i64;
        // Saturating: a box far away (a huge depth range) must hit the cell cap below, not
        // wrap around into a bogus small grid.
        let grow = |need: i64| {
            if need > 0 {
                need.saturating_add(block - 1) / block * block
            } else {
                0
            }
        };
        let left = grow(cur_lo[0].saturating_sub(lo[0]));
        let down = grow(cur_lo[1].saturating_sub(lo[1]));
        let right = grow(hi[0].saturating_sub(cur_hi[0]));
        let up = grow(hi[1].saturating_sub(cur_hi[1]));
        if left == 0 && down == 0 && right == 0 && up == 0 {
            return Ok(());
        }
        let width = self
            .spec
            .width
            .saturating_add(left.saturating_add(right) as usize);
        let height = self
            .spec
            .height
            .saturating_add(down.saturating_add(up) as usize);
        let cells = width.saturating_mul(height);
        if cells > MAX_CELLS {
            return Err(GeometryError::MapTooLarge {
                cells,
                limit: MAX_CELLS,
            });
        }
        let spec = GridSpec::new(
            self.spec.cell_m,
            [cur_lo[0] - left, cur_lo[1] - down],
            width,
            height,
        )?;
        let mut data = vec![CellState::Unknown; spec.len()];
        for row in 0..self.spec.height {
            let src = &self.cells[row * self.spec.width..(row + 1) * self.spec.width];
            let start = (row + down as usize) * width + left as usize;
            data[start..start + self.spec.width].copy_from_slice(src);
        }
        if let Some(e) = &mut self.elevation {
            e.grow(
                self.spec.width,
                width,
                spec.len(),
                left as usize,
                down as usize,
            );
        }
        self.spec = spec;
        self.cells = data;
        self.revision += 1;
        self.refresh_elevation();
        Ok(())
    }

    fn set_global(&mut self, g: [i64; 2], state: CellState) -> bool {
        let Some(c) = self.spec.local_of_global(g) else {
            return false;
        };
        let i = self.spec.index(c);
        let old = self.cells[i];
        if old == state {
            return false;
        }
        if old == CellState::Unknown {
            self.known += 1;
        }
        if old == CellState::Occupied {
            self.occupied -= 1;
        }
        if state == CellState::Occupied {
            self.occupied += 1;
        }
        self.cells[i] = state;
        true
    }

    /// Mark a world point occupied (e.g. where the executor bumped into something).
    pub fn mark_occupied(&mut self, xy: [f64; 2]) -> Result<(), GeometryError> {
        self.ensure_contains(xy, xy)?;
        let g = self.spec.global_cell(xy);
        if self.set_global(g, CellState::Occupied) {
            self.revision += 1;
        }
        self.refresh_elevation();
        Ok(())
    }

    /// The agent stands here, so these cells are free whatever the sensor said.
    pub fn clear_footprint(&mut self, pose: Pose2) -> Result<(), GeometryError> {
        let r = self.agent_radius_m;
        let (x, y) = (pose.x_m, pose.y_m);
        self.ensure_contains([x - r, y - r], [x + r, y + r])?;
        let lo = self.spec.global_cell([x - r, y - r]);
        let hi = self.spec.global_cell([x + r, y + r]);
        let mut changed = false;
        for gy in lo[1]..=hi[1] {
            for gx in lo[0]..=hi[0] {
                let cx = (gx as f64 + 0.5) * self.spec.cell_m;
                let cy = (gy as f64 + 0.5) * self.spec.cell_m;
                if (cx - x).hypot(cy - y) <= r {
                    changed |= self.set_global([gx, gy], CellState::Free);
                    // The agent stands there: a surface at its feet (the chain of climbable
                    // steps starts from it, on a tread as on the floor).
                    if let (Some(e), Some(c)) =
                        (&mut self.elevation, self.spec.local_of_global([gx, gy]))
                    {
                        e.record(self.spec.index(c), (self.body_z_m - self.floor_z_m) as f32);
                        changed = true;
                    }
                }
            }
        }
        if changed {
            self.revision += 1;
        }
        self.refresh_elevation();
        Ok(())
    }

    /// Integrate an observation: its frame from the camera pose, then the agent footprint.
    pub fn integrate_observation(
        &mut self,
        obs: &Observation,
    ) -> Result<IntegrateStats, GeometryError> {
        let stats = self.integrate(&obs.frame, obs.camera_pose)?;
        self.clear_footprint(obs.agent_pose)?;
        Ok(stats)
    }

    /// Integrate a navigation frame (reduced depth) from the camera pose, then the agent
    /// footprint. Same map as integrating the full frame when `scale` is the pixel stride.
    pub fn integrate_navigation(
        &mut self,
        frame: &DepthFrame,
        camera_pose: Pose2,
        agent_pose: Pose2,
    ) -> Result<IntegrateStats, GeometryError> {
        let stats = self.integrate_depth(frame, camera_pose)?;
        self.clear_footprint(agent_pose)?;
        Ok(stats)
    }

    /// Project a depth frame taken from `camera_pose` into the map.
    pub fn integrate(
        &mut self,
        frame: &Frame,
        camera_pose: Pose2,
    ) -> Result<IntegrateStats, GeometryError> {
        self.integrate_samples(
            &DepthSamples {
                width: frame.width,
                height: frame.height,
                scale: 1,
                depth_m: &frame.depth_m,
            },
            camera_pose,
        )
    }

    /// Project a reduced depth frame: its pixel (i, j) is camera pixel (scale i, scale j),
    /// so the pixel stride must be a multiple of the scale.
    pub fn integrate_depth(
        &mut self,
        frame: &DepthFrame,
        camera_pose: Pose2,
    ) -> Result<IntegrateStats, GeometryError> {
        self.integrate_samples(
            &DepthSamples {
                width: frame.width,
                height: frame.height,
                scale: frame.scale,
                depth_m: &frame.depth_m,
            },
            camera_pose,
        )
    }

    fn integrate_samples(
        &mut self,
        frame: &DepthSamples<'_>,
        camera_pose: Pose2,
    ) -> Result<IntegrateStats, GeometryError> {
        let (w, h) = (frame.width, frame.height);
        if frame.depth_m.len() != (w as usize) * (h as usize) {
            return Err(GeometryError::FrameShape {
                width: w,
                height: h,
                depth_len: frame.depth_m.len(),
            });
        }
        let scale = frame.scale;
        if scale == 0
            || w.saturating_mul(scale) != self.camera.width
            || h.saturating_mul(scale) != self.camera.height
            || !self.pixel_stride.is_multiple_of(scale)
        {
            return Err(GeometryError::FrameCameraMismatch {
                frame_w: w,
                frame_h: h,
                camera_w: self.camera.width,
                camera_h: self.camera.height,
            });
        }
        if !(camera_pose.x_m.is_finite()
            && camera_pose.y_m.is_finite()
            && camera_pose.yaw_rad.is_finite())
        {
            return Err(GeometryError::NonFinite {
                x: camera_pose.x_m,
                y: camera_pose.y_m,
            });
        }
        let (rays, skipped) = self.trace_rays(frame, camera_pose);
        let mut stats = IntegrateStats {
            rays: rays.len(),
            skipped_invalid: skipped,
            ..Default::default()
        };
        let cell = self.spec.cell_m;
        // The widest pixel reaches sqrt(1 + (cx/fx)^2) times the z-depth horizontally.
        let r =
            self.camera.depth_max_m * (1.0f64).hypot(self.camera.cx / self.camera.fx) + 2.0 * cell;
        let (cx, cy) = (camera_pose.x_m, camera_pose.y_m);
        self.ensure_contains([cx - r, cy - r], [cx + r, cy + r])?;
        let start = self.spec.global_cell([cx, cy]);
        let known_before = self.known;
        let mut changed = false;
        // With the camera level, every pixel of an image column lies on one horizontal
        // bearing: the column's farthest ray carves the free space of all of them, so one
        // line is traced per column instead of one per pixel.
        let mut farthest: Vec<Option<&Ray>> = vec![None; self.camera.width as usize];
        let reach2 = |r: &Ray| {
            let (dx, dy) = (r.end[0] - start[0], r.end[1] - start[1]);
            dx * dx + dy * dy
        };
        for ray in &rays {
            let slot = &mut farthest[ray.column as usize];
            let better = match slot {
                None => true,
                Some(best) => {
                    let (a, b) = (reach2(ray), reach2(best));
                    a > b || (a == b && ray.end_free && !best.end_free)
                }
            };
            if better {
                *slot = Some(ray);
            }
        }
        for ray in farthest.into_iter().flatten() {
            let end = ray.end;
            bresenham(start, end, |g| {
                if g != end || ray.end_free {
                    let Some(c) = self.spec.local_of_global(g) else {
                        return false;
                    };
                    let i = self.spec.index(c);
                    if self.cells[i] == CellState::Unknown {
                        self.cells[i] = CellState::Free;
                        self.known += 1;
                        changed = true;
                    }
                }
                true
            });
        }
        // Hits after all free traces: within a frame, an obstacle outranks a grazing ray.
        for ray in rays.iter().filter(|r| r.hit) {
            stats.obstacle_hits += 1;
            changed |= self.set_global(ray.end, CellState::Occupied);
        }
        if let Some(e) = &mut self.elevation {
            for ray in rays.iter().filter(|r| !r.z.is_nan()) {
                if let Some(c) = self.spec.local_of_global(ray.end) {
                    e.record(self.spec.index(c), ray.z);
                    changed = true;
                }
            }
        }
        stats.newly_known = self.known - known_before;
        if changed {
            self.revision += 1;
        }
        self.refresh_elevation();
        Ok(stats)
    }

    /// Classify the subsampled pixels into rays (global cells). Invalid depths are skipped.
    /// `u` and `v` are camera pixels; a reduced frame holds every `scale`-th of them.
    fn trace_rays(&self, frame: &DepthSamples<'_>, pose: Pose2) -> (Vec<Ray>, usize) {
        let cam = &self.camera;
        let (s, c) = pose.yaw_rad.sin_cos();
        let (fwd, right) = ([c, s], [s, -c]);
        // Adding 0 for a map of the floor the agent stands on keeps the height exact.
        let h0 = cam.height_m + (self.body_z_m - self.floor_z_m);
        let (zmin, zmax) = (
            self.cfg.obstacle_min_height_m,
            self.cfg.obstacle_max_height_m,
        );
        let cell = self.spec.cell_m;
        let global = |x: f64, y: f64| [(x / cell).floor() as i64, (y / cell).floor() as i64];
        let stride = self.pixel_stride as usize;
        let scale = frame.scale as usize;
        let step = stride / scale;
        let fw = frame.width as usize;
        let mut rays = Vec::with_capacity(
            (cam.width as usize / stride + 1) * (cam.height as usize / stride + 1),
        );
        let mut skipped = 0;
        for j in (0..frame.height as usize).step_by(step) {
            let v = j * scale;
            let yc_per_d = (v as f64 - cam.cy) / cam.fy;
            let row = &frame.depth_m[j * fw..(j + 1) * fw];
            for i in (0..fw).step_by(step) {
                let u = i * scale;
                let raw = row[i] as f64;
                if !raw.is_finite() || raw <= 0.0 {
                    skipped += 1;
                    continue;
                }
                let d = raw.clamp(cam.depth_min_m, cam.depth_max_m);
                // Within float32 rounding of the range limit means "no return".
                let no_return = d >= cam.depth_max_m - 1e-3;
                let xc = (u as f64 - cam.cx) / cam.fx * d;
                let z = h0 - yc_per_d * d;
                // Fraction of the ray along which it stays inside the obstacle band: only
                // there does "nothing was hit" say the cell is free at obstacle heights.
                let in_band = if z > zmax {
                    ((zmax - h0) / (z - h0)).clamp(0.0, 1.0)
                } else if z < zmin && no_return {
                    ((h0 - zmin) / (h0 - z)).clamp(0.0, 1.0)
                } else {
                    1.0
                };
                let (hit, end_free, t) = if no_return {
                    (false, in_band >= 1.0, in_band)
                } else if z < zmin {
                    (false, true, 1.0)
                } else if z <= zmax {
                    (true, false, 1.0)
                } else {
                    (false, false, in_band)
                };
                let ex = pose.x_m + t * (d * fwd[0] + xc * right[0]);
                let ey = pose.y_m + t * (d * fwd[1] + xc * right[1]);
                rays.push(Ray {
                    column: u as u32,
                    end: global(ex, ey),
                    end_free,
                    hit,
                    z: if no_return || z > zmax {
                        f32::NAN
                    } else {
                        z as f32
                    },
                });
            }
        }
        (rays, skipped)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::testworld::{BoxWorld, render_depth};

    fn map_at(center: [f64; 2]) -> AgentMap {
        AgentMap::new(&MapConfig::default(), &SimConfig::default(), center).unwrap()
    }

    #[test]
    fn a_box_beyond_any_size_is_refused_not_a_panic() {
        // A depth range of 1e308 m asks for such a box on the first frame; the cell
        // arithmetic used to wrap around and index past the grid.
        let mut m = map_at([1.0, 2.5]);
        let err = m.ensure_contains([-1e300, -1e300], [1e300, 1e300]);
        assert!(
            matches!(err, Err(GeometryError::MapTooLarge { .. })),
            "{err:?}"
        );
        let far = m.ensure_contains([1e15, 0.0], [1e15 + 1.0, 1.0]);
        assert!(
            matches!(far, Err(GeometryError::MapTooLarge { .. })),
            "{far:?}"
        );
        assert_eq!(m.spec().len(), 400 * 400, "the map is unchanged");
    }

    #[test]
    fn wall_ahead_becomes_occupied_and_the_gap_free() {
        // A wall 2 m ahead (x = 2.0 .. 2.1), the agent at the origin looking along +x.
        let world = BoxWorld::new(0.05, [-3.0, -3.0], [6.0, 6.0]).with_box([2.0, -3.0], [2.1, 3.0]);
        let pose = Pose2::new(0.0, 0.0, 0.0);
        let frame = render_depth(
            &world,
            &Camera::from_sim(&SimConfig::default()).unwrap(),
            pose,
        );
        let mut m = map_at([0.0, 0.0]);
        let stats = m.integrate(&frame, pose).unwrap();
        assert!(stats.obstacle_hits > 0 && stats.newly_known > 0);
        assert_eq!(m.state_at([2.02, 0.0]), CellState::Occupied);
        assert_eq!(m.state_at([1.0, 0.0]), CellState::Free);
        assert_eq!(m.state_at([1.9, 0.5]), CellState::Free);
        // Behind the wall and behind the camera nothing is known.
        assert_eq!(m.state_at([2.6, 0.0]), CellState::Unknown);
        assert_eq!(m.state_at([-1.0, 0.0]), CellState::Unknown);
        // Outside the horizontal field of view (39.5 deg half angle) stays unknown.
        assert_eq!(m.state_at([1.0, 1.5]), CellState::Unknown);
    }

    #[test]
    fn no_return_clears_to_range_without_obstacles() {
        let world = BoxWorld::new(0.05, [-10.0, -10.0], [10.0, 10.0]);
        let pose = Pose2::new(0.0, 0.0, std::f64::consts::FRAC_PI_2);
        let frame = render_depth(
            &world,
            &Camera::from_sim(&SimConfig::default()).unwrap(),
            pose,
        );
        let mut m = map_at([0.0, 0.0]);
        m.integrate(&frame, pose).unwrap();
        assert_eq!(m.occupied_cells(), 0);
        assert_eq!(m.state_at([0.0, 4.9]), CellState::Free);
        assert_eq!(m.state_at([0.0, 5.3]), CellState::Unknown);
    }

    #[test]
    fn low_and_high_returns_are_not_obstacles() {
        let sim = SimConfig::default();
        let cam = Camera::from_sim(&sim).unwrap();
        let mut m = map_at([0.0, 0.0]);
        let pose = Pose2::new(0.0, 0.0, 0.0);
        // A synthetic frame: every pixel returns 2 m. Rows near the bottom are below 0.1 m
        // (floor) and near the top above 1.8 m only if far enough; at 2 m the image spans
        // heights 0.88 +- 1.24 m, so the top rows are above the band and the bottom ones below.
        let frame = Frame {
            width: sim.image_width,
            height: sim.image_height,
            rgb: vec![],
            depth_m: vec![2.0; (sim.image_width * sim.image_height) as usize],
            seg: vec![],
        };
        m.integrate(&frame, pose).unwrap();
        let p_top = cam.pixel_to_world(320.0, 0.0, 2.0, pose);
        let p_mid = cam.pixel_to_world(320.0, 240.0, 2.0, pose);
        assert!(p_top.z > 1.8);
        assert_eq!(m.state_at([p_mid.x, p_mid.y]), CellState::Occupied);
        assert!(m.occupied_cells() > 0);
    }

    #[test]
    fn bad_frames_are_errors() {
        let mut m = map_at([0.0, 0.0]);
        let f = Frame {
            width: 640,
            height: 480,
            rgb: vec![],
            depth_m: vec![1.0; 10],
            seg: vec![],
        };
        assert!(matches!(
            m.integrate(&f, Pose2::default()),
            Err(GeometryError::FrameShape { .. })
        ));
        let f = Frame {
            width: 64,
            height: 48,
            rgb: vec![],
            depth_m: vec![1.0; 64 * 48],
            seg: vec![],
        };
        assert!(matches!(
            m.integrate(&f, Pose2::default()),
            Err(GeometryError::FrameCameraMismatch { .. })
        ));
        let mut f = Frame {
            width: 640,
            height: 480,
            rgb: vec![],
            depth_m: vec![f32::NAN; 640 * 480],
            seg: vec![],
        };
        let stats = m.integrate(&f, Pose2::default()).unwrap();
        assert_eq!(stats.rays, 0);
        f.depth_m = vec![1.0; 640 * 480];
        assert!(
            m.integrate(
                &f,
                Pose2 {
                    x_m: f64::NAN,
                    y_m: 0.0,
                    yaw_rad: 0.0
                }
            )
            .is_err()
        );
    }

    #[test]
    fn growing_keeps_cells_in_place() {
        let mut m = map_at([0.0, 0.0]);
        m.mark_occupied([1.23, -4.56]).unwrap();
        let before = *m.spec();
        assert_eq!(before.width, 400);
        m.mark_occupied([30.0, 25.0]).unwrap();
        assert!(m.spec().len() > before.len());
        assert_eq!((m.spec().width - before.width) % GROW_BLOCK_CELLS, 0);
        assert_eq!(m.spec().origin, before.origin);
        assert_eq!(m.state_at([1.23, -4.56]), CellState::Occupied);
        assert_eq!(m.state_at([30.0, 25.0]), CellState::Occupied);
        assert_eq!(m.occupied_cells(), 2);
        assert_eq!(m.explored_cells(), 2);
        assert!(matches!(
            m.mark_occupied([1e9, 0.0]),
            Err(GeometryError::MapTooLarge { .. })
        ));
    }

    #[test]
    fn footprint_is_cleared() {
        let mut m = map_at([0.0, 0.0]);
        m.mark_occupied([0.02, 0.02]).unwrap();
        m.clear_footprint(Pose2::new(0.0, 0.0, 0.0)).unwrap();
        assert_eq!(m.state_at([0.02, 0.02]), CellState::Free);
        assert_eq!(m.occupied_cells(), 0);
        assert!(m.explored_cells() >= 12);
    }

    #[test]
    fn observation_integration_matches_ground_truth_room() {
        // A 4x3 m room seen from its centre in four headings: the walls seen are occupied
        // and nothing inside the room (away from the walls) is marked occupied.
        let world = BoxWorld::room([0.0, 0.0], [4.0, 3.0], 0.1);
        let cam = Camera::from_sim(&SimConfig::default()).unwrap();
        let mut m = map_at([2.0, 1.5]);
        for k in 0..4 {
            let pose = Pose2::new(2.0, 1.5, k as f64 * std::f64::consts::FRAC_PI_2);
            m.integrate(&render_depth(&world, &cam, pose), pose)
                .unwrap();
        }
        let spec = *m.spec();
        let mut false_obstacles = 0;
        let mut wall_hits = 0;
        for i in 0..spec.len() {
            let c = spec.cell_at(i);
            let xy = spec.center(c);
            if m.state(c) == CellState::Occupied {
                if world.occupied_near(xy, 0.06) {
                    wall_hits += 1;
                } else {
                    false_obstacles += 1;
                }
            }
        }
        assert_eq!(false_obstacles, 0);
        assert!(wall_hits > 100, "{wall_hits}");
        assert_eq!(m.state_at([1.0, 1.0]), CellState::Free);
    }
}
