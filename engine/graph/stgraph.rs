//! The Spatiotemporal Graph: consolidation of observations into places and entities.
//!
//! Index invariants (the graph is append-only, so petgraph's `DiGraph` indices are
//! never invalidated):
//! - `places[k]` is the node of the k-th place created, whose id is `pl-{k+1:04}`;
//!   `entities[k]` likewise for `en-{k+1:04}`. Dense indices `k` are what every side
//!   structure below stores.
//! - `place_tokens[k]` is the sorted, duplicate-free token set of place k, and
//!   `postings[t]` lists place k exactly once iff `place_tokens[k]` holds t.
//! - `recency` holds exactly one `(last_seen, k)` per place, and `hot[k]` mirrors place
//!   k's `last_seen` and `entity_count` (a compact copy so ranking does not chase nodes).
//! - `place_grid` holds each place once, in the cell of its current position;
//!   `entity_grid` each entity once, keyed by its category id.
//! - `dense[n.index()]` is the dense index of node n within `places` or `entities`.
//! - There is at most one edge per (kind, from, to).

use std::collections::{BTreeMap, BTreeSet, HashMap};

use petgraph::graph::{DiGraph, EdgeIndex, NodeIndex};
use petgraph::visit::EdgeRef;

use crate::state::GraphConfig;

use super::spatial::GridIndex;
use super::text::{Vocab, tokenize};

/// Longest place summary kept, in characters.
pub const MAX_SUMMARY_CHARS: usize = 200;
use super::types::*;

/// Aliases kept per entity; bounds node size under a noisy detector.
const MAX_ALIASES: usize = 8;

/// The per-place numbers ranking reads for every candidate.
#[derive(Debug, Clone, Copy)]
pub(super) struct PlaceHot {
    pub last_seen: u32,
    pub entity_count: u32,
}

/// Where an annotation hangs; ordered so iteration (and output) is deterministic.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(super) enum AnnotKey {
    Node(u32),
    Edge(u32),
}

#[derive(Debug, Clone)]
pub struct StGraph {
    pub(super) config: GraphConfig,
    pub(super) graph: DiGraph<StNode, StEdge>,
    pub(super) places: Vec<NodeIndex>,
    pub(super) entities: Vec<NodeIndex>,
    pub(super) dense: Vec<u32>,
    pub(super) place_index: HashMap<String, u32>,
    pub(super) entity_index: HashMap<String, u32>,
    pub(super) place_grid: GridIndex<()>,
    pub(super) entity_grid: GridIndex<u32>,
    pub(super) categories: Vocab,
    pub(super) vocab: Vocab,
    pub(super) place_tokens: Vec<Vec<u32>>,
    pub(super) postings: Vec<Vec<u32>>,
    pub(super) recency: BTreeSet<(u32, u32)>,
    pub(super) hot: Vec<PlaceHot>,
    /// Largest `entity_count` of any place: the salience upper bound retrieval prunes with.
    pub(super) max_entity_count: u32,
    pub(super) annotations: BTreeMap<AnnotKey, Vec<FailureAnnotation>>,
    pub(super) current_subgoal: Option<String>,
    last_place: Option<u32>,
}

fn finite(what: &'static str, value: f64) -> Result<f64, GraphError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(GraphError::NonFinite { what, value })
    }
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

impl StGraph {
    pub fn new(config: &GraphConfig) -> Result<Self, GraphError> {
        for (field, value) in [
            ("place_merge_m", config.place_merge_m),
            ("entity_merge_m", config.entity_merge_m),
            ("recency_half_life_steps", config.recency_half_life_steps),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(GraphError::BadConfig { field, value });
            }
        }
        Ok(Self {
            config: config.clone(),
            graph: DiGraph::new(),
            places: Vec::new(),
            entities: Vec::new(),
            dense: Vec::new(),
            place_index: HashMap::new(),
            entity_index: HashMap::new(),
            place_grid: GridIndex::new(config.place_merge_m),
            entity_grid: GridIndex::new(config.entity_merge_m),
            categories: Vocab::default(),
            vocab: Vocab::default(),
            place_tokens: Vec::new(),
            postings: Vec::new(),
            recency: BTreeSet::new(),
            hot: Vec::new(),
            max_entity_count: 0,
            annotations: BTreeMap::new(),
            current_subgoal: None,
            last_place: None,
        })
    }

    pub fn config(&self) -> &GraphConfig {
        &self.config
    }

    pub fn counts(&self) -> GraphCounts {
        GraphCounts {
            places: self.places.len(),
            entities: self.entities.len(),
            edges: self.graph.edge_count(),
            failure_annotations: self.annotations.values().map(Vec::len).sum(),
        }
    }

    /// Merges an observation (and what was detected in it) into the graph.
    ///
    /// The observation joins the nearest place strictly closer than `place_merge_m`,
    /// else it founds a new place; each entity joins the nearest entity of the same
    /// category strictly closer than `entity_merge_m`, else it is new. Consecutive
    /// distinct places get `NavigableTo` both ways. Nothing is changed on error.
    pub fn consolidate(
        &mut self,
        obs: &PlaceObservation,
        entities: &[EntityObservation],
    ) -> Result<ConsolidateResult, GraphError> {
        let pos = [
            finite("observation x", obs.position[0])?,
            finite("observation y", obs.position[1])?,
        ];
        for e in entities {
            finite("entity x", e.position[0])?;
            finite("entity y", e.position[1])?;
            finite("entity confidence", e.confidence)?;
        }

        let (k, new_place) = match self.nearest_place(pos, obs.floor) {
            Some(k) => {
                self.merge_into_place(k, obs, pos);
                (k, false)
            }
            None => (self.new_place(obs, pos), true),
        };
        if let Some(prev) = self.last_place.filter(|&p| p != k) {
            let (a, b) = (self.places[prev as usize], self.places[k as usize]);
            self.touch_edge(a, b, RelationKind::NavigableTo, obs.step);
            self.touch_edge(b, a, RelationKind::NavigableTo, obs.step);
        }
        self.last_place = Some(k);
        for t in &obs.tokens {
            for w in tokenize(t) {
                self.add_place_token(k, &w);
            }
        }

        let mut entity_ids = Vec::with_capacity(entities.len());
        let mut new_entity_ids = Vec::new();
        for e in entities {
            let (ek, is_new) = self.consolidate_entity(k, e, obs.step);
            let id = self.entity(ek).entity_id.clone();
            if is_new {
                new_entity_ids.push(id.clone());
            }
            entity_ids.push(id);
            let words: Vec<String> = std::iter::once(&e.category)
                .chain(e.aliases.iter())
                .flat_map(|w| tokenize(w))
                .collect();
            for w in words {
                self.add_place_token(k, &w);
            }
        }
        Ok(ConsolidateResult {
            place_id: self.place(k).place_id.clone(),
            new_place,
            entity_ids,
            new_entity_ids,
        })
    }

    fn nearest_place(&self, pos: [f64; 2], floor: usize) -> Option<u32> {
        let r = self.config.place_merge_m;
        self.place_grid
            .near((), pos)
            .filter(|&k| self.place(k).floor == floor)
            .map(|k| (k, dist(self.place(k).position, pos)))
            .filter(|&(_, d)| d < r)
            .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))
            .map(|(k, _)| k)
    }

    fn new_place(&mut self, obs: &PlaceObservation, pos: [f64; 2]) -> u32 {
        let k = self.places.len() as u32;
        let place_id = format!("pl-{:04}", k + 1);
        let node = self.graph.add_node(StNode::Place(PlaceNode {
            place_id: place_id.clone(),
            position: pos,
            floor: obs.floor,
            observation_ids: vec![obs.observation_id.clone()],
            waypoints: vec![pos],
            first_seen: obs.step,
            last_seen: obs.step,
            visits: 1,
            entity_count: 0,
            summary: None,
        }));
        self.places.push(node);
        self.dense.push(k);
        self.place_index.insert(place_id, k);
        self.place_tokens.push(Vec::new());
        self.place_grid.insert((), pos, k);
        self.recency.insert((obs.step, k));
        self.hot.push(PlaceHot {
            last_seen: obs.step,
            entity_count: 0,
        });
        k
    }

    fn merge_into_place(&mut self, k: u32, obs: &PlaceObservation, pos: [f64; 2]) {
        let arrived = self.last_place != Some(k);
        let (spacing, max_wp) = (
            self.config.waypoint_spacing_m,
            self.config.max_waypoints_per_place,
        );
        let node = self.places[k as usize];
        let StNode::Place(p) = &mut self.graph[node] else {
            return;
        };
        let old_pos = p.position;
        let old_seen = p.last_seen;
        // Running mean over merged observations; the count is the observation list.
        let n = p.observation_ids.len() as f64 + 1.0;
        p.position = [
            old_pos[0] + (pos[0] - old_pos[0]) / n,
            old_pos[1] + (pos[1] - old_pos[1]) / n,
        ];
        if !p.observation_ids.contains(&obs.observation_id) {
            p.observation_ids.push(obs.observation_id.clone());
        }
        if p.waypoints.len() < max_wp && p.waypoints.iter().all(|w| dist(*w, pos) >= spacing) {
            p.waypoints.push(pos);
        }
        p.last_seen = p.last_seen.max(obs.step);
        if arrived {
            p.visits += 1;
        }
        let (new_pos, new_seen) = (p.position, p.last_seen);
        self.place_grid.relocate((), old_pos, new_pos, k);
        if new_seen != old_seen {
            self.recency.remove(&(old_seen, k));
            self.recency.insert((new_seen, k));
            self.hot[k as usize].last_seen = new_seen;
        }
    }

    fn add_place_token(&mut self, k: u32, word: &str) {
        let t = self.vocab.intern(word);
        if self.postings.len() <= t as usize {
            self.postings.resize(t as usize + 1, Vec::new());
        }
        let set = &mut self.place_tokens[k as usize];
        if let Err(at) = set.binary_search(&t) {
            set.insert(at, t);
            self.postings[t as usize].push(k);
        }
    }

    fn consolidate_entity(
        &mut self,
        place_k: u32,
        e: &EntityObservation,
        step: u32,
    ) -> (u32, bool) {
        let category = e.category.trim().to_lowercase();
        let cat = self.categories.intern(&category);
        let conf = e.confidence.clamp(0.0, 1.0);
        let r = self.config.entity_merge_m;
        let nearest = self
            .entity_grid
            .near(cat, e.position)
            .filter(|&ek| self.entity(ek).floor == e.floor)
            .map(|ek| (ek, dist(self.entity(ek).position, e.position)))
            .filter(|&(_, d)| d < r)
            .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))
            .map(|(ek, _)| ek);
        let place_node = self.places[place_k as usize];
        let (ek, is_new) = match nearest {
            Some(ek) => {
                let node = self.entities[ek as usize];
                let StNode::Entity(en) = &mut self.graph[node] else {
                    return (ek, false);
                };
                let old = en.position;
                // Confidence-weighted mean; the floor keeps a zero-confidence detection
                // from dividing by zero while still counting it a little.
                let w_old = en.confidence.max(1e-3) * en.supporting_views.len().max(1) as f64;
                let w_new = conf.max(1e-3);
                let s = w_old + w_new;
                en.position = [
                    (old[0] * w_old + e.position[0] * w_new) / s,
                    (old[1] * w_old + e.position[1] * w_new) / s,
                ];
                en.confidence = en.confidence.max(conf);
                if !en.supporting_views.contains(&e.observation_id) {
                    en.supporting_views.push(e.observation_id.clone());
                }
                for a in &e.aliases {
                    let a = a.trim().to_lowercase();
                    if !a.is_empty()
                        && a != en.category
                        && !en.aliases.contains(&a)
                        && en.aliases.len() < MAX_ALIASES
                    {
                        en.aliases.push(a);
                    }
                }
                en.last_seen = en.last_seen.max(step);
                let new_pos = en.position;
                self.entity_grid.relocate(cat, old, new_pos, ek);
                (ek, false)
            }
            None => {
                let ek = self.entities.len() as u32;
                let entity_id = format!("en-{:04}", ek + 1);
                let mut aliases = Vec::new();
                for a in &e.aliases {
                    let a = a.trim().to_lowercase();
                    if !a.is_empty()
                        && a != category
                        && !aliases.contains(&a)
                        && aliases.len() < MAX_ALIASES
                    {
                        aliases.push(a);
                    }
                }
                let node = self.graph.add_node(StNode::Entity(EntityNode {
                    entity_id: entity_id.clone(),
                    category,
                    aliases,
                    position: e.position,
                    floor: e.floor,
                    confidence: conf,
                    supporting_views: vec![e.observation_id.clone()],
                    first_seen: step,
                    last_seen: step,
                }));
                self.entities.push(node);
                self.dense.push(ek);
                self.entity_index.insert(entity_id, ek);
                self.entity_grid.insert(cat, e.position, ek);
                self.touch_edge(place_node, node, RelationKind::Contains, step);
                if let StNode::Place(p) = &mut self.graph[place_node] {
                    p.entity_count += 1;
                    self.max_entity_count = self.max_entity_count.max(p.entity_count);
                    self.hot[place_k as usize].entity_count = p.entity_count;
                }
                (ek, true)
            }
        };
        let node = self.entities[ek as usize];
        self.touch_edge(node, place_node, RelationKind::ObservedFrom, step);
        (ek, is_new)
    }

    /// Adds the edge or, if it exists, records the re-observation.
    fn touch_edge(
        &mut self,
        a: NodeIndex,
        b: NodeIndex,
        kind: RelationKind,
        step: u32,
    ) -> EdgeIndex {
        if let Some(e) = self.find_edge(a, b, kind) {
            let w = &mut self.graph[e];
            w.last_step = w.last_step.max(step);
            w.count += 1;
            return e;
        }
        self.graph.add_edge(
            a,
            b,
            StEdge {
                kind,
                first_step: step,
                last_step: step,
                count: 1,
            },
        )
    }

    pub(super) fn find_edge(
        &self,
        a: NodeIndex,
        b: NodeIndex,
        kind: RelationKind,
    ) -> Option<EdgeIndex> {
        self.graph
            .edges_connecting(a, b)
            .find(|e| e.weight().kind == kind)
            .map(|e| e.id())
    }

    // ---- read access -------------------------------------------------------------

    pub(super) fn place(&self, k: u32) -> &PlaceNode {
        match &self.graph[self.places[k as usize]] {
            StNode::Place(p) => p,
            // Unreachable by the invariant that `places` only holds place nodes.
            StNode::Entity(_) => unreachable!("places[{k}] is not a place node"),
        }
    }

    pub(super) fn entity(&self, k: u32) -> &EntityNode {
        match &self.graph[self.entities[k as usize]] {
            StNode::Entity(e) => e,
            StNode::Place(_) => unreachable!("entities[{k}] is not an entity node"),
        }
    }

    pub fn place_by_id(&self, place_id: &str) -> Option<&PlaceNode> {
        self.place_index.get(place_id).map(|&k| self.place(k))
    }

    pub fn entity_by_id(&self, entity_id: &str) -> Option<&EntityNode> {
        self.entity_index.get(entity_id).map(|&k| self.entity(k))
    }

    /// All places in creation order.
    pub fn places(&self) -> impl Iterator<Item = &PlaceNode> {
        (0..self.places.len() as u32).map(|k| self.place(k))
    }

    pub fn entities(&self) -> impl Iterator<Item = &EntityNode> {
        (0..self.entities.len() as u32).map(|k| self.entity(k))
    }

    /// Annotates a place with the planner's description: kept on the node, and its words
    /// join the place's tokens so retrieval can match them. Returns false for an unknown id.
    pub fn annotate_place(&mut self, place_id: &str, summary: &str) -> bool {
        let Some(&k) = self.place_index.get(place_id) else {
            return false;
        };
        let summary: String = summary.trim().chars().take(MAX_SUMMARY_CHARS).collect();
        if summary.is_empty() {
            return false;
        }
        for w in tokenize(&summary) {
            self.add_place_token(k, &w);
        }
        if let StNode::Place(p) = &mut self.graph[self.places[k as usize]] {
            p.summary = Some(summary);
        }
        true
    }

    /// The place's token set (from landmark words and the entities seen there).
    pub fn place_tokens(&self, place_id: &str) -> Vec<&str> {
        self.place_index
            .get(place_id)
            .map(|&k| {
                self.place_tokens[k as usize]
                    .iter()
                    .map(|&t| self.vocab.word(t))
                    .collect()
            })
            .unwrap_or_default()
    }

    /// The places joined to this one by `NavigableTo`, in edge order (newest first).
    pub fn neighbors(&self, place_id: &str) -> Vec<&str> {
        let Some(&k) = self.place_index.get(place_id) else {
            return Vec::new();
        };
        self.navigable_neighbors(k)
            .map(|n| self.place(n).place_id.as_str())
            .collect()
    }

    pub(super) fn navigable_neighbors(&self, k: u32) -> impl Iterator<Item = u32> + '_ {
        self.graph
            .edges(self.places[k as usize])
            .filter(|e| e.weight().kind == RelationKind::NavigableTo)
            .filter(|e| matches!(self.graph[e.target()], StNode::Place(_)))
            .map(|e| self.dense[e.target().index()])
    }

    /// Entities a place `Contains`, as dense indices.
    pub(super) fn contained_entities(&self, k: u32) -> impl Iterator<Item = u32> + '_ {
        self.graph
            .edges(self.places[k as usize])
            .filter(|e| e.weight().kind == RelationKind::Contains)
            .filter(|e| matches!(self.graph[e.target()], StNode::Entity(_)))
            .map(|e| self.dense[e.target().index()])
    }

    /// The place that `Contains` an entity.
    pub(super) fn container_of(&self, node: NodeIndex) -> Option<u32> {
        self.graph
            .edges_directed(node, petgraph::Direction::Incoming)
            .find(|e| e.weight().kind == RelationKind::Contains)
            .map(|e| self.dense[e.source().index()])
    }

    /// Every edge as (from id, to id, payload) in creation order, for dumps and dashboards.
    pub fn relations(&self) -> impl Iterator<Item = (&str, &str, &StEdge)> {
        self.graph.edge_references().map(|e| {
            (
                self.node_id(e.source()),
                self.node_id(e.target()),
                e.weight(),
            )
        })
    }

    pub(super) fn node_id(&self, n: NodeIndex) -> &str {
        match &self.graph[n] {
            StNode::Place(p) => &p.place_id,
            StNode::Entity(e) => &e.entity_id,
        }
    }

    pub fn place_of_entity(&self, entity_id: &str) -> Option<&str> {
        let &ek = self.entity_index.get(entity_id)?;
        self.container_of(self.entities[ek as usize])
            .map(|k| self.place(k).place_id.as_str())
    }
}
