//! eval subsystem: metrics (and, later, the episode runner and generator).

pub mod metrics;
