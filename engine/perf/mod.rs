//! Speed benchmarks behind `harnessvln bench`: ST-graph consolidation and retrieval at scale,
//! and our fast marching against scikit-fmm. Kept out of the subsystems they measure.

pub mod fmm;
pub mod retrieval;

pub use fmm::{
    BENCH_CELL_M, BenchError, DEFAULT_REPS, FmmBenchReport, R0_CELLS, bench_grid, run_fmm_bench,
    run_fmm_bench_with,
};
