//! Fixtures shared by the report tests.
#![allow(dead_code)]

pub mod dashboard_fixture;
