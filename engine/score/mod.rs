//! Scoring an episode: the ground-truth oracle (goals, geodesic distances on the true map,
//! reference paths), the VLN-CE / habitat metrics, and scenario expectations. Ground truth
//! enters here and goes only to evaluation; the agent never holds any of it.

mod expect;
mod goal_field;
pub mod metrics;
mod oracle;
pub mod protocol;
mod span_goal_field;
#[cfg(test)]
mod span_goal_field_tests;

pub use expect::{check_expectations, read_events};
pub use metrics::metrics_file_json;
pub use oracle::{EpisodeTrace, Oracle};
