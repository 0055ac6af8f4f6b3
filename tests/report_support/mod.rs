//! Fixtures shared by the report tests.
#![allow(dead_code)]

pub mod cdp;
pub mod dashboard_fixture;
pub mod run_fixture;
