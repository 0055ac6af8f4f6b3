//! Release timings for the geometry subsystem:
//! `cargo run --release --example geometry_bench [size] [reps]`.
//! Prints the FMM comparison with scikit-fmm and the cost of integrating one 640x480 frame.

use std::time::Instant;

use harnessvln::geometry::AgentMap;
use harnessvln::perf::run_fmm_bench_with;
use harnessvln::state::{Frame, MapConfig, Pose2, SimConfig};

fn main() -> anyhow::Result<()> {
    let mut args = std::env::args().skip(1);
    let size: usize = args.next().map(|s| s.parse()).transpose()?.unwrap_or(400);
    let reps: usize = args.next().map(|s| s.parse()).transpose()?.unwrap_or(5);
    let report = run_fmm_bench_with(size, reps)?;
    println!("{report}");

    // A wall 3 m ahead across the whole view above a floor: every ray returns.
    let sim = SimConfig::default();
    let (w, h) = (sim.image_width as usize, sim.image_height as usize);
    let f = (w as f64 / 2.0) / (sim.hfov_deg.to_radians() / 2.0).tan();
    let mut depth = vec![0.0f32; w * h];
    for v in 0..h {
        let b = (v as f64 - h as f64 / 2.0) / f;
        let floor = if b > 0.0 {
            sim.sensor_height_m / b
        } else {
            f64::INFINITY
        };
        for u in 0..w {
            depth[v * w + u] = floor.min(3.0).clamp(sim.depth_min_m, sim.depth_max_m) as f32;
        }
    }
    let frame = Frame {
        width: sim.image_width,
        height: sim.image_height,
        rgb: vec![],
        depth_m: depth,
        seg: vec![],
    };
    let mut map = AgentMap::new(&MapConfig::default(), &sim, [0.0, 0.0])?;
    let n = 36;
    let t0 = Instant::now();
    for k in 0..n {
        let pose = Pose2::new(0.1 * k as f64, 0.0, k as f64 * 10f64.to_radians());
        map.integrate(&frame, pose)?;
    }
    let per_frame_ms = t0.elapsed().as_secs_f64() * 1e3 / n as f64;
    println!(
        "occupancy integrate: {per_frame_ms:.2} ms per 640x480 frame (stride {}), {} explored cells, {} occupied",
        harnessvln::geometry::DEFAULT_PIXEL_STRIDE,
        map.explored_cells(),
        map.occupied_cells()
    );
    Ok(())
}
