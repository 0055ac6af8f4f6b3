//! Scenario subsystem: the YAML format of docs/design.md §9 (worlds, episodes, expectations,
//! injected faults) as typed, schema-checked Rust values.
//!
//! ```no_run
//! let scenario = harnessvln::scenario::load("scenarios/smoke/objectnav-next-room.yaml")?;
//! assert_eq!(scenario.success_distance_m(), 1.0);
//! # Ok::<(), harnessvln::scenario::ScenarioError>(())
//! ```

pub mod bounds;
mod config_check;
mod error;
mod fit;
mod load;
mod locate;
mod options;
mod planner_file;
mod schema;
mod spec;
mod stairs;
mod storeys_check;
mod task;
mod validate;
mod world;
mod yaml_guard;

pub use error::{DOCUMENT_FIELD, Diagnostic, ScenarioError};
pub use load::{from_str, load};
pub use locate::locate;
pub use options::{
    DetectorKind, ExpectEvent, ExpectSpec, FaultKind, FaultSpec, HarnessSwitches,
    PerceptionProfile, PerceptionSpec, PlannerKind, PlannerRoles, PlannerSpec, ProtocolName,
    RolePlannerSpec,
};
pub use planner_file::{PlannerFile, load_planner_file};
pub use schema::json_schema;
pub use spec::{Scenario, default_success_distance_m};
pub use stairs::StairBlock;
pub use task::{AgentSpec, LimitsSpec, StartSpec, TaskKind, TaskSpec};
pub use validate::{Issue, known_tools};
pub use world::{
    DoorSpec, Furniture, MeshLabel, MeshSpec, MeshUp, ObjectSpec, RoomSpec, Shape, StairShape,
    StairSpec, StairTurn, StoreySpec, WallSpec, WorldSpec,
};
