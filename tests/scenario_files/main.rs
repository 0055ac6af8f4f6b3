//! The scenario loader: the format, its errors with file:line:col and field path.

#[path = "../common/mod.rs"]
mod common;

mod bounds;
mod fuzz;
mod load;
mod storeys;
