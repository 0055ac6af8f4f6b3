//! Evaluation: the generator, the runner (jobs, shards, resume, kill), rescoring, tables, and the metrics against hand-computed values.

#[path = "../common/mod.rs"]
mod common;

mod cli;
mod cluster;
mod e2e;
mod generate;
mod metrics;
mod rescore;
mod runner;
mod tables;
