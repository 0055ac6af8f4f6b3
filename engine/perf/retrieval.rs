//! Consolidation and retrieval timing on a deterministic synthetic graph, for
//! `harnessvln bench retrieval` and the scale figures.
//!
//! The agent walks a boustrophedon over a square grid of 1 m cells (so every
//! observation founds a new place: 1 m > the 0.75 m merge radius), with every fourth
//! step revisiting the previous cell's neighbourhood to exercise merging. Rooms are
//! 6x6-cell blocks, each with a room word; each place sees 0-3 objects drawn from a
//! fixed vocabulary by a fixed-seed generator.

use std::time::Instant;

use serde::Serialize;

use crate::state::GraphConfig;

use crate::graph::{EntityObservation, GraphError, PlaceObservation, RetrievalQuery, StGraph};

const ROOMS: &[&str] = &[
    "kitchen",
    "bedroom",
    "bathroom",
    "hallway",
    "living room",
    "dining room",
    "office",
    "laundry",
    "garage",
    "closet",
    "stairs",
    "balcony",
];
const OBJECTS: &[&str] = &[
    "chair",
    "table",
    "sofa",
    "bed",
    "lamp",
    "plant",
    "tv",
    "sink",
    "toilet",
    "fridge",
    "oven",
    "microwave",
    "cabinet",
    "shelf",
    "bookshelf",
    "desk",
    "door",
    "window",
    "mirror",
    "rug",
    "painting",
    "clock",
    "vase",
    "pillow",
    "towel",
    "shower",
    "bathtub",
    "counter",
    "stool",
    "bench",
    "dresser",
    "wardrobe",
    "nightstand",
    "armchair",
    "ottoman",
    "fireplace",
    "piano",
    "curtain",
    "radiator",
    "washer",
    "dryer",
    "trash can",
    "computer",
    "monitor",
    "keyboard",
    "printer",
    "fan",
    "heater",
    "box",
    "basket",
    "bottle",
    "cup",
    "plate",
    "bowl",
    "kettle",
    "toaster",
    "stove",
    "railing",
];

/// Subgoals the retrieval is timed on (mixed: common, rare and unknown words).
const QUERIES: &[&str] = &[
    "find the chair in the kitchen",
    "walk down the hallway and stop next to the piano",
    "go to the bedroom with the wardrobe",
    "find a toilet",
    "exit through the door near the red umbrella",
    "the sofa in the living room by the fireplace",
];

/// Timings are on-CPU time of the benchmarking thread when the OS reports it (Linux),
/// so a loaded machine does not inflate them with time spent waiting for a core; the
/// wall-clock figures are kept alongside. `clock` says which one the main fields hold.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RetrievalBenchRow {
    pub places: usize,
    pub consolidate_us_per_place: f64,
    /// Mean over the query set.
    pub retrieve_us: f64,
    /// Longest rendered retrieval text over the query set.
    pub rendered_chars: usize,
    pub consolidate_wall_us_per_place: f64,
    pub retrieve_wall_us: f64,
    /// "thread_cpu" or "wall".
    pub clock: &'static str,
}

const MIN_ROUNDS: usize = 20;
const MIN_WINDOW: std::time::Duration = std::time::Duration::from_millis(300);

/// On-CPU nanoseconds of the calling thread (first field of Linux's schedstat).
fn thread_cpu_ns() -> Option<u64> {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()?
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

/// Wall and CPU time of `f`, in microseconds.
fn timed<T>(f: impl FnOnce() -> T) -> (T, f64, Option<f64>) {
    let cpu0 = thread_cpu_ns();
    let t0 = Instant::now();
    let out = f();
    let wall = t0.elapsed().as_secs_f64() * 1e6;
    let cpu = cpu0
        .zip(thread_cpu_ns())
        .map(|(a, b)| b.saturating_sub(a) as f64 / 1e3);
    (out, wall, cpu)
}

/// xorshift64*: fixed seed, no dependency, same sequence on every machine.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Builds the synthetic graph with `places` places; returns it and the number of
/// `consolidate` calls it took.
pub fn synthetic_graph(
    places: usize,
    config: &GraphConfig,
) -> Result<(StGraph, usize), GraphError> {
    let mut g = StGraph::new(config)?;
    let side = ((places as f64).sqrt().ceil() as usize).max(1);
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut step = 0u32;
    let mut calls = 0usize;
    let mut i = 0usize;
    while g.counts().places < places {
        let (row, col) = (i / side, i % side);
        let col = if row % 2 == 0 { col } else { side - 1 - col };
        let (x, y) = (col as f64, row as f64);
        let room = ROOMS[((row / 6) * 7 + col / 6) % ROOMS.len()];
        let n_obj = rng.below(4);
        let entities: Vec<EntityObservation> = (0..n_obj)
            .map(|j| EntityObservation {
                category: OBJECTS[rng.below(OBJECTS.len())].to_string(),
                aliases: Vec::new(),
                position: [x + rng.unit() * 2.0 - 1.0, y + rng.unit() * 2.0 - 1.0],
                confidence: 0.4 + 0.6 * rng.unit(),
                observation_id: format!("ob-{:06}-{j}", step),
                floor: 0,
            })
            .collect();
        step += 1;
        let obs = PlaceObservation {
            observation_id: format!("ob-{step:06}"),
            position: [x, y],
            step,
            tokens: vec![room.to_string()],
            floor: 0,
        };
        g.consolidate(&obs, &entities)?;
        calls += 1;
        if i % 4 == 3 {
            // A second look from 0.3 m away: merges into the place just created.
            step += 1;
            let again = PlaceObservation {
                observation_id: format!("ob-{step:06}"),
                position: [x + 0.3, y],
                step,
                tokens: Vec::new(),
                floor: 0,
            };
            g.consolidate(&again, &[])?;
            calls += 1;
        }
        i += 1;
    }
    Ok((g, calls))
}

/// One row per size: consolidation cost per observation, mean retrieval latency and the
/// longest rendered text.
pub fn run_retrieval_bench(sizes: &[usize]) -> Result<Vec<RetrievalBenchRow>, GraphError> {
    let config = GraphConfig::default();
    let mut rows = Vec::with_capacity(sizes.len());
    for &n in sizes {
        let (built, build_wall, build_cpu) = timed(|| synthetic_graph(n, &config));
        let (g, calls) = built?;
        let per_call = |us: f64| us / calls.max(1) as f64;
        let now = g.places().map(|p| p.last_seen).max().unwrap_or(0);
        let queries: Vec<RetrievalQuery<'_>> = QUERIES
            .iter()
            .map(|q| RetrievalQuery {
                subgoal_key: "todo-1",
                text: q,
                now_step: now,
                agent_xy: Some([0.0, 0.0]),
                current_place: None,
            })
            .collect();
        let rendered_chars = queries
            .iter()
            .map(|q| g.retrieve(q).render_text().chars().count())
            .max()
            .unwrap_or(0);
        // The kernel's per-thread run time advances at scheduler ticks, so time whole
        // rounds of the query set for at least MIN_WINDOW rather than single calls.
        let mut rounds = 0usize;
        let ((), wall, cpu) = timed(|| {
            let start = Instant::now();
            while rounds < MIN_ROUNDS || start.elapsed() < MIN_WINDOW {
                for q in &queries {
                    std::hint::black_box(g.retrieve(q));
                }
                rounds += 1;
            }
        });
        let calls = (rounds * queries.len()).max(1) as f64;
        let (wall, cpu) = (wall / calls, cpu.map(|c| c / calls));
        let (retrieve_wall_us, consolidate_wall_us_per_place) = (wall, per_call(build_wall));
        rows.push(RetrievalBenchRow {
            places: g.counts().places,
            consolidate_us_per_place: build_cpu.map_or(consolidate_wall_us_per_place, per_call),
            retrieve_us: cpu.unwrap_or(retrieve_wall_us),
            rendered_chars,
            consolidate_wall_us_per_place,
            retrieve_wall_us,
            clock: if cpu.is_some() && build_cpu.is_some() {
                "thread_cpu"
            } else {
                "wall"
            },
        });
    }
    Ok(rows)
}
