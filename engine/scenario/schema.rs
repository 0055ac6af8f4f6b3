//! JSON Schema of the scenario format for editors (yaml-language-server, VS Code), generated
//! from the Rust types so it cannot drift; `tests/scenario_load.rs` keeps the committed copy
//! `scenarios/scenario.schema.json` current.

use super::spec::Scenario;

/// The JSON Schema (draft 2020-12) of a scenario document.
pub fn json_schema() -> serde_json::Value {
    schemars::schema_for!(Scenario).to_value()
}
