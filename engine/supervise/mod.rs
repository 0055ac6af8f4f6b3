//! Child processes that cannot outlive, hang or silently lose their parent's episode: the
//! die-with-parent contract between `eval` (and a supervised `run`) and the episode workers
//! they start, the wait with a wall-clock limit, and the record a dead worker leaves.

mod crash;
mod lifeline;
mod worker;

pub use crash::{LastDecision, crash_metrics, error_metrics, last_decision};
pub use lifeline::{DIE_WITH_PARENT_ENV, LifelineError, arm_from_env};
pub use worker::{Ending, is_worker, signal_name, spawn_worker, wait_with_limit};
