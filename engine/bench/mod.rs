//! Benchmark data: the procedural house and episode generator (`harnessvln generate`):
//! houses (one storey, or two joined by a staircase), furniture catalogue, ObjectNav/OVON/R2R/RxR-like episodes, the navigation grid
//! they are planned on, and a seeded RNG whose output never changes; and the importers of
//! real benchmark files (`harnessvln import`, [`import`]).

mod catalog;
mod episodes;
mod error;
mod gen_spec;
mod generator;
pub mod grid;
mod house;
pub mod import;
mod rng;
mod stairs_place;
mod storey_episodes;
mod storey_generate;
mod storey_routes;
mod storey_split;
mod storeys;
#[cfg(test)]
mod storeys_tests;

pub use catalog::landmark_names;
pub use error::BenchError;
pub use generator::{
    GenerateOptions, GenerateReport, GeneratedEpisode, SUITE_FILE, Storeys, generate, generate_with,
};
