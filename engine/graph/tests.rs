//! Acceptance tests of issue 3 for the ST graph.

use proptest::prelude::*;

use super::*;
use crate::state::GraphConfig;

fn obs(id: &str, x: f64, y: f64, step: u32, tokens: &[&str]) -> PlaceObservation {
    PlaceObservation {
        observation_id: id.into(),
        position: [x, y],
        step,
        tokens: tokens.iter().map(|s| s.to_string()).collect(),
        floor: 0,
    }
}

fn ent(category: &str, x: f64, y: f64, id: &str) -> EntityObservation {
    EntityObservation {
        category: category.into(),
        aliases: vec![],
        position: [x, y],
        confidence: 0.9,
        observation_id: id.into(),
        floor: 0,
    }
}

fn graph() -> StGraph {
    StGraph::new(&GraphConfig::default()).expect("default config is valid")
}

fn place_target(id: &str) -> FailureTarget {
    FailureTarget::Place {
        place_id: id.into(),
    }
}

#[test]
fn place_merge_radius_is_strict_at_075() {
    let mut g = graph();
    g.consolidate(&obs("ob-1", 0.0, 0.0, 1, &[]), &[])
        .expect("first");
    let r = g
        .consolidate(&obs("ob-2", 0.74, 0.0, 2, &[]), &[])
        .expect("near");
    assert!(!r.new_place);
    assert_eq!(r.place_id, "pl-0001");
    let p = g.place_by_id("pl-0001").expect("exists");
    assert!(
        (p.position[0] - 0.37).abs() < 1e-12,
        "mean of merged positions"
    );
    assert_eq!(p.observation_ids, ["ob-1", "ob-2"]);

    let mut g = graph();
    g.consolidate(&obs("ob-1", 0.0, 0.0, 1, &[]), &[])
        .expect("first");
    let r = g
        .consolidate(&obs("ob-2", 0.76, 0.0, 2, &[]), &[])
        .expect("far");
    assert!(r.new_place);
    assert_eq!(r.place_id, "pl-0002");
    assert_eq!(g.neighbors("pl-0001"), ["pl-0002"]);
    assert_eq!(g.neighbors("pl-0002"), ["pl-0001"]);
}

#[test]
fn entity_merge_radius_is_strict_at_100_and_per_category() {
    let mut g = graph();
    let a = g
        .consolidate(
            &obs("ob-1", 0.0, 0.0, 1, &[]),
            &[ent("chair", 2.0, 0.0, "ob-1")],
        )
        .expect("a");
    let b = g
        .consolidate(
            &obs("ob-2", 0.1, 0.0, 2, &[]),
            &[ent("chair", 2.99, 0.0, "ob-2")],
        )
        .expect("b");
    assert_eq!(a.entity_ids, b.entity_ids, "0.99 m merges");
    assert!(b.new_entity_ids.is_empty());
    let e = g.entity_by_id("en-0001").expect("exists");
    assert_eq!(e.supporting_views, ["ob-1", "ob-2"]);
    assert!(
        (e.position[0] - 2.495).abs() < 1e-9,
        "equal confidences: midpoint, got {}",
        e.position[0]
    );

    let mut g = graph();
    g.consolidate(
        &obs("ob-1", 0.0, 0.0, 1, &[]),
        &[ent("chair", 2.0, 0.0, "ob-1")],
    )
    .expect("a");
    let c = g
        .consolidate(
            &obs("ob-2", 0.1, 0.0, 2, &[]),
            &[ent("chair", 3.01, 0.0, "ob-2")],
        )
        .expect("c");
    assert_eq!(c.new_entity_ids, ["en-0002"], "1.01 m is a new entity");
    let d = g
        .consolidate(
            &obs("ob-3", 0.1, 0.0, 3, &[]),
            &[ent("table", 2.0, 0.0, "ob-3")],
        )
        .expect("d");
    assert_eq!(
        d.new_entity_ids,
        ["en-0003"],
        "another category never merges"
    );
    assert_eq!(g.counts().entities, 3);
    assert_eq!(g.place_of_entity("en-0003"), Some("pl-0001"));
}

#[test]
fn bad_numbers_are_errors_not_panics() {
    let mut g = graph();
    assert!(matches!(
        g.consolidate(&obs("ob-1", f64::NAN, 0.0, 1, &[]), &[]),
        Err(GraphError::NonFinite { .. })
    ));
    assert!(
        g.consolidate(
            &obs("ob-1", 0.0, 0.0, 1, &[]),
            &[ent("x", f64::INFINITY, 0.0, "ob-1")]
        )
        .is_err()
    );
    assert_eq!(g.counts().places, 0, "nothing changes on error");
    let cfg = GraphConfig {
        place_merge_m: 0.0,
        ..GraphConfig::default()
    };
    assert!(matches!(
        StGraph::new(&cfg),
        Err(GraphError::BadConfig { .. })
    ));
    assert!(matches!(
        g.annotate_failure(&place_target("pl-0042"), "todo-1", "collision", 1, "ev-1"),
        Err(GraphError::UnknownPlace(_))
    ));
}

/// Four places 2 m apart on a line (a NavigableTo chain), queried at step 40 for
/// "find the chair in the kitchen".
fn ranking_graph() -> StGraph {
    let mut g = graph();
    g.consolidate(
        &obs("ob-1", 0.0, 0.0, 0, &["kitchen"]),
        &[ent("chair", 0.0, 0.5, "ob-1")],
    )
    .expect("p1");
    g.consolidate(&obs("ob-2", 2.0, 0.0, 10, &["hallway"]), &[])
        .expect("p2");
    g.consolidate(
        &obs("ob-3", 4.0, 0.0, 20, &["kitchen"]),
        &[
            ent("table", 4.0, 0.5, "ob-3"),
            ent("sink", 4.0, -0.5, "ob-3"),
        ],
    )
    .expect("p3");
    g.consolidate(
        &obs("ob-4", 6.0, 0.0, 40, &["bedroom"]),
        &[ent("bed", 6.0, 0.5, "ob-4")],
    )
    .expect("p4");
    g
}

const QUERY: RetrievalQuery<'static> = RetrievalQuery {
    subgoal_key: "todo-1",
    text: "find the chair in the kitchen",
    now_step: 40,
    agent_xy: None,
    current_place: None,
};

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-5
}

#[test]
fn readout_leaves_out_the_current_place_and_adds_its_neighbours() {
    // Same chain pl-0001 - pl-0002 - pl-0003 - pl-0004 and scores as the hand-computed
    // ranking below (1.225, 0.106066, 0.651476, 0.45); one seed, room for four places.
    let mut g = ranking_graph();
    g.config.retrieval_seeds = 1;
    g.config.retrieval_place_limit = 4;
    let at_end = RetrievalQuery {
        current_place: Some("pl-0004"),
        ..QUERY
    };
    let set = g.retrieve(&at_end);
    // Seed pl-0001; pl-0003 is two hops from it but one from where the agent stands.
    assert_eq!(set.place_ids(), ["pl-0001", "pl-0003", "pl-0002"]);
    assert_eq!(set.places[1].via.as_deref(), Some("pl-0004"));
    assert_eq!(set.places[2].via.as_deref(), Some("pl-0001"));
    // Standing at the best place: it is not its own memory; the next best seeds.
    let at_best = RetrievalQuery {
        current_place: Some("pl-0001"),
        ..QUERY
    };
    let set = g.retrieve(&at_best);
    assert_eq!(set.place_ids()[0], "pl-0003");
    assert!(!set.place_ids().contains(&"pl-0001"));
}

#[test]
fn hand_computed_ranking_matches() {
    // Token sets: pl-0001 {kitchen, chair}, pl-0002 {hallway}, pl-0003 {kitchen, table,
    // sink}, pl-0004 {bedroom, bed}. N = 4; df(kitchen) = 2, every other token df = 1.
    //   idf(df=1) = ln(5/2) + 1 = 1.916291,  idf(df=2) = ln(5/3) + 1 = 1.510826
    // Query tokens (stop words dropped): chair, kitchen -> q = (1.916291, 1.510826),
    //   |q| = sqrt(3.672171 + 2.282595) = 2.440239
    // R(pl-0001) = 1 (same vector as q)
    // R(pl-0003) = 1.510826^2 / (2.440239 * sqrt(2.282595 + 2 * 3.672171))
    //            = 2.282595 / (2.440239 * 3.102731) = 0.301476
    // R(pl-0002) = R(pl-0004) = 0
    // C = 2^(-(40 - last_seen) / 20): 0.25, 0.353553, 0.5, 1.0
    // A = e / (1 + e) with e = 1, 0, 2, 1: 0.5, 0, 0.666667, 0.5
    // s = R + 0.3 C + 0.3 A:
    //   pl-0001 = 1 + 0.075 + 0.15 = 1.225
    //   pl-0002 = 0.106066
    //   pl-0003 = 0.301476 + 0.15 + 0.2 = 0.651476
    //   pl-0004 = 0.3 + 0.15 = 0.45
    let g = ranking_graph();
    let expect = [
        ("pl-0001", 1.0, 1.225),
        ("pl-0002", 0.0, 0.106066),
        ("pl-0003", 0.301476, 0.651476),
        ("pl-0004", 0.0, 0.45),
    ];
    for (id, r, s) in expect {
        let sc = g.score_place(id, &QUERY).expect("known place");
        assert!(close(sc.relevance, r) && close(sc.total, s), "{id}: {sc:?}");
    }
    let set = g.retrieve(&QUERY);
    // Seeds pl-0001, pl-0003, pl-0004; pl-0002 joins as the only unseen neighbour.
    assert_eq!(
        set.place_ids(),
        ["pl-0001", "pl-0003", "pl-0004", "pl-0002"]
    );
    assert_eq!(set.places[3].role, PlaceRole::Neighbor);
    assert_eq!(set.places[3].via.as_deref(), Some("pl-0001"));
    assert_eq!(set.places[0].entities[0].category, "chair");
    assert!(set.evidence_ids.contains(&"ob-1".to_string()));
    let links: Vec<_> = set
        .relations
        .iter()
        .map(|r| (r.from.as_str(), r.to.as_str()))
        .collect();
    assert_eq!(
        links,
        [
            ("pl-0001", "pl-0002"),
            ("pl-0003", "pl-0004"),
            ("pl-0003", "pl-0002")
        ]
    );
    let text = set.render_text();
    // 1.225 prints as 1.22 (it is 1.22499.. in binary).
    assert!(
        text.contains("[pl-0001] seed s=1.22 (R 1.00 C 0.25 A 0.50 fail 0)"),
        "{text}"
    );
    assert!(text.contains("[pl-0002] next to pl-0001"), "{text}");
}

#[test]
fn failures_penalise_and_the_penalty_caps_at_one() {
    let mut g = ranking_graph();
    let pl1 = place_target("pl-0001");
    // One applicable failure: pl-0001 = 1.225 - 0.5 = 0.725, still above pl-0003 (0.651476).
    g.annotate_failure(&pl1, "todo-1", "unreachable_target", 41, "ev-000001")
        .expect("annotate");
    assert!(close(
        g.score_place("pl-0001", &QUERY).expect("p").total,
        0.725
    ));
    assert_eq!(g.retrieve(&QUERY).place_ids()[0], "pl-0001");
    // A failure under another subgoal does not apply.
    g.annotate_failure(&pl1, "todo-2", "collision", 42, "ev-000002")
        .expect("annotate");
    assert_eq!(g.applicable_failures("pl-0001", "todo-1"), Ok(1));
    // Two: 1.225 - 1.0 = 0.225 -> order pl-0003 (0.651), pl-0004 (0.45), pl-0001 (0.225).
    g.annotate_failure(
        &FailureTarget::Entity {
            entity_id: "en-0001".into(),
        },
        "todo-1",
        "inconsistent_grounding",
        43,
        "ev-000003",
    )
    .expect("entity annotation counts for its place");
    assert_eq!(
        g.retrieve(&QUERY).place_ids()[..3],
        ["pl-0003", "pl-0004", "pl-0001"]
    );
    // Three (a failed traverse into pl-0001): min(1.5, 1.0) = 1.0, score unchanged.
    g.annotate_failure(
        &FailureTarget::Relation {
            from: "pl-0002".into(),
            to: "pl-0001".into(),
        },
        "todo-1",
        "no_progress",
        44,
        "ev-000004",
    )
    .expect("relation");
    let sc = g.score_place("pl-0001", &QUERY).expect("p");
    assert_eq!(sc.applicable_failures, 3);
    assert!(close(sc.penalty, 1.0) && close(sc.total, 0.225), "{sc:?}");
    let set = g.retrieve(&QUERY);
    let p1 = set
        .places
        .iter()
        .find(|p| p.place_id == "pl-0001")
        .expect("still retrieved");
    assert_eq!(p1.failures.len(), 3);
    assert!(set.render_text().contains("failed here: "));
    assert!(
        g.annotate_failure(
            &FailureTarget::Relation {
                from: "pl-0001".into(),
                to: "pl-0004".into()
            },
            "todo-1",
            "x",
            1,
            "ev"
        )
        .is_err(),
        "no such edge"
    );
    assert_eq!(g.counts().failure_annotations, 4);
    let all = g.all_annotations();
    assert_eq!(all.len(), 4);
    assert!(all.iter().any(|(t, a)| *t
        == FailureTarget::Relation {
            from: "pl-0002".into(),
            to: "pl-0001".into()
        }
        && a.failure_type == "no_progress"));
}

#[test]
fn relations_are_typed_and_not_duplicated() {
    let mut g = ranking_graph();
    // Walk back to pl-0003 and see the table again: no new edges, counts updated.
    let before = g.counts().edges;
    g.consolidate(
        &obs("ob-5", 4.1, 0.0, 41, &[]),
        &[ent("table", 4.0, 0.6, "ob-5")],
    )
    .expect("revisit");
    assert_eq!(g.counts().edges, before);
    // 3 place pairs x 2 directions + 4 Contains + 4 ObservedFrom.
    assert_eq!(before, 6 + 4 + 4);
    let kinds = |k: RelationKind| g.relations().filter(|(_, _, e)| e.kind == k).count();
    assert_eq!(
        (
            kinds(RelationKind::NavigableTo),
            kinds(RelationKind::Contains),
            kinds(RelationKind::ObservedFrom)
        ),
        (6, 4, 4)
    );
    let seen = g.relations().find(|(a, b, e)| {
        *a == "en-0002" && *b == "pl-0003" && e.kind == RelationKind::ObservedFrom
    });
    assert_eq!(
        seen.map(|(_, _, e)| (e.first_step, e.last_step, e.count)),
        Some((20, 41, 2))
    );
    let p3 = g.place_by_id("pl-0003").expect("p3");
    assert_eq!(
        (p3.visits, p3.last_seen, p3.waypoints.len()),
        (2, 41, 1),
        "0.1 m is under the waypoint spacing"
    );
    assert_eq!(
        g.entity_by_id("en-0002").map(|e| e.supporting_views.len()),
        Some(2)
    );
}

#[test]
fn annotation_decays_and_reinforces() {
    let mut g = ranking_graph();
    let t = place_target("pl-0002");
    let w = |g: &StGraph| g.annotations(&t).expect("known")[0].weight;
    assert_eq!(
        g.annotate_failure(&t, "todo-1", "collision", 5, "ev-000001"),
        Ok(AnnotationOutcome::Created)
    );
    assert_eq!(w(&g), 1.0);
    g.on_subgoal_change("todo-1");
    assert_eq!(w(&g), 1.0, "same subgoal: no decay");
    assert_eq!(g.on_subgoal_change("todo-2"), 1);
    assert_eq!(w(&g), 0.5);
    assert_eq!(
        g.on_subgoal_change("todo-2"),
        0,
        "repeating the subgoal is not another change"
    );
    assert_eq!(
        g.applicable_failures("pl-0002", "todo-1"),
        Ok(1),
        "0.5 is still applicable"
    );
    g.on_subgoal_change("todo-3");
    assert_eq!(w(&g), 0.25);
    assert_eq!(
        g.applicable_failures("pl-0002", "todo-1"),
        Ok(0),
        "below 0.5"
    );
    // Recurrence: same type, target and subgoal -> one stronger annotation.
    assert_eq!(
        g.annotate_failure(&t, "todo-1", "collision", 9, "ev-000007"),
        Ok(AnnotationOutcome::Reinforced)
    );
    assert_eq!(w(&g), 0.75);
    g.annotate_failure(&t, "todo-1", "collision", 12, "ev-000009")
        .expect("again");
    assert_eq!(w(&g), 1.0, "capped");
    let a = &g.annotations(&t).expect("known")[0];
    assert_eq!(a.event_ids, ["ev-000001", "ev-000007", "ev-000009"]);
    assert_eq!((a.first_step, a.step), (5, 12));
    assert_eq!(g.counts().failure_annotations, 1);
    // Newer evidence (the agent got there after all) decays it.
    assert_eq!(g.contradict(&t), Ok(1));
    assert_eq!(w(&g), 0.5);
    // The subgoal the annotation belongs to does not decay on a change to itself.
    g.on_subgoal_change("todo-1");
    assert_eq!(w(&g), 0.5);
}

#[test]
fn expansion_respects_small_limits() {
    let cfg = GraphConfig {
        retrieval_seeds: 1,
        retrieval_place_limit: 2,
        ..GraphConfig::default()
    };
    let mut g = StGraph::new(&cfg).expect("cfg");
    // Walk 0 -> 2 -> 4 and back to 2: the middle place is the newest and has two neighbours.
    for (i, x) in [0.0, 2.0, 4.0, 2.0].iter().enumerate() {
        g.consolidate(&obs(&format!("ob-{i}"), *x, 0.0, i as u32, &["room"]), &[])
            .expect("c");
    }
    assert_eq!(g.place_by_id("pl-0002").map(|p| p.visits), Some(2));
    // Every place has R = 1 (same single token); C decides: pl-0002 seen at 3 (C = 1),
    // pl-0003 at 2 (C = 2^(-1/20)), pl-0001 at 0 (C = 2^(-3/20)). One slot is left after
    // the seed, so only the better neighbour, pl-0003, joins.
    let q = RetrievalQuery {
        subgoal_key: "g",
        text: "room",
        now_step: 3,
        agent_xy: Some([0.0, 0.0]),
        current_place: None,
    };
    let set = g.retrieve(&q);
    assert_eq!(set.place_ids(), ["pl-0002", "pl-0003"]);
    assert!(close(set.places[1].distance_m.expect("agent given"), 4.0));
    let none = StGraph::new(&GraphConfig {
        retrieval_place_limit: 0,
        ..GraphConfig::default()
    })
    .expect("cfg");
    assert!(none.retrieve(&q).places.is_empty());
}

#[test]
fn rendered_text_is_bounded_independent_of_graph_size() {
    let cfg = GraphConfig::default();
    let bound = max_rendered_chars(&cfg);
    for n in [200, 3000] {
        let (g, _) = crate::perf::retrieval::synthetic_graph(n, &cfg).expect("synthetic");
        let q = RetrievalQuery {
            subgoal_key: "todo-1",
            text: "find the chair in the kitchen",
            now_step: 10 * n as u32,
            agent_xy: None,
            current_place: None,
        };
        let set = g.retrieve(&q);
        assert_eq!(set.places.len(), 5);
        assert!(set.render_text().chars().count() <= bound);
    }
    // Hostile strings are clipped, not echoed.
    let mut g = graph();
    let long = "x".repeat(5000);
    g.consolidate(
        &obs(&long, 0.0, 0.0, 1, &[&long]),
        &[ent(&long, 0.0, 0.0, &long)],
    )
    .expect("c");
    let q = RetrievalQuery {
        subgoal_key: &long,
        text: &long,
        now_step: 1,
        agent_xy: None,
        current_place: None,
    };
    assert!(g.retrieve(&q).render_text().chars().count() <= bound);
}

/// Brute force over every place: the pruned retrieval must pick the same seeds.
fn brute_force_seeds(g: &StGraph, q: &RetrievalQuery<'_>, k: usize) -> Vec<String> {
    let mut all: Vec<(f64, usize, String)> = g
        .places()
        .enumerate()
        .map(|(i, p)| {
            (
                g.score_place(&p.place_id, q)
                    .map_or(f64::NEG_INFINITY, |s| s.total),
                i,
                p.place_id.clone(),
            )
        })
        .collect();
    all.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    all.into_iter().take(k).map(|x| x.2).collect()
}

const WORDS: &[&str] = &[
    "kitchen", "hall", "chair", "sofa", "bed", "door", "lamp", "sink",
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn retrieval_is_bounded_and_matches_brute_force(
        steps in prop::collection::vec((0.0f64..12.0, 0.0f64..12.0, 0usize..8, prop::collection::vec((0usize..8, -1.0f64..1.0, -1.0f64..1.0), 0..3)), 1..80),
        seeds in 0usize..6,
        limit in 0usize..8,
        query in prop::collection::vec(0usize..8, 0..4),
        failures in prop::collection::vec(0usize..80, 0..6),
    ) {
        let cfg = GraphConfig { retrieval_seeds: seeds, retrieval_place_limit: limit, ..GraphConfig::default() };
        let mut g = StGraph::new(&cfg).expect("cfg");
        for (i, (x, y, w, es)) in steps.iter().enumerate() {
            let entities: Vec<_> = es.iter().map(|(c, dx, dy)| ent(WORDS[*c], x + dx, y + dy, "ob")).collect();
            g.consolidate(&obs(&format!("ob-{i}"), *x, *y, i as u32, &[WORDS[*w]]), &entities).expect("c");
        }
        let n = g.counts().places;
        for f in failures {
            let id = format!("pl-{:04}", f % n + 1);
            g.annotate_failure(&place_target(&id), "g", "collision", 0, "ev").expect("known");
        }
        let text: Vec<&str> = query.iter().map(|&i| WORDS[i]).collect();
        let q = RetrievalQuery { subgoal_key: "g", text: &text.join(" "), now_step: steps.len() as u32, agent_xy: None, current_place: None };
        let set = g.retrieve(&q);
        let ids = set.place_ids();
        prop_assert!(ids.len() <= limit);
        let mut uniq = ids.clone();
        uniq.sort();
        uniq.dedup();
        prop_assert_eq!(uniq.len(), ids.len());
        let k = seeds.min(limit).min(n);
        let seed_ids: Vec<String> = set.places.iter().filter(|p| p.role == PlaceRole::Seed).map(|p| p.place_id.clone()).collect();
        prop_assert_eq!(seed_ids, brute_force_seeds(&g, &q, k));
        for p in set.places.iter().filter(|p| p.role == PlaceRole::Neighbor) {
            let via = p.via.as_deref().expect("neighbour has a seed");
            prop_assert!(g.neighbors(via).contains(&p.place_id.as_str()));
        }
    }

    #[test]
    fn default_limits_never_exceed_five(
        xs in prop::collection::vec((0.0f64..30.0, 0.0f64..30.0), 1..150),
    ) {
        let mut g = graph();
        for (i, (x, y)) in xs.iter().enumerate() {
            g.consolidate(&obs(&format!("ob-{i}"), *x, *y, i as u32, &["hall"]), &[]).expect("c");
        }
        let q = RetrievalQuery { subgoal_key: "g", text: "hall", now_step: xs.len() as u32, agent_xy: None, current_place: None };
        prop_assert!(g.retrieve(&q).places.len() <= 5);
    }
}

#[test]
fn places_and_entities_on_different_floors_do_not_merge_and_the_text_names_the_floor() {
    let mut g = graph();
    g.consolidate(
        &obs("ob-1", 2.0, 1.0, 1, &[]),
        &[ent("bed", 3.0, 1.0, "ob-1")],
    )
    .expect("ground floor");
    let text = |g: &mut StGraph| {
        let q = RetrievalQuery {
            subgoal_key: "todo-1",
            text: "bed",
            now_step: 3,
            agent_xy: Some([2.0, 1.0]),
            current_place: None,
        };
        g.retrieve(&q).render_text()
    };
    assert!(
        !text(&mut g).contains("on floor"),
        "one floor reads as before"
    );
    // Straight above, 0.1 m over: another place, and another bed.
    let up = PlaceObservation {
        floor: 1,
        ..obs("ob-2", 2.1, 1.0, 2, &[])
    };
    let bed_up = EntityObservation {
        floor: 1,
        ..ent("bed", 3.0, 1.0, "ob-2")
    };
    let r = g.consolidate(&up, &[bed_up]).expect("upper floor");
    assert!(r.new_place, "no merge across floors");
    assert_eq!(r.new_entity_ids, vec!["en-0002".to_string()]);
    assert_eq!(g.place_by_id("pl-0002").unwrap().floor, 1);
    assert_eq!(g.entity_by_id("en-0002").unwrap().floor, 1);
    let t = text(&mut g);
    assert!(t.contains("on floor 1") && t.contains("on floor 0"), "{t}");
    // Back downstairs at the first place: it merges there.
    let again = g
        .consolidate(&obs("ob-3", 2.0, 1.1, 3, &[]), &[])
        .expect("back");
    assert_eq!(again.place_id, "pl-0001");
}
