//! Speed benchmarks behind `harnessvln bench`: ST-graph consolidation and retrieval at scale,
//! our fast marching against scikit-fmm, the renderers by frame kind and scene meshes by size,
//! the real detector against the sensor model (and the `calibrated` profile fitted from it).
//! Kept out of the subsystems they measure.

pub mod detector;
pub mod fmm;
pub mod render;
pub mod render_mesh;
pub mod retrieval;

pub use fmm::{
    BENCH_CELL_M, BenchError, DEFAULT_REPS, FmmBenchReport, R0_CELLS, bench_grid, run_fmm_bench,
    run_fmm_bench_with,
};
