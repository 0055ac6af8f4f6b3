//! Criterion bench of ST-graph retrieval on the synthetic graph of `perf::retrieval`.

use criterion::{Criterion, criterion_group, criterion_main};
use harnessvln::graph::RetrievalQuery;
use harnessvln::perf::retrieval::synthetic_graph;
use harnessvln::state::GraphConfig;

fn retrieval(c: &mut Criterion) {
    let config = GraphConfig::default();
    for n in [1_000usize, 10_000, 100_000] {
        let Ok((g, _)) = synthetic_graph(n, &config) else {
            continue;
        };
        let now = g.places().map(|p| p.last_seen).max().unwrap_or(0);
        let q = RetrievalQuery {
            subgoal_key: "todo-1",
            text: "find the chair in the kitchen",
            now_step: now,
            agent_xy: None,
            current_place: None,
        };
        c.bench_function(&format!("retrieve/{n}"), |b| {
            b.iter(|| std::hint::black_box(g.retrieve(&q)))
        });
    }
}

criterion_group!(benches, retrieval);
criterion_main!(benches);
