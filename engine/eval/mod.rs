//! eval subsystem: metrics, the evaluation oracle (ground truth) and scenario expectations.

mod expect;
pub mod metrics;
mod oracle;

pub use expect::{check_expectations, read_events};
pub use metrics::metrics_file_json;
pub use oracle::Oracle;
