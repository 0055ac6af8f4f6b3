use rhai::Engine;
use serde::{Deserialize, Serialize};

/// Explicit limits so a runaway script ends its decision with an error instead of
/// hanging or eating the machine.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, schemars::JsonSchema, PartialEq)]
#[serde(default, deny_unknown_fields)]
pub struct ScriptLimits {
    pub max_operations_per_decision: u64,
    pub max_call_levels: usize,
    pub max_string_size: usize,
    pub max_array_size: usize,
    pub max_map_size: usize,
    pub max_expr_depth: usize,
}

impl Default for ScriptLimits {
    fn default() -> Self {
        Self {
            max_operations_per_decision: 2_000_000,
            max_call_levels: 48,
            max_string_size: 1 << 20,
            max_array_size: 100_000,
            max_map_size: 10_000,
            max_expr_depth: 128,
        }
    }
}

/// The one engine factory. Rhai has no file, network or process access unless a package
/// adds it; we add none, and `eval` is disabled so scripts cannot compile code at run time.
pub fn new_engine(limits: &ScriptLimits) -> Engine {
    let mut engine = Engine::new();
    engine
        .set_max_operations(limits.max_operations_per_decision)
        .set_max_call_levels(limits.max_call_levels)
        .set_max_string_size(limits.max_string_size)
        .set_max_array_size(limits.max_array_size)
        .set_max_map_size(limits.max_map_size)
        .set_max_expr_depths(limits.max_expr_depth, limits.max_expr_depth)
        .disable_symbol("eval");
    // Scripts may not import files: every script the engine runs is named in the ScriptSet.
    engine.set_module_resolver(rhai::module_resolvers::DummyModuleResolver::new());
    engine
}
