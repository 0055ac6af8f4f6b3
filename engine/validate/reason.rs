//! Why a proposal is refused: one enum of reason codes (their serialised names are what
//! events.jsonl, the planner and scripts see) and the refusal with its human detail.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RejectReason {
    /// Not a JSON object, or neither `action` nor `stop: true`.
    MalformedProposal,
    /// An action id the harness did not offer this decision.
    UnknownAction,
    UnknownTool,
    /// The arguments do not match the tool's JSON Schema (or cannot be used as given).
    InvalidArguments,
    /// A cited evidence id names no observation and no successful tool result.
    UnknownEvidence,
    UnknownObservation,
    /// A measurement asked of a view taken at another pose.
    StaleObservation,
    UnknownEntity,
    UnknownPlace,
    UnknownFrontier,
    /// A `stairs` index the map does not offer.
    UnknownStairs,
    /// A `floor` number the agent has not walked.
    UnknownFloor,
    /// A target on another floor, with no stairs towards that floor on this floor's map.
    NoStairsToFloor,
    /// A target on a surface above the floor that no climbable step reaches (a riser
    /// higher than `sim.max_climb_m`).
    StepTooHigh,
    /// A measurement with nothing to measure (no view named, nothing grounded).
    MissingEvidence,
    /// The proposal serves another subgoal, or its target is not what the subgoal seeks.
    SubgoalMismatch,
    /// The target carries an applicable failure annotation; new evidence is needed first.
    FailureHistory,
    /// A point outside the agent's known map.
    TargetUnknownSpace,
    /// The agent disk does not fit at the target.
    TargetInObstacle,
    /// No route on the agent's own map.
    UnreachableOnMap,
    /// A direction with no known free space along it.
    NoFreeSpace,
    /// The proposal was checked against a state that has changed since (another action ran).
    StaleProposal,
    /// This checked proposal was already dispatched once.
    AlreadyDispatched,
    /// A pixel target's pixel lies outside its view's image.
    PixelOutsideImage,
    /// A pixel target's depth patch has no valid return, or reads at the sensor's range limit.
    PixelBeyondDepth,
    /// A pixel target's point is not free floor: a vertical surface (above the floor band),
    /// or closer to an occupied cell than the agent disk and inflation allow.
    PixelOnWall,
    /// The depth sensor failed while a check read it.
    DepthUnavailable,
    /// `recall` of an observation with no picture to show (a navigation view: depth only).
    NoPicture,
    /// `recall` would take the next prompt over its image budget.
    ImageBudget,
    /// `show_map` while the run's map image mode is `off`.
    MapImageOff,
}

impl RejectReason {
    pub fn as_str(self) -> &'static str {
        match self {
            RejectReason::MalformedProposal => "malformed_proposal",
            RejectReason::UnknownAction => "unknown_action",
            RejectReason::UnknownTool => "unknown_tool",
            RejectReason::InvalidArguments => "invalid_arguments",
            RejectReason::UnknownEvidence => "unknown_evidence",
            RejectReason::UnknownObservation => "unknown_observation",
            RejectReason::StaleObservation => "stale_observation",
            RejectReason::UnknownEntity => "unknown_entity",
            RejectReason::UnknownPlace => "unknown_place",
            RejectReason::UnknownFrontier => "unknown_frontier",
            RejectReason::UnknownStairs => "unknown_stairs",
            RejectReason::UnknownFloor => "unknown_floor",
            RejectReason::NoStairsToFloor => "no_stairs_to_floor",
            RejectReason::StepTooHigh => "step_too_high",
            RejectReason::MissingEvidence => "missing_evidence",
            RejectReason::SubgoalMismatch => "subgoal_mismatch",
            RejectReason::FailureHistory => "failure_history",
            RejectReason::TargetUnknownSpace => "target_unknown_space",
            RejectReason::TargetInObstacle => "target_in_obstacle",
            RejectReason::UnreachableOnMap => "unreachable_on_map",
            RejectReason::NoFreeSpace => "no_free_space",
            RejectReason::StaleProposal => "stale_proposal",
            RejectReason::AlreadyDispatched => "already_dispatched",
            RejectReason::PixelOutsideImage => "pixel_outside_image",
            RejectReason::PixelBeyondDepth => "pixel_beyond_depth",
            RejectReason::PixelOnWall => "pixel_on_wall",
            RejectReason::DepthUnavailable => "depth_unavailable",
            RejectReason::NoPicture => "no_picture",
            RejectReason::ImageBudget => "image_budget",
            RejectReason::MapImageOff => "map_image_off",
        }
    }
}

impl std::fmt::Display for RejectReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A reason-coded refusal: the code for machines, the detail for the planner and people.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{reason}: {detail}")]
pub struct Rejection {
    pub reason: RejectReason,
    pub detail: String,
}

impl Rejection {
    pub fn new(reason: RejectReason, detail: impl Into<String>) -> Self {
        Self {
            reason,
            detail: detail.into(),
        }
    }

    pub fn code(&self) -> &'static str {
        self.reason.as_str()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_reason_serialises_to_its_code() {
        for r in [
            RejectReason::MalformedProposal,
            RejectReason::UnknownAction,
            RejectReason::UnknownTool,
            RejectReason::InvalidArguments,
            RejectReason::UnknownEvidence,
            RejectReason::UnknownObservation,
            RejectReason::StaleObservation,
            RejectReason::UnknownEntity,
            RejectReason::UnknownPlace,
            RejectReason::UnknownFrontier,
            RejectReason::UnknownStairs,
            RejectReason::UnknownFloor,
            RejectReason::NoStairsToFloor,
            RejectReason::StepTooHigh,
            RejectReason::MissingEvidence,
            RejectReason::SubgoalMismatch,
            RejectReason::FailureHistory,
            RejectReason::TargetUnknownSpace,
            RejectReason::TargetInObstacle,
            RejectReason::UnreachableOnMap,
            RejectReason::NoFreeSpace,
            RejectReason::StaleProposal,
            RejectReason::AlreadyDispatched,
            RejectReason::PixelOutsideImage,
            RejectReason::PixelBeyondDepth,
            RejectReason::PixelOnWall,
            RejectReason::DepthUnavailable,
        ] {
            assert_eq!(serde_json::to_value(r).unwrap(), r.as_str());
        }
    }
}
