//! `harnessvln bench fmm`: our FMM against scikit-fmm on the same obstacle grid.
//!
//! Both solve the unit-speed eikonal equation with second-order upwind differences
//! (`skfmm.distance(..., order=2)`, matching our solver's order). scikit-fmm measures distance
//! to the zero level set of `phi`, so the source is given to it as a circle of radius
//! `R0_CELLS` around the source point (`phi = |x - s| - r0`) and `r0` is added back; our
//! solver starts from the source cell itself. Obstacles are masked cells in scikit-fmm and
//! zero-speed cells in ours. Only the `skfmm.distance` call is timed, inside Python, with
//! `time.perf_counter`, over the same number of repetitions as ours.

use std::ffi::CString;
use std::fmt;
use std::time::Instant;

use pyo3::prelude::*;
use pyo3::types::PyBytes;
use serde::Serialize;

use crate::geometry::{FmmOrder, GeometryError, fast_march};
use crate::python::{ensure_initialized, py_error};
use crate::state::SensorError;

/// Grid pitch of the benchmark, metres (the map resolution).
pub const BENCH_CELL_M: f64 = 0.05;
/// Radius of the level-set circle that stands in for the point source in scikit-fmm.
pub const R0_CELLS: f64 = 2.5;
pub const DEFAULT_REPS: usize = 5;

#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    #[error("benchmark grid size must be at least 20 cells, got {0}")]
    InvalidSize(usize),
    #[error("repetitions must be at least 1")]
    InvalidReps,
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// The traceback already ends with the exception, so it is not also a `source()`.
    #[error("scikit-fmm run failed: {}", .0.traceback)]
    Python(SensorError),
    #[error("scikit-fmm returned {got} values for a {size}x{size} grid")]
    Shape { size: usize, got: usize },
}

impl From<SensorError> for BenchError {
    fn from(e: SensorError) -> Self {
        BenchError::Python(e)
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct FmmBenchReport {
    pub size: usize,
    pub reps: usize,
    pub cell_m: f64,
    pub obstacle_cells: usize,
    pub ours_ms_median: f64,
    pub ours_ms_min: f64,
    pub skfmm_ms_median: f64,
    pub skfmm_ms_min: f64,
    /// scikit-fmm median time / ours.
    pub speedup: f64,
    pub skfmm_order: u8,
    pub skfmm_version: String,
    /// Cells reachable in both fields.
    pub compared_cells: usize,
    /// Cells reachable in one field but not the other.
    pub reach_mismatch: usize,
    pub max_abs_diff_m: f64,
    pub mean_abs_diff_m: f64,
}

impl FmmBenchReport {
    pub fn max_abs_diff_cells(&self) -> f64 {
        self.max_abs_diff_m / self.cell_m
    }
}

impl fmt::Display for FmmBenchReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "FMM benchmark: {0}x{0} cells at {1} m, {2} obstacle cells, {3} repetitions",
            self.size, self.cell_m, self.obstacle_cells, self.reps
        )?;
        writeln!(
            f,
            "  harnessvln fmm (order 2): median {:.2} ms, min {:.2} ms",
            self.ours_ms_median, self.ours_ms_min
        )?;
        writeln!(
            f,
            "  scikit-fmm {} (order {}): median {:.2} ms, min {:.2} ms",
            self.skfmm_version, self.skfmm_order, self.skfmm_ms_median, self.skfmm_ms_min
        )?;
        writeln!(f, "  ratio skfmm/ours: {:.2}x", self.speedup)?;
        write!(
            f,
            "  fields over {} reachable cells: max |diff| {:.4} m ({:.2} cells), mean {:.4} m, reachability mismatches {}",
            self.compared_cells,
            self.max_abs_diff_m,
            self.max_abs_diff_cells(),
            self.mean_abs_diff_m,
            self.reach_mismatch
        )
    }
}

/// The deterministic benchmark world: walls with doorways and a scatter of boxes, the source
/// near the lower-left corner with a clear neighbourhood. Returns (traversable, source cell).
pub fn bench_grid(size: usize) -> (Vec<bool>, [usize; 2]) {
    let mut free = vec![true; size * size];
    let mut block = |c0: usize, r0: usize, c1: usize, r1: usize| {
        for r in r0.min(size)..r1.min(size) {
            for c in c0.min(size)..c1.min(size) {
                free[r * size + c] = false;
            }
        }
    };
    let s = size;
    // Two walls across the grid, each with a doorway, so fields wrap around corners.
    block(s * 3 / 10, 0, s * 3 / 10 + 2, s * 7 / 10);
    block(s * 3 / 10, s * 8 / 10, s * 3 / 10 + 2, s);
    block(s * 6 / 10, s * 3 / 10, s * 6 / 10 + 2, s);
    block(s * 6 / 10, 0, s * 6 / 10 + 2, s * 2 / 10);
    // Boxes from a fixed linear congruential sequence.
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = |m: usize| {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((state >> 33) as usize) % m.max(1)
    };
    for _ in 0..(s * s / 4000).max(3) {
        let (c, r) = (next(s), next(s));
        let (w, h) = (2 + next(s / 20 + 1), 2 + next(s / 20 + 1));
        block(c, r, c + w, r + h);
    }
    let src = [s / 10, s / 10];
    for r in src[1].saturating_sub(6)..(src[1] + 7).min(s) {
        for c in src[0].saturating_sub(6)..(src[0] + 7).min(s) {
            free[r * s + c] = true;
        }
    }
    (free, src)
}

pub fn run_fmm_bench(size: usize) -> Result<FmmBenchReport, BenchError> {
    run_fmm_bench_with(size, DEFAULT_REPS)
}

pub fn run_fmm_bench_with(size: usize, reps: usize) -> Result<FmmBenchReport, BenchError> {
    if size < 20 {
        return Err(BenchError::InvalidSize(size));
    }
    if reps == 0 {
        return Err(BenchError::InvalidReps);
    }
    let h = BENCH_CELL_M;
    let (free, src) = bench_grid(size);
    let speed: Vec<f64> = free.iter().map(|&f| if f { 1.0 } else { 0.0 }).collect();
    let source = [src[1] * size + src[0]];
    let mut ours_ms = Vec::with_capacity(reps);
    let mut ours = Vec::new();
    for _ in 0..reps {
        let t0 = Instant::now();
        ours = fast_march(size, size, h, &speed, &source, FmmOrder::Second)?;
        ours_ms.push(t0.elapsed().as_secs_f64() * 1e3);
    }
    // Level-set input for scikit-fmm (row-major, row = y, like ours).
    let r0 = R0_CELLS * h;
    let centre = [(src[0] as f64 + 0.5) * h, (src[1] as f64 + 0.5) * h];
    let mut phi = Vec::with_capacity(size * size * 8);
    let mut mask = Vec::with_capacity(size * size);
    for (i, &is_free) in free.iter().enumerate() {
        let p = [((i % size) as f64 + 0.5) * h, ((i / size) as f64 + 0.5) * h];
        let v = (p[0] - centre[0]).hypot(p[1] - centre[1]) - r0;
        phi.extend_from_slice(&v.to_ne_bytes());
        mask.push(u8::from(!is_free));
    }
    let (sk_s, sk_field, version) = run_skfmm(&phi, &mask, size, h, reps)?;
    if sk_field.len() != size * size {
        return Err(BenchError::Shape {
            size,
            got: sk_field.len(),
        });
    }
    let (mut compared, mut mismatch, mut max_diff, mut sum_diff) = (0usize, 0usize, 0.0f64, 0.0f64);
    for (a, b) in ours.iter().zip(&sk_field) {
        match (a.is_finite(), b.is_finite()) {
            (true, true) => {
                let d = (a - (b + r0)).abs();
                compared += 1;
                sum_diff += d;
                max_diff = max_diff.max(d);
            }
            (false, false) => {}
            _ => mismatch += 1,
        }
    }
    let ours_med = median(&mut ours_ms.clone());
    let sk_ms: Vec<f64> = sk_s.iter().map(|s| s * 1e3).collect();
    let sk_med = median(&mut sk_ms.clone());
    Ok(FmmBenchReport {
        size,
        reps,
        cell_m: h,
        obstacle_cells: free.iter().filter(|f| !**f).count(),
        ours_ms_median: ours_med,
        ours_ms_min: ours_ms.iter().copied().fold(f64::INFINITY, f64::min),
        skfmm_ms_median: sk_med,
        skfmm_ms_min: sk_ms.iter().copied().fold(f64::INFINITY, f64::min),
        speedup: sk_med / ours_med,
        skfmm_order: 2,
        skfmm_version: version,
        compared_cells: compared,
        reach_mismatch: mismatch,
        max_abs_diff_m: max_diff,
        mean_abs_diff_m: if compared > 0 {
            sum_diff / compared as f64
        } else {
            0.0
        },
    })
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        return f64::NAN;
    }
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

const SKFMM_RUNNER: &str = r#"
import time
import numpy as np
import skfmm

def run(phi_bytes, mask_bytes, size, dx, reps):
    phi = np.frombuffer(phi_bytes, dtype=np.float64).reshape(size, size).copy()
    mask = np.frombuffer(mask_bytes, dtype=np.uint8).reshape(size, size).astype(bool)
    phi = np.ma.MaskedArray(phi, mask)
    times = []
    d = None
    for _ in range(reps):
        t0 = time.perf_counter()
        d = skfmm.distance(phi, dx=dx, order=2)
        times.append(time.perf_counter() - t0)
    # Masked (obstacle or unreached) cells become NaN.
    out = np.ma.filled(np.ma.asarray(d).astype(np.float64), np.nan)
    return times, out.tobytes(), str(skfmm.__version__)
"#;

fn run_skfmm(
    phi: &[u8],
    mask: &[u8],
    size: usize,
    dx: f64,
    reps: usize,
) -> Result<(Vec<f64>, Vec<f64>, String), SensorError> {
    ensure_initialized()?;
    Python::attach(|py| {
        let inner = || -> PyResult<(Vec<f64>, Vec<f64>, String)> {
            let code = CString::new(SKFMM_RUNNER)
                .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
            let module = PyModule::from_code(
                py,
                &code,
                c"harnessvln_bench_fmm.py",
                c"harnessvln_bench_fmm",
            )?;
            let result = module.getattr("run")?.call1((
                PyBytes::new(py, phi),
                PyBytes::new(py, mask),
                size,
                dx,
                reps,
            ))?;
            let (times, field, version): (Vec<f64>, Vec<u8>, String) = result.extract()?;
            let values = field
                .chunks_exact(8)
                .map(|c| f64::from_ne_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]]))
                .collect();
            Ok((times, values, version))
        };
        inner().map_err(|e| py_error(py, e))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_run_agrees_with_scikit_fmm_within_a_cell() {
        let report = run_fmm_bench_with(60, 2).unwrap();
        assert!(report.compared_cells > 60 * 60 / 2, "{report}");
        assert!(report.max_abs_diff_m < BENCH_CELL_M, "{report}");
        assert!(report.ours_ms_median > 0.0 && report.skfmm_ms_median > 0.0);
        assert!(report.obstacle_cells > 0);
    }

    #[test]
    fn bad_sizes_are_errors() {
        assert!(matches!(run_fmm_bench(5), Err(BenchError::InvalidSize(5))));
        assert!(matches!(
            run_fmm_bench_with(60, 0),
            Err(BenchError::InvalidReps)
        ));
    }

    #[test]
    fn the_grid_is_deterministic_and_the_source_is_clear() {
        let (a, s) = bench_grid(400);
        let (b, _) = bench_grid(400);
        assert_eq!(a, b);
        assert!(a[s[1] * 400 + s[0]]);
        assert!(a.iter().filter(|f| !**f).count() > 1000);
    }
}
