//! ST-graph upkeep: consolidating the current place and freshly grounded entities, the
//! bounded retrieval set for the active subgoal, failure annotations and their contradiction.

use serde_json::{Value, json};

use super::core::{Harness, HarnessError};
use crate::graph::{EntityObservation, FailureTarget, PlaceObservation, RetrievalQuery};

impl Harness {
    /// A grounded entity waits here until the next consolidation.
    pub fn push_pending_entity(&mut self, e: EntityObservation) {
        self.pending_entities.push(e);
    }

    /// ConsolidateGraph: the current place plus the entities grounded since last time.
    pub fn consolidate_graph(&mut self) -> Result<Option<String>, HarnessError> {
        if !self.switches.graph {
            self.pending_entities.clear();
            return Ok(None);
        }
        let Some(obs_id) = self.views.latest().first().cloned() else {
            return Ok(None);
        };
        let mut tokens: Vec<String> = Vec::new();
        for e in &self.pending_entities {
            tokens.push(e.category.clone());
            tokens.extend(e.aliases.iter().cloned());
        }
        let place = PlaceObservation {
            observation_id: obs_id,
            position: self.pose().xy(),
            step: self.steps(),
            tokens,
            floor: self.floors.number(),
        };
        let entities = std::mem::take(&mut self.pending_entities);
        let result = self.graph.consolidate(&place, &entities)?;
        self.targets
            .set_grounding_entity_if_unset(result.entity_ids.first());
        self.current_place = Some(result.place_id.clone());
        Ok(Some(result.place_id))
    }

    /// RetrieveExperience: the bounded retrieval set for the active subgoal.
    pub fn retrieve(&mut self, text: &str) -> Result<Value, HarnessError> {
        if !self.switches.graph {
            return Ok(json!({"place_ids": [], "text": "", "places": []}));
        }
        let key = self.subgoal_key();
        let q = RetrievalQuery {
            subgoal_key: &key,
            text,
            now_step: self.steps(),
            agent_xy: Some(self.pose().xy()),
            current_place: self.current_place.as_deref(),
        };
        let set = self.graph.retrieve(&q);
        let value = json!({
            "place_ids": set.place_ids(),
            "text": set.render_text(),
            "places": serde_json::to_value(&set.places)?,
        });
        self.record.retrieval =
            Some(json!({"place_ids": value["place_ids"], "text": value["text"]}));
        Ok(value)
    }

    /// A failure with spatial implications, annotated on its place or entity for the
    /// active subgoal (only with the graph on).
    pub fn annotate_failure(&mut self, target: &FailureTarget, failure: &str, event_id: &str) {
        if !self.switches.graph {
            return;
        }
        let key = self.subgoal_key();
        let _ = self
            .graph
            .annotate_failure(target, &key, failure, self.steps(), event_id);
    }

    /// Newer evidence against old failures at a target (arrived there).
    pub fn contradict_failures(&mut self, target: &FailureTarget) {
        if self.switches.graph {
            let _ = self.graph.contradict(target);
        }
    }
}
