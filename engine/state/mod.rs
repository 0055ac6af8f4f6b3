//! Shared value types of the harness state: poses, actions, ids, observations, config.

mod config;
mod ids;
mod observation;
mod pose;
mod sensors;

pub use config::{
    ContextConfig, ExecutorConfig, GraphConfig, HarnessConfig, MapConfig, MemoryConfig,
    ObserveConfig, ObserveViews, Renderer, SimConfig, StopConfig, UnknownRenderer,
};
pub use ids::IdGen;
pub use observation::{DepthFrame, Frame, Observation, ViewLabel};
pub use pose::{Action, Pose2, normalize_angle};
pub use sensors::{
    DepthQuery, DepthStats, Detection, FrameCounts, SensorError, SensorTimers, Sensors, StepResult,
    Verdict,
};
