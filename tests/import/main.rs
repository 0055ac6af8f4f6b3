//! Benchmark import: readers of VLN-CE (R2R, RxR), ObjectNav and OVON files, malformed
//! files, episode selection, the habitat frame round trip, and import + eval on a scene mesh
//! the tests build.

#[path = "../common/mod.rs"]
mod common;

mod e2e;
mod fixtures;
mod floors;
mod hostile;
mod malformed;
mod readers;
mod roundtrip;
mod selection;
