//! Reports: dashboard images, the episode viewer, the eval report and the browser check.

#[path = "../common/mod.rs"]
mod common;
mod fixtures;

mod ablation;
mod browser;
mod dashboard;
mod eval_report;
mod files;
mod untrusted;
mod viewer;
