//! The Spatiotemporal Graph (paper §3.2): places and entities consolidated from
//! pose-aligned observations, typed relations, failure annotations that point back to
//! reflection memory, and task-conditioned retrieval of a bounded set for the planner.

mod failure;
mod render;
mod retrieval;
mod spatial;
mod stgraph;
mod text;
mod types;

pub mod bench;

#[cfg(test)]
mod tests;

pub use render::{LINE_MAX_CHARS, MAX_SUBGOAL_CHARS, max_rendered_chars};
pub use retrieval::{
    PlaceRole, RetrievalQuery, RetrievalSet, RetrievedEntity, RetrievedPlace, RetrievedRelation,
    ScoreBreakdown,
};
pub use stgraph::StGraph;
pub use text::{idf, tokenize};
pub use types::{
    AnnotationOutcome, ConsolidateResult, EntityNode, EntityObservation, FailureAnnotation,
    FailureTarget, GraphCounts, GraphError, PlaceNode, PlaceObservation, RelationKind, StEdge,
};
