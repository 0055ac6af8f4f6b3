//! Failure annotations (paper §3.2 "Failure-aware updates"): lightweight, subgoal-
//! conditioned marks on places, entities and relations that point to reflection events.
//! They decay when the subgoal changes or newer evidence contradicts them, grow when the
//! same failure recurs, and only *applicable* ones (same subgoal, weight at least
//! `failure_applicable_min`) count against a place in retrieval.

use std::collections::HashMap;

use super::stgraph::{AnnotKey, StGraph};
use super::types::{
    AnnotationOutcome, FailureAnnotation, FailureTarget, GraphError, RelationKind, StNode,
};

impl StGraph {
    fn resolve(&self, target: &FailureTarget) -> Result<AnnotKey, GraphError> {
        match target {
            FailureTarget::Place { place_id } => self
                .place_index
                .get(place_id)
                .map(|&k| AnnotKey::Node(self.places[k as usize].index() as u32))
                .ok_or_else(|| GraphError::UnknownPlace(place_id.clone())),
            FailureTarget::Entity { entity_id } => self
                .entity_index
                .get(entity_id)
                .map(|&k| AnnotKey::Node(self.entities[k as usize].index() as u32))
                .ok_or_else(|| GraphError::UnknownEntity(entity_id.clone())),
            FailureTarget::Relation { from, to } => {
                let a = self
                    .place_index
                    .get(from)
                    .ok_or_else(|| GraphError::UnknownPlace(from.clone()))?;
                let b = self
                    .place_index
                    .get(to)
                    .ok_or_else(|| GraphError::UnknownPlace(to.clone()))?;
                let (na, nb) = (self.places[*a as usize], self.places[*b as usize]);
                self.find_edge(na, nb, RelationKind::NavigableTo)
                    .map(|e| AnnotKey::Edge(e.index() as u32))
                    .ok_or_else(|| GraphError::UnknownRelation {
                        from: from.clone(),
                        to: to.clone(),
                    })
            }
        }
    }

    /// Attaches a failure, or reinforces the existing annotation of the same failure type
    /// under the same subgoal on the same target (weight += `failure_reinforce`, capped
    /// at 1.0) so a recurring failure is one stronger mark, not many.
    pub fn annotate_failure(
        &mut self,
        target: &FailureTarget,
        subgoal: &str,
        failure_type: &str,
        step: u32,
        event_id: &str,
    ) -> Result<AnnotationOutcome, GraphError> {
        let key = self.resolve(target)?;
        let (initial, reinforce) = (
            self.config.failure_initial_weight,
            self.config.failure_reinforce,
        );
        let list = self.annotations.entry(key).or_default();
        if let Some(a) = list
            .iter_mut()
            .find(|a| a.subgoal == subgoal && a.failure_type == failure_type)
        {
            a.weight = (a.weight + reinforce).min(1.0);
            a.step = a.step.max(step);
            if !a.event_ids.iter().any(|e| e == event_id) {
                a.event_ids.push(event_id.to_string());
            }
            return Ok(AnnotationOutcome::Reinforced);
        }
        list.push(FailureAnnotation {
            subgoal: subgoal.to_string(),
            failure_type: failure_type.to_string(),
            first_step: step,
            step,
            weight: initial.clamp(f64::MIN_POSITIVE, 1.0),
            event_ids: vec![event_id.to_string()],
        });
        Ok(AnnotationOutcome::Created)
    }

    /// Tells the graph which subgoal is now active. On a change, every annotation made
    /// under another subgoal is multiplied by `failure_decay`. Calling it again with the
    /// same subgoal does nothing, so the loop may call it every decision. Returns how
    /// many annotations decayed.
    pub fn on_subgoal_change(&mut self, new_subgoal: &str) -> usize {
        if self.current_subgoal.as_deref() == Some(new_subgoal) {
            return 0;
        }
        self.current_subgoal = Some(new_subgoal.to_string());
        let decay = self.config.failure_decay;
        let mut n = 0;
        for a in self.annotations.values_mut().flatten() {
            if a.subgoal != new_subgoal {
                a.weight *= decay;
                n += 1;
            }
        }
        n
    }

    /// Newer evidence speaks against the failures on `target` (the entity was seen again,
    /// the agent later reached the place): all of them decay by `failure_decay`.
    pub fn contradict(&mut self, target: &FailureTarget) -> Result<usize, GraphError> {
        let key = self.resolve(target)?;
        let decay = self.config.failure_decay;
        let list = self
            .annotations
            .get_mut(&key)
            .map(|l| l.as_mut_slice())
            .unwrap_or_default();
        for a in list.iter_mut() {
            a.weight *= decay;
        }
        Ok(list.len())
    }

    pub fn annotations(&self, target: &FailureTarget) -> Result<&[FailureAnnotation], GraphError> {
        let key = self.resolve(target)?;
        Ok(self
            .annotations
            .get(&key)
            .map(Vec::as_slice)
            .unwrap_or_default())
    }

    /// Every annotation with its target, targets in creation order.
    pub fn all_annotations(&self) -> Vec<(FailureTarget, &FailureAnnotation)> {
        let mut out = Vec::new();
        for (key, list) in &self.annotations {
            let target = match *key {
                AnnotKey::Node(n) => {
                    let node = petgraph::graph::NodeIndex::new(n as usize);
                    match &self.graph[node] {
                        StNode::Place(p) => FailureTarget::Place {
                            place_id: p.place_id.clone(),
                        },
                        StNode::Entity(e) => FailureTarget::Entity {
                            entity_id: e.entity_id.clone(),
                        },
                    }
                }
                AnnotKey::Edge(e) => {
                    let Some((a, b)) = self
                        .graph
                        .edge_endpoints(petgraph::graph::EdgeIndex::new(e as usize))
                    else {
                        continue;
                    };
                    FailureTarget::Relation {
                        from: self.node_id(a).to_string(),
                        to: self.node_id(b).to_string(),
                    }
                }
            };
            out.extend(list.iter().map(|a| (target.clone(), a)));
        }
        out
    }

    pub fn is_applicable(&self, a: &FailureAnnotation, subgoal: &str) -> bool {
        a.subgoal == subgoal && a.weight >= self.config.failure_applicable_min
    }

    /// Applicable failures that count against a place: those on the place itself, on the
    /// entities it contains, and on `NavigableTo` relations leading into it.
    pub fn applicable_failures(&self, place_id: &str, subgoal: &str) -> Result<usize, GraphError> {
        let &k = self
            .place_index
            .get(place_id)
            .ok_or_else(|| GraphError::UnknownPlace(place_id.to_string()))?;
        Ok(self
            .applicable_by_place(subgoal)
            .get(&k)
            .map_or(0, |v| v.len()))
    }

    /// One pass over all annotations (their number is bounded by the failures of an
    /// episode, not by graph size), grouped by the place each one counts against.
    pub(super) fn applicable_by_place(
        &self,
        subgoal: &str,
    ) -> HashMap<u32, Vec<&FailureAnnotation>> {
        let mut out: HashMap<u32, Vec<&FailureAnnotation>> = HashMap::new();
        for (key, list) in &self.annotations {
            let place = match *key {
                AnnotKey::Node(n) => {
                    let node = petgraph::graph::NodeIndex::new(n as usize);
                    match self.graph[node] {
                        StNode::Place(_) => Some(self.dense[n as usize]),
                        StNode::Entity(_) => self.container_of(node),
                    }
                }
                AnnotKey::Edge(e) => self
                    .graph
                    .edge_endpoints(petgraph::graph::EdgeIndex::new(e as usize))
                    .map(|(_, to)| self.dense[to.index()]),
            };
            let Some(place) = place else { continue };
            for a in list.iter().filter(|a| self.is_applicable(a, subgoal)) {
                out.entry(place).or_default().push(a);
            }
        }
        out
    }
}
