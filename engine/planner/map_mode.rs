//! When the plan prompt carries the engine-rendered map image: never, every decision, or
//! when the planner asked for it with `show_map` (the next plan prompt then has it).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum MapImageMode {
    /// No map image, and `show_map` is not offered (the offline planner's default).
    #[default]
    Off,
    /// A map image in every plan prompt.
    EveryDecision,
    /// `show_map` puts one into the next plan prompt (an MLLM planner's default).
    OnRequest,
}

impl MapImageMode {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Off => "off",
            Self::EveryDecision => "every_decision",
            Self::OnRequest => "on_request",
        }
    }
}
