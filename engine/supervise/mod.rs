//! Child processes that cannot outlive or hang their parent: the die-with-parent contract
//! between `eval` (and a supervised `run`) and the episode workers they start.

mod lifeline;

pub use lifeline::{DIE_WITH_PARENT_ENV, arm_from_env};
