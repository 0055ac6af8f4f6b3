//! The Spatiotemporal Graph (paper §3.2): places and entities consolidated from
//! pose-aligned observations, typed relations, failure annotations that point back to
//! reflection memory, and task-conditioned retrieval of a bounded set for the planner.
//!
//! One decision, as the host drives it:
//! ```text
//! graph.consolidate(&PlaceObservation{..}, &[EntityObservation{..}])?   // after observe
//! graph.on_subgoal_change(todo_id)          // every decision; no-op if unchanged
//! let set = graph.retrieve(&RetrievalQuery{subgoal_key: todo_id, text, now_step, agent_xy});
//! set.render_text() / set.place_ids()      // prompt text / events.jsonl
//! graph.annotate_failure(&FailureTarget::Place{..}, todo_id, kind, step, event_id)?
//! graph.contradict(&target)?                // newer evidence against a failure
//! graph.counts()                            // events.jsonl "graph"
//! ```

mod failure;
mod render;
mod retrieval;
mod spatial;
mod stgraph;
mod text;
mod types;

#[cfg(test)]
mod tests;

pub use render::{LINE_MAX_CHARS, max_rendered_chars};
pub use retrieval::{
    MAX_SUBGOAL_CHARS, PlaceRole, RetrievalQuery, RetrievalSet, RetrievedEntity, RetrievedPlace,
    RetrievedRelation, ScoreBreakdown,
};
pub use stgraph::StGraph;
pub use text::{idf, tokenize};
pub use types::{
    AnnotationOutcome, ConsolidateResult, EntityNode, EntityObservation, FailureAnnotation,
    FailureTarget, GraphCounts, GraphError, PlaceNode, PlaceObservation, RelationKind, StEdge,
};
