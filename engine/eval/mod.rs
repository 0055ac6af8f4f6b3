//! Evaluation at scale: suites, worker processes, shards, resume, merge, summaries and the
//! paper's tables, failure taxonomy, ablations, step-budget rescoring and each episode's
//! SR/OSR at step budgets. Episodes are run by `harnessvln run` children; scoring lives in
//! `score`, generation in `bench`; 95 % intervals and the paired test in `uncertainty`.

mod ablate;
mod at_budgets;
pub mod compare;
pub mod divergence;
mod error;
mod lenient;
mod merge;
mod options;
mod paired_text;
mod provenance;
pub mod record;
mod rescore;
mod reuse_check;
mod runner;
pub mod stops;
mod suite;
pub mod summary;
pub mod tables;
pub mod taxonomy;
pub mod uncertainty;

pub use ablate::{AblationOutcome, VARIANTS, run_ablation};
pub use at_budgets::{AtBudgets, at_budgets, at_budgets_recorded, episode_at_budgets};
pub use compare::{Comparison, compare};
pub use error::{EvalError, RebuildError};
pub use merge::{Completeness, MergeOutcome, merge, read_results};
pub use options::{
    DEFAULT_EPISODE_TIMEOUT, EPISODES_DIR, EvalOptions, LLM_GATE_DIR, RESULTS_FILE, RunOverrides,
    RunnerCommand, SUMMARY_FILE, episode_dir, episode_folder_name,
};
pub use provenance::Provenance;
pub use record::{EpisodeRecord, METRICS_FILE};
pub use rescore::{RescoreReport, rescore};
pub use runner::{EvalOutcome, run_eval};
pub use suite::{Shard, Suite, SuiteEntry};
pub use summary::EvalSummary;
pub use taxonomy::Category;
