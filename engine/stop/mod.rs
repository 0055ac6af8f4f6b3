//! Evidence-based termination: F_stop = F_semantic AND F_geometric AND F_progress.
//! Pure decision logic over measurements, so every rule is unit-tested without a world.

mod checks;

pub use checks::{GeometricMode, StopChecks, StopInputs, evaluate_stop};
