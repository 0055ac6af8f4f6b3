//! Node, edge and input types of the ST graph.

use serde::{Deserialize, Serialize};

/// A pose-aligned observation to consolidate: where the agent was when it captured it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlaceObservation {
    pub observation_id: String,
    pub position: [f64; 2],
    /// Environment step count at capture.
    pub step: u32,
    /// Optional landmark or room words (e.g. from the instruction or a captioner).
    #[serde(default)]
    pub tokens: Vec<String>,
    /// The floor it was captured on (floors are numbered as the agent finds them; the
    /// start's is 0). Places on different floors never merge.
    #[serde(default)]
    pub floor: usize,
}

/// A detection with a metric position hypothesis, from the observation it was seen in.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EntityObservation {
    pub category: String,
    #[serde(default)]
    pub aliases: Vec<String>,
    pub position: [f64; 2],
    /// In [0, 1]; values outside are clamped.
    pub confidence: f64,
    pub observation_id: String,
    /// The floor of the view it was seen in; entities on different floors never merge.
    #[serde(default)]
    pub floor: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConsolidateResult {
    pub place_id: String,
    pub new_place: bool,
    /// One id per input entity, in input order (merged or new).
    pub entity_ids: Vec<String>,
    pub new_entity_ids: Vec<String>,
}

/// A visited location.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlaceNode {
    pub place_id: String,
    /// Mean of the positions of the observations merged into it.
    pub position: [f64; 2],
    /// The floor it is on (see [`PlaceObservation::floor`]).
    pub floor: usize,
    pub observation_ids: Vec<String>,
    /// Traversable points: observation positions, at least `waypoint_spacing_m` apart,
    /// at most `max_waypoints_per_place`.
    pub waypoints: Vec<[f64; 2]>,
    pub first_seen: u32,
    pub last_seen: u32,
    /// Arrivals: consecutive consolidations into the same place count once.
    pub visits: u32,
    /// Number of `Contains` edges leaving this place.
    pub entity_count: u32,
    /// The planner's one-line description of the place (its `place_summary`), latest wins.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub summary: Option<String>,
}

/// An object or landmark hypothesis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EntityNode {
    pub entity_id: String,
    pub category: String,
    /// Other names it was detected under (bounded; the category is not repeated).
    pub aliases: Vec<String>,
    /// Confidence-weighted mean of the merged detections' positions.
    pub position: [f64; 2],
    /// The floor it was seen on.
    pub floor: usize,
    /// Highest confidence of any supporting detection.
    pub confidence: f64,
    /// Observations it was seen in.
    pub supporting_views: Vec<String>,
    pub first_seen: u32,
    pub last_seen: u32,
}

/// The typed relations of the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RelationKind {
    /// Place -> place, always added in both directions between consecutive places.
    NavigableTo,
    /// Entity -> place it was seen from.
    ObservedFrom,
    /// Place -> entity (the place the entity was first seen from: a coarse association).
    Contains,
}

/// Edge payload; one edge per (kind, from, to), re-observation updates `last_step`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StEdge {
    pub kind: RelationKind,
    pub first_step: u32,
    pub last_step: u32,
    pub count: u32,
}

#[derive(Debug, Clone, PartialEq)]
pub(crate) enum StNode {
    Place(PlaceNode),
    Entity(EntityNode),
}

/// What a failure annotation is attached to.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum FailureTarget {
    Place {
        place_id: String,
    },
    Entity {
        entity_id: String,
    },
    /// The `NavigableTo` edge `from -> to`.
    Relation {
        from: String,
        to: String,
    },
}

/// A lightweight pointer from the graph to a reflection-memory event (paper §3.2).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FailureAnnotation {
    /// The subgoal it was observed under (todo id or text, as the caller keys subgoals).
    pub subgoal: String,
    pub failure_type: String,
    pub first_step: u32,
    /// Step of the latest recurrence.
    pub step: u32,
    /// Applicability weight in (0, 1].
    pub weight: f64,
    /// Reflection events behind it, the original first.
    pub event_ids: Vec<String>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum AnnotationOutcome {
    Created,
    Reinforced,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, serde::Deserialize)]
pub struct GraphCounts {
    pub places: usize,
    pub entities: usize,
    pub edges: usize,
    pub failure_annotations: usize,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GraphError {
    #[error("unknown place {0:?}")]
    UnknownPlace(String),
    #[error("unknown entity {0:?}")]
    UnknownEntity(String),
    #[error("no navigable_to relation from {from:?} to {to:?}")]
    UnknownRelation { from: String, to: String },
    #[error("{what} is not a finite number: {value}")]
    NonFinite { what: &'static str, value: f64 },
    #[error("graph config {field} must be positive and finite, got {value}")]
    BadConfig { field: &'static str, value: f64 },
}
