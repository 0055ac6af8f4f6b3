//! Evaluation: the generator, the runner (jobs, shards, resume, kill), rescoring, tables, the metrics against hand-computed values, what the CLI prints, and the cluster recipes of examples/

#[path = "../common/mod.rs"]
mod common;

mod cli;
mod cluster;
mod compare;
mod e2e;
mod generate;
mod metrics;
mod rescore;
mod runner;
mod storeys_generate;
mod submit_checks;
mod tables;
mod uncertainty;
mod untrusted;
