//! What a run loads before it writes anything (so a broken file leaves no run folder): the
//! tool registry and the scripts.

use std::path::{Path, PathBuf};

use super::error::RunError;
use super::script_api::register_api;
use crate::scenario::Scenario;
use crate::script::{ScriptLimits, ScriptSet, new_engine};
use crate::tools::{ToolRegistry, builtin_registry, load_user_tools, resolve_tool_path};

/// The built-in tools plus the scenario's `tools:` files.
pub fn scenario_registry(
    scenario_path: &Path,
    scenario: &Scenario,
) -> Result<ToolRegistry, RunError> {
    let mut registry = builtin_registry();
    load_user_tools(
        &mut registry,
        &tool_paths(scenario_path, scenario),
        &ScriptLimits::default(),
    )?;
    Ok(registry)
}

/// The scenario's `tools:` files, resolved against the scenario's folder.
pub(super) fn tool_paths(scenario_path: &Path, scenario: &Scenario) -> Vec<PathBuf> {
    scenario
        .tools
        .iter()
        .map(|t| resolve_tool_path(scenario_path, t))
        .collect()
}

/// The script files of a run, by role name.
pub fn script_entries(
    scripts_dir: &Path,
    planner_script: Option<&Path>,
) -> Vec<(&'static str, PathBuf)> {
    let planner = planner_script
        .map(Path::to_path_buf)
        .unwrap_or_else(|| scripts_dir.join("planners/heuristic.rhai"));
    vec![
        ("loop", scripts_dir.join("loop.rhai")),
        ("planner", planner),
        ("prompts/init", scripts_dir.join("prompts/init.rhai")),
        ("prompts/plan", scripts_dir.join("prompts/plan.rhai")),
        ("prompts/verify", scripts_dir.join("prompts/verify.rhai")),
        ("prompts/ground", scripts_dir.join("prompts/ground.rhai")),
        ("prompts/recover", scripts_dir.join("prompts/recover.rhai")),
    ]
}

/// The script engine with the harness API, and the run's scripts: those of `scripts_dir`
/// (default the project's `scripts/`), the planner script a scenario names found next to
/// the scenario file.
pub(super) fn load_scripts(
    root: &Path,
    scripts_dir: Option<&Path>,
    scenario_path: &Path,
    scenario: &Scenario,
) -> Result<(rhai::Engine, ScriptSet), RunError> {
    let scripts_dir = scripts_dir
        .map(Path::to_path_buf)
        .unwrap_or_else(|| root.join("scripts"));
    let mut engine = new_engine(&ScriptLimits::default());
    register_api(&mut engine);
    let planner_script = scenario.planner.script.as_ref().map(|p| {
        let p = PathBuf::from(p);
        if p.is_absolute() {
            p
        } else {
            scenario_path.parent().unwrap_or(Path::new(".")).join(p)
        }
    });
    let scripts = ScriptSet::load(
        &engine,
        root,
        &script_entries(&scripts_dir, planner_script.as_deref()),
    )?;
    Ok((engine, scripts))
}
