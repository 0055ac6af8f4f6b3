//! Prints consolidation and retrieval timings at 1k, 10k and 100k places (or the sizes
//! given as arguments): `cargo run --release --example retrieval_bench [-- 1000 5000]`.

fn main() -> anyhow::Result<()> {
    let sizes: Vec<usize> = std::env::args()
        .skip(1)
        .map(|a| a.parse())
        .collect::<Result<_, _>>()?;
    let sizes = if sizes.is_empty() {
        vec![1_000, 10_000, 100_000]
    } else {
        sizes
    };
    println!(
        "{:>8} {:>22} {:>12} {:>15}",
        "places", "consolidate_us/place", "retrieve_us", "rendered_chars"
    );
    for row in harnessvln::perf::retrieval::run_retrieval_bench(&sizes)? {
        println!(
            "{:>8} {:>22.2} {:>12.1} {:>15} {:>12} {:.2} / {:.1}",
            row.places,
            row.consolidate_us_per_place,
            row.retrieve_us,
            row.rendered_chars,
            row.clock,
            row.consolidate_wall_us_per_place,
            row.retrieve_wall_us
        );
    }
    println!(
        "render bound for the default config: {} chars",
        harnessvln::graph::max_rendered_chars(&harnessvln::state::GraphConfig::default())
    );
    Ok(())
}
