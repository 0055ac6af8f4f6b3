//! eval subsystem: metrics, the evaluation oracle (ground truth) and scenario expectations;
//! procedural benchmark generation, suite evaluation at scale (worker processes, shards,
//! resume, merge), summaries and the paper's tables, failure taxonomy, ablations and
//! step-budget rescoring.

mod expect;
pub mod metrics;
mod oracle;

mod ablate;
mod catalog;
mod episodes;
mod error;
mod gen_spec;
mod generator;
pub mod grid;
mod house;
mod merge;
mod provenance;
pub mod record;
mod rescore;
mod rng;
mod runner;
mod suite;
pub mod summary;
pub mod tables;
pub mod taxonomy;

pub use expect::{check_expectations, read_events};
pub use metrics::metrics_file_json;
pub use oracle::Oracle;

pub use ablate::{AblationOutcome, VARIANTS, run_ablation};
pub use error::EvalError;
pub use generator::{GenerateReport, GeneratedEpisode, generate};
pub use merge::{MergeOutcome, merge, read_results};
pub use provenance::Provenance;
pub use record::{EpisodeRecord, METRICS_FILE};
pub use rescore::{RescoreReport, rescore};
pub use runner::{
    DEFAULT_EPISODE_TIMEOUT, EvalOptions, EvalOutcome, RESULTS_FILE, RunOverrides, RunnerCommand,
    SUMMARY_FILE, run_eval,
};
pub use suite::{Shard, Suite, SuiteEntry};
pub use summary::EvalSummary;
pub use taxonomy::Category;
