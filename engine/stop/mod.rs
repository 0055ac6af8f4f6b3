//! Evidence-based termination: F_stop = F_semantic AND F_geometric AND F_progress.
//! Pure decision logic over measurements, so every rule is unit-tested without a world.

mod checks;
mod route_progress;

pub use checks::{GeometricMode, StopChecks, StopInputs, evaluate_stop};
pub use route_progress::route_progress;
