//! Task-conditioned retrieval (paper §3.2, Appendix "Memory retrieval"):
//!
//! `s(v|g) = R + recency_weight * C + salience_weight * A - min(failure_penalty * n, penalty_cap)`
//!
//! - R: cosine between the subgoal's and the place's token vectors, each token weighted
//!   by the graph-local IDF of [`idf`] (place vectors are binary: a token is either among
//!   the words seen at a place or not; subgoal vectors use term counts).
//! - C = exp(-ln 2 * (now - last_seen) / recency_half_life_steps), in (0, 1].
//! - A = e / (1 + e) with e the number of entities the place `Contains`, in [0, 1).
//! - n: applicable failure annotations of the place for this subgoal (see
//!   [`StGraph::applicable_failures`]).
//!
//! Speed: an inverted index (token -> places) yields the only places with R > 0. They
//! are visited word by word, rarest word first, and a place is scored exactly only if
//! an upper bound on its score (Cauchy-Schwarz on the words not yet visited, plus its
//! own C and A) could beat the current k-th best (MaxScore pruning). Every other place
//! has R = 0, so its score is at most `recency_weight * C(last_seen) + salience_weight *
//! A_max`; those are visited newest first (a `last_seen`-ordered set) and the walk stops
//! as soon as the k-th best score beats that bound. Both prunings only skip places that
//! provably cannot enter the top k (a proptest checks against brute force). Ties
//! break towards the older place id, so results are deterministic.

use std::collections::HashMap;

use serde::Serialize;

use super::stgraph::StGraph;
use super::text::{idf, tokenize};
use super::types::{FailureAnnotation, RelationKind};

/// Longest subgoal text a retrieval set keeps (and its rendering prints).
pub const MAX_SUBGOAL_CHARS: usize = 160;

/// What to retrieve for: the active subgoal's key (the one failure annotations were
/// made under) and its text, the current decision step and, optionally, where the agent
/// is (only used to report distances).
#[derive(Debug, Clone, Copy)]
pub struct RetrievalQuery<'a> {
    pub subgoal_key: &'a str,
    pub text: &'a str,
    pub now_step: u32,
    pub agent_xy: Option<[f64; 2]>,
    /// The place the agent stands at: what it shows is already in the current views, so
    /// the readout leaves it out and adds its navigable neighbours (+1 hop) instead, as
    /// the authors' implementation does.
    pub current_place: Option<&'a str>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ScoreBreakdown {
    pub relevance: f64,
    pub recency: f64,
    pub salience: f64,
    pub applicable_failures: u32,
    pub penalty: f64,
    pub total: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PlaceRole {
    Seed,
    Neighbor,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RetrievedEntity {
    pub entity_id: String,
    pub category: String,
    pub aliases: Vec<String>,
    pub position: [f64; 2],
    pub confidence: f64,
    /// Newest supporting views, at most `retrieval_evidence_per_place`.
    pub supporting_views: Vec<String>,
    pub last_seen: u32,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RetrievedPlace {
    pub place_id: String,
    pub role: PlaceRole,
    /// For a neighbour: the seed it was reached from.
    pub via: Option<String>,
    pub position: [f64; 2],
    /// The floor it is on (the start's is 0).
    pub floor: usize,
    /// Straight-line distance in the plane, whatever the floor.
    pub distance_m: Option<f64>,
    pub score: ScoreBreakdown,
    /// Subgoal words first, then the most distinctive; at most `retrieval_tokens_per_place`.
    pub tokens: Vec<String>,
    /// Subgoal-matching categories first, then by confidence; bounded.
    pub entities: Vec<RetrievedEntity>,
    pub waypoints: Vec<[f64; 2]>,
    /// Newest observations of the place, bounded.
    pub observation_ids: Vec<String>,
    /// Applicable failures, strongest first, bounded.
    pub failures: Vec<FailureAnnotation>,
    pub first_seen: u32,
    pub last_seen: u32,
    pub visits: u32,
    pub entity_count: u32,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RetrievedRelation {
    pub kind: RelationKind,
    pub from: String,
    pub to: String,
    pub failures: Vec<FailureAnnotation>,
}

/// The retrieval set R_t: at most `retrieval_place_limit` places with their entities,
/// waypoints, relations among them and the evidence ids that support them.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RetrievalSet {
    pub subgoal_key: String,
    pub subgoal_text: String,
    pub now_step: u32,
    pub places: Vec<RetrievedPlace>,
    pub relations: Vec<RetrievedRelation>,
    /// Every observation id listed above, deduplicated, in order of appearance.
    pub evidence_ids: Vec<String>,
}

impl RetrievalSet {
    pub fn place_ids(&self) -> Vec<&str> {
        self.places.iter().map(|p| p.place_id.as_str()).collect()
    }
}

/// Precomputed query side of the score.
pub(super) struct Scorer<'g> {
    g: &'g StGraph,
    /// (token id, tf * idf) for query tokens the graph knows.
    weights: Vec<(u32, f64)>,
    norm: f64,
    /// idf of every vocabulary token, computed once per query.
    idf: Vec<f64>,
    now: u32,
    failures: HashMap<u32, Vec<&'g FailureAnnotation>>,
}

impl<'g> Scorer<'g> {
    pub(super) fn new(g: &'g StGraph, q: &RetrievalQuery<'_>) -> Self {
        let n = g.places.len();
        let mut tf: HashMap<String, f64> = HashMap::new();
        for t in tokenize(q.text) {
            *tf.entry(t).or_default() += 1.0;
        }
        let mut weights = Vec::new();
        let mut norm2 = 0.0;
        for (word, c) in &tf {
            let id = g.vocab.get(word);
            let df = id.map_or(0, |t| g.postings[t as usize].len());
            let w = c * idf(n, df);
            norm2 += w * w;
            if let Some(t) = id.filter(|_| df > 0) {
                weights.push((t, w));
            }
        }
        weights.sort_by_key(|&(t, _)| t);
        let idf = (0..g.vocab.len())
            .map(|t| idf(n, g.postings.get(t).map_or(0, Vec::len)))
            .collect();
        Self {
            g,
            weights,
            norm: norm2.sqrt(),
            idf,
            now: q.now_step,
            failures: g.applicable_by_place(q.subgoal_key),
        }
    }

    fn relevance(&self, k: u32) -> f64 {
        if self.norm == 0.0 || self.weights.is_empty() {
            return 0.0;
        }
        let toks = &self.g.place_tokens[k as usize];
        let mut dot = 0.0;
        let mut norm2 = 0.0;
        for &t in toks {
            let w = self.idf[t as usize];
            norm2 += w * w;
            if let Ok(i) = self.weights.binary_search_by_key(&t, |&(qt, _)| qt) {
                dot += self.weights[i].1 * w;
            }
        }
        if dot == 0.0 {
            0.0
        } else {
            dot / (self.norm * norm2.sqrt())
        }
    }

    fn recency(&self, last_seen: u32) -> f64 {
        let age = self.now.saturating_sub(last_seen) as f64;
        (-std::f64::consts::LN_2 * age / self.g.config.recency_half_life_steps).exp()
    }

    pub(super) fn score(&self, k: u32) -> ScoreBreakdown {
        let hot = self.g.hot[k as usize];
        let cfg = &self.g.config;
        let relevance = self.relevance(k);
        let recency = self.recency(hot.last_seen);
        let e = hot.entity_count as f64;
        let salience = e / (1.0 + e);
        let n = if self.failures.is_empty() {
            0
        } else {
            self.failures.get(&k).map_or(0, Vec::len) as u32
        };
        let penalty = (cfg.failure_penalty * n as f64).min(cfg.penalty_cap);
        let total =
            relevance + cfg.recency_weight * recency + cfg.salience_weight * salience - penalty;
        ScoreBreakdown {
            relevance,
            recency,
            salience,
            applicable_failures: n,
            penalty,
            total,
        }
    }

    fn is_query_token(&self, t: u32) -> bool {
        self.weights.binary_search_by_key(&t, |&(qt, _)| qt).is_ok()
    }
}

/// Higher score first, then the older place.
fn better(a: (f64, u32), b: (f64, u32)) -> bool {
    a.0 > b.0 || (a.0 == b.0 && a.1 < b.1)
}

/// Keeps the best `k` in order; `k` is tiny (the seed count), so insertion is cheapest.
fn push_top(top: &mut Vec<(f64, u32)>, k: usize, item: (f64, u32)) {
    let at = top
        .iter()
        .position(|&x| better(item, x))
        .unwrap_or(top.len());
    if at < k {
        top.insert(at, item);
        top.truncate(k);
    }
}

impl StGraph {
    /// The score of one place for a query (exposed for tests and diagnostics).
    pub fn score_place(&self, place_id: &str, q: &RetrievalQuery<'_>) -> Option<ScoreBreakdown> {
        let &k = self.place_index.get(place_id)?;
        Some(Scorer::new(self, q).score(k))
    }

    /// Top `retrieval_seeds` places by score, then their `NavigableTo` neighbours (best
    /// first) until `retrieval_place_limit` places; see the module doc for the scoring.
    pub fn retrieve(&self, q: &RetrievalQuery<'_>) -> RetrievalSet {
        let cfg = &self.config;
        let limit = cfg.retrieval_place_limit;
        let n_seeds = cfg.retrieval_seeds.min(limit);
        let scorer = Scorer::new(self, q);

        // Places sharing a word with the subgoal, rarest word first (MaxScore): a place
        // first met in the posting list of the j-th word holds none of the rarer words,
        // so Cauchy-Schwarz bounds its R by |q restricted to words j..| / |q|. With its
        // C and A read from the compact `hot` array, a place whose bound cannot beat the
        // current k-th score is never scored exactly.
        let mut order: Vec<(usize, f64)> = scorer
            .weights
            .iter()
            .map(|&(t, w)| (t as usize, w))
            .collect();
        order.sort_by_key(|&(t, _)| (self.postings[t].len(), t));
        let mut suffix = vec![0.0; order.len() + 1];
        for j in (0..order.len()).rev() {
            suffix[j] = suffix[j + 1] + order[j].1 * order[j].1;
        }
        let mut is_candidate = vec![false; self.places.len()];
        let current = q
            .current_place
            .and_then(|id| self.place_index.get(id).copied());
        if let Some(c) = current {
            // Marked as seen so neither walk below scores it.
            is_candidate[c as usize] = true;
        }
        let mut top: Vec<(f64, u32)> = Vec::with_capacity(n_seeds + 1);
        for (j, &(t, _)) in order.iter().enumerate() {
            let r_bound = if scorer.norm > 0.0 {
                suffix[j].sqrt() / scorer.norm
            } else {
                0.0
            };
            for &k in &self.postings[t] {
                if std::mem::replace(&mut is_candidate[k as usize], true) || n_seeds == 0 {
                    continue;
                }
                if top.len() == n_seeds {
                    let hot = self.hot[k as usize];
                    let e = hot.entity_count as f64;
                    let bound = r_bound
                        + cfg.recency_weight * scorer.recency(hot.last_seen)
                        + cfg.salience_weight * e / (1.0 + e);
                    // The margin absorbs rounding: pruning must never drop a tie.
                    if top[n_seeds - 1].0 > bound + 1e-9 {
                        continue;
                    }
                }
                push_top(&mut top, n_seeds, (scorer.score(k).total, k));
            }
        }
        let m = self.max_entity_count as f64;
        let salience_bound = cfg.salience_weight * m / (1.0 + m);
        for &(last_seen, k) in self.recency.iter().rev() {
            if n_seeds == 0 {
                break;
            }
            if top.len() == n_seeds {
                let bound = cfg.recency_weight * scorer.recency(last_seen) + salience_bound;
                if top[n_seeds - 1].0 > bound + 1e-9 {
                    break;
                }
            }
            if !is_candidate[k as usize] {
                push_top(&mut top, n_seeds, (scorer.score(k).total, k));
            }
        }

        let seeds: Vec<u32> = top.iter().map(|&(_, k)| k).collect();
        let mut neighbours: Vec<(f64, u32, u32)> = Vec::new();
        for &s in seeds.iter().chain(current.iter()) {
            for nb in self.navigable_neighbors(s) {
                if Some(nb) != current
                    && !seeds.contains(&nb)
                    && !neighbours.iter().any(|&(_, x, _)| x == nb)
                {
                    neighbours.push((scorer.score(nb).total, nb, s));
                }
            }
        }
        neighbours.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
        neighbours.truncate(limit.saturating_sub(seeds.len()));

        let mut chosen: Vec<(u32, PlaceRole, Option<u32>)> =
            seeds.iter().map(|&k| (k, PlaceRole::Seed, None)).collect();
        chosen.extend(
            neighbours
                .iter()
                .map(|&(_, k, via)| (k, PlaceRole::Neighbor, Some(via))),
        );
        self.assemble(&scorer, q, &chosen)
    }

    fn assemble(
        &self,
        scorer: &Scorer<'_>,
        q: &RetrievalQuery<'_>,
        chosen: &[(u32, PlaceRole, Option<u32>)],
    ) -> RetrievalSet {
        let cfg = &self.config;
        let mut evidence_ids: Vec<String> = Vec::new();
        let mut note = |id: &String| {
            if !evidence_ids.contains(id) {
                evidence_ids.push(id.clone());
            }
        };
        let mut places = Vec::with_capacity(chosen.len());
        for &(k, role, via) in chosen {
            let p = self.place(k);
            let mut toks: Vec<u32> = self.place_tokens[k as usize].clone();
            toks.sort_by(|&a, &b| {
                let (qa, qb) = (scorer.is_query_token(a), scorer.is_query_token(b));
                qb.cmp(&qa)
                    .then(
                        self.postings[a as usize]
                            .len()
                            .cmp(&self.postings[b as usize].len()),
                    )
                    .then(self.vocab.word(a).cmp(self.vocab.word(b)))
            });
            toks.truncate(cfg.retrieval_tokens_per_place);

            let query_words: Vec<String> = tokenize(q.text);
            let mut ents: Vec<u32> = self.contained_entities(k).collect();
            let matches = |ek: u32| {
                tokenize(&self.entity(ek).category)
                    .iter()
                    .any(|w| query_words.contains(w))
            };
            ents.sort_by(|&a, &b| {
                matches(b)
                    .cmp(&matches(a))
                    .then(
                        self.entity(b)
                            .confidence
                            .total_cmp(&self.entity(a).confidence),
                    )
                    .then(a.cmp(&b))
            });
            ents.truncate(cfg.retrieval_entities_per_place);
            let entities: Vec<RetrievedEntity> = ents
                .iter()
                .map(|&ek| {
                    let e = self.entity(ek);
                    RetrievedEntity {
                        entity_id: e.entity_id.clone(),
                        category: e.category.clone(),
                        aliases: e.aliases.iter().take(2).cloned().collect(),
                        position: e.position,
                        confidence: e.confidence,
                        supporting_views: newest(
                            &e.supporting_views,
                            cfg.retrieval_evidence_per_place,
                        ),
                        last_seen: e.last_seen,
                    }
                })
                .collect();

            let observation_ids = newest(&p.observation_ids, cfg.retrieval_evidence_per_place);
            observation_ids.iter().for_each(&mut note);
            entities
                .iter()
                .flat_map(|e| e.supporting_views.iter())
                .for_each(&mut note);

            let mut failures: Vec<FailureAnnotation> = scorer
                .failures
                .get(&k)
                .map(|v| v.iter().map(|a| (*a).clone()).collect())
                .unwrap_or_default();
            failures.sort_by(|a, b| b.weight.total_cmp(&a.weight).then(b.step.cmp(&a.step)));
            failures.truncate(cfg.retrieval_failures_per_place);

            places.push(RetrievedPlace {
                place_id: p.place_id.clone(),
                role,
                via: via.map(|v| self.place(v).place_id.clone()),
                position: p.position,
                floor: p.floor,
                distance_m: q
                    .agent_xy
                    .map(|a| (a[0] - p.position[0]).hypot(a[1] - p.position[1])),
                score: scorer.score(k),
                tokens: toks
                    .iter()
                    .map(|&t| self.vocab.word(t).to_string())
                    .collect(),
                entities,
                waypoints: p.waypoints.clone(),
                observation_ids,
                failures,
                first_seen: p.first_seen,
                last_seen: p.last_seen,
                visits: p.visits,
                entity_count: p.entity_count,
            });
        }

        let mut relations = Vec::new();
        for (i, &(a, _, _)) in chosen.iter().enumerate() {
            for &(b, _, _) in &chosen[i + 1..] {
                let (na, nb) = (self.places[a as usize], self.places[b as usize]);
                if self.find_edge(na, nb, RelationKind::NavigableTo).is_none() {
                    continue;
                }
                let (ia, ib) = (
                    self.place(a).place_id.clone(),
                    self.place(b).place_id.clone(),
                );
                let mut failures = Vec::new();
                for (x, y) in [(na, nb), (nb, na)] {
                    if let Some(e) = self.find_edge(x, y, RelationKind::NavigableTo) {
                        let key = super::stgraph::AnnotKey::Edge(e.index() as u32);
                        failures.extend(self.annotations.get(&key).into_iter().flatten().cloned());
                    }
                }
                failures.truncate(cfg.retrieval_failures_per_place);
                relations.push(RetrievedRelation {
                    kind: RelationKind::NavigableTo,
                    from: ia,
                    to: ib,
                    failures,
                });
            }
        }

        RetrievalSet {
            subgoal_key: q.subgoal_key.to_string(),
            subgoal_text: q.text.chars().take(MAX_SUBGOAL_CHARS).collect(),
            now_step: q.now_step,
            places,
            relations,
            evidence_ids,
        }
    }
}

fn newest(ids: &[String], n: usize) -> Vec<String> {
    ids[ids.len().saturating_sub(n)..]
        .iter()
        .rev()
        .cloned()
        .collect()
}
