//! One episode end to end: start-up (everything that can fail before a run folder exists
//! first, then run.json, the world, the harness), the loop driver of Algorithm 1, and the
//! metrics.

use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::time::Instant;

use serde_json::Value;

use super::error::{RunError, io_err};
use super::finish::episode_metrics;
use super::load::{load_scripts, scenario_registry, tool_paths};
use super::options::EpisodeOptions;
use super::planner_host::{CapturedPrompt, PlanError, PlannerHost};
use super::planner_setup::{check_replay_target, llm_config, planner_backend};
use super::progress::Progress;
use super::script_api::HarnessHandle;
use super::startup::{open_world, perception_json, perception_record, start_harness};
use crate::harness::{Harness, HistoryStore};
use crate::planner::{Transcript, Unavailable};
use crate::python::PyWorld;
use crate::python::project_root;
use crate::record::names::{terminal_name, terminal_text};
use crate::record::provenance::{RunProvenance, file_hashes, planner_provenance, unix_now};
use crate::record::{EventNote, RUN_FILE, RunDir, git_revision, sha256_hex};
use crate::scenario::{PlannerKind, Scenario};
use crate::score::Oracle;
use crate::script::describe_eval_error;
use crate::state::HarnessConfig;

/// What a finished episode reports.
#[derive(Debug, Clone)]
pub struct EpisodeOutcome {
    pub run_dir: PathBuf,
    pub metrics: Value,
    /// The request captured for `harnessvln prompt`, if one was asked for and reached.
    pub captured: Option<CapturedPrompt>,
}

/// Run one episode end to end and write its run folder.
pub fn run_episode(
    scenario_path: &Path,
    opts: &EpisodeOptions,
) -> Result<EpisodeOutcome, RunError> {
    let started = Instant::now();
    let mut scenario = crate::scenario::load(scenario_path)?;
    opts.overrides.apply(&mut scenario)?;
    super::replay_settings::settle_replay(&mut scenario, &opts.overrides);
    scenario.resolve_mesh_file(scenario_path);
    // User tools, scripts and the planner load before anything is written, so a broken
    // file leaves no run folder.
    let registry = scenario_registry(scenario_path, &scenario)?;
    let root = project_root();
    check_replay_target(
        opts.overrides.replay_from.as_deref(),
        opts.out_dir.as_deref(),
    )?;
    let (engine, scripts) =
        load_scripts(&root, opts.scripts_dir.as_deref(), scenario_path, &scenario)?;
    let gate = opts.gate();
    let reuse = opts.overrides.reuse_from.as_deref();
    let (backend, model) = planner_backend(&scenario, gate.as_ref(), reuse)?;
    let kind = scenario.planner.kind;
    let scenario_text = std::fs::read(scenario_path).map_err(io_err(scenario_path))?;

    let perception = perception_json(&scenario)?;
    // A run folder is never clobbered: `--out` must be new, empty, or a run folder with
    // --force; the default is a fresh unique id.
    let run_dir = match &opts.out_dir {
        Some(dir) => RunDir::claim(dir, opts.force)?.0,
        None => RunDir::create_unique(&root.join("runs"), &scenario.name)?,
    };
    let run_root = run_dir.root.clone();
    let mut cfg = scenario.config.clone();
    cfg.sim.max_steps = scenario.max_steps();
    let llm = (kind == PlannerKind::Llm).then(|| llm_config(&scenario));
    let planner_config = opts.overrides.planner_config.as_deref();
    let mut provenance = RunProvenance {
        run_id: run_root
            .file_name()
            .map(|n| n.to_string_lossy().to_string()),
        created_unix: unix_now(),
        git_rev: git_revision(&root),
        scenario_path: scenario_path.display().to_string(),
        scenario_name: scenario.name.clone(),
        task_kind: scenario.task.kind.as_str().to_string(),
        scenario_sha256: sha256_hex(&scenario_text),
        script_sha256: scripts.hashes(),
        tools: registry.user_tools().map(|t| t.spec.name.clone()).collect(),
        tool_sha256: file_hashes(&tool_paths(scenario_path, &scenario)),
        planner: planner_provenance(
            kind.as_str(),
            model.as_deref(),
            llm.as_ref(),
            gate.as_ref(),
            planner_config,
        )
        .map_err(RunError::serialize("the planner provenance"))?,
        seed: scenario.seed,
        success_distance_m: scenario.success_distance_m(),
        max_steps: scenario.max_steps(),
        harness: serde_json::to_value(&scenario.harness)
            .map_err(RunError::serialize("the harness switches"))?,
        perception: perception_record(&perception, &scenario)?,
        renderer: None,
    };
    let write_provenance = |p: &RunProvenance| {
        let json = p.to_json().map_err(RunError::serialize("run.json"))?;
        run_dir
            .write_json(RUN_FILE, &json)
            .map_err(io_err(&run_root))
    };
    // run.json first: from here on the folder is a run folder (see record::is_run_folder).
    write_provenance(&provenance)?;
    std::fs::create_dir_all(run_root.join("frames")).map_err(io_err(&run_root))?;
    run_dir
        .write_atomic("scenario.yaml", &scenario_text)
        .map_err(io_err(&run_root))?;
    run_dir
        .write_json("config.json", &cfg)
        .map_err(io_err(&run_root))?;
    if let Some(path) = planner_config {
        // Kept beside the scenario so the run says what its planner was told.
        let bytes = std::fs::read(path).map_err(io_err(path))?;
        run_dir
            .write_atomic("planner_config.yaml", &bytes)
            .map_err(io_err(&run_root))?;
    }

    let (world, truth, renderer) = open_world(&scenario, &cfg)?;
    provenance.renderer = Some(renderer.clone());
    write_provenance(&provenance)?;
    if climbs_a_scan(&scenario, &cfg, &world) {
        // A scan's floors are joined only by its stairs: its map climbs them (config.json
        // records the map as it runs).
        cfg.map.climb_steps = true;
        run_dir
            .write_json("config.json", &cfg)
            .map_err(io_err(&run_root))?;
    }
    // Recorded and replayed MLLM runs verify with the verify prompt.
    let stop_verifier = kind == PlannerKind::Heuristic;
    let (mut harness, oracle) = start_harness(
        world,
        truth,
        &scenario,
        &cfg,
        &perception,
        &run_dir,
        stop_verifier,
    )?;
    let transcript = match kind {
        PlannerKind::Llm | PlannerKind::Replay => {
            Some(Transcript::in_run_dir(&run_root).map_err(RunError::Transcript)?)
        }
        PlannerKind::Heuristic => None,
    };
    if transcript.is_some() || opts.capture.is_some() {
        // Only an MLLM looks at pictures; the heuristic reads state, so it keeps no history.
        harness.keep_history(HistoryStore::new(&cfg.context));
    }
    let host = PlannerHost::new(
        scripts,
        backend,
        transcript,
        kind,
        model,
        opts.capture.clone(),
    );
    let handle = HarnessHandle {
        log: Rc::new(RefCell::new(super::log_budget::LogBudget::default())),
        harness: Rc::new(RefCell::new(harness)),
        tools: Rc::new(registry),
        planner: Rc::new(RefCell::new(host)),
    };
    if !opts.quiet {
        eprintln!(
            "harnessvln: {} [{}] planner={} seed={} success_distance={} m max_steps={} -> {}",
            terminal_name(&scenario.name),
            scenario.task.kind.as_str(),
            kind.as_str(),
            scenario.seed,
            scenario.success_distance_m(),
            scenario.max_steps(),
            terminal_text(&run_root.display().to_string())
        );
    }
    let mut progress = Progress::new(scenario.max_steps(), opts.quiet);
    drive_loop(&engine, &handle, &oracle, opts, &mut progress, &run_dir);
    // The map the agent built, for the viewer to draw the poses on.
    if let Err(e) = super::map_record::write_map(&handle.harness.borrow(), &run_dir) {
        progress.note(&format!("map not recorded: {e}"));
    }
    progress.finish();

    let metrics = episode_metrics(&handle, &oracle, &scenario, &renderer, started, &run_root)?;
    run_dir
        .write_json("metrics.json", &metrics)
        .map_err(io_err(&run_root))?;
    let captured = handle
        .planner
        .borrow_mut()
        .capture
        .take()
        .and_then(|c| c.captured);
    Ok(EpisodeOutcome {
        run_dir: run_root,
        metrics,
        captured,
    })
}

/// Algorithm 1: call the loop script's `decide(h)` until the state is terminal. Script
/// errors end the episode as failed with the error recorded; the process goes on.
fn drive_loop(
    engine: &rhai::Engine,
    handle: &HarnessHandle,
    oracle: &Oracle,
    opts: &EpisodeOptions,
    progress: &mut Progress,
    run_dir: &RunDir,
) {
    let loop_display = handle.planner.borrow().scripts.display("loop");
    if handle.planner.borrow().scripts.has_fn("loop", "init", 1) {
        let ast = handle.planner.borrow().scripts.ast("loop").cloned();
        if let Some(ast) = ast
            && let Err(e) = engine.call_fn::<rhai::Dynamic>(
                &mut rhai::Scope::new(),
                &ast,
                "init",
                (handle.clone(),),
            )
        {
            let err = describe_eval_error(&loop_display, &e);
            end_on_script_error(handle, &err.to_string(), progress);
            return;
        }
    }
    // A planner that never spends steps (only rejected proposals, only retrievals) would
    // loop forever: after this many idle decisions the episode ends as stuck, or as
    // out of budget when an action was refused for the steps it needed meanwhile.
    const MAX_IDLE_DECISIONS: u32 = 30;
    let max_decisions = handle
        .harness
        .borrow()
        .max_steps()
        .saturating_mul(2)
        .max(50);
    let mut idle = 0u32;
    let mut last_steps = 0u32;
    let mut short_of_budget_while_idle = false;
    while !handle.harness.borrow().is_terminal() {
        if opts.watch {
            let (reloaded, errors) = handle.planner.borrow_mut().scripts.reload_changed(engine);
            for name in reloaded {
                progress.note(&format!("reloaded {name}"));
            }
            for e in errors {
                progress.note(&format!(
                    "script not reloaded, keeping the last good one: {e}"
                ));
            }
        }
        let ast = handle.planner.borrow().scripts.ast("loop").cloned();
        let Some(ast) = ast else { break };
        let decision_before = handle.harness.borrow().decision();
        let result = engine.call_fn::<rhai::Dynamic>(
            &mut rhai::Scope::new(),
            &ast,
            "decide",
            (handle.clone(),),
        );
        if let Err(e) = result {
            let err = describe_eval_error(&loop_display, &e);
            end_on_script_error(handle, &err.to_string(), progress);
            break;
        }
        // A loop script that caught `h.plan`'s error still ends here.
        if let Some(u) = handle.planner.borrow().unavailable.clone() {
            end_episode_planner_unavailable(&mut handle.harness.borrow_mut(), &u, progress);
            break;
        }
        if handle.planner.borrow().prompt_captured() {
            let _ = (handle.harness.borrow_mut())
                .record_script_error(&PlanError::PromptCaptured.to_string());
            break;
        }
        let mut h = handle.harness.borrow_mut();
        if h.decision() == decision_before {
            // decide() must end with h.update(feedback); without it nothing is recorded.
            let _ = h.record_script_error(&format!(
                "{loop_display}: decide(h) returned without calling h.update(feedback)"
            ));
            break;
        }
        let goal_dist = oracle.goal_distance(h.pose());
        progress.update(&h, goal_dist);
        if opts.dashboard
            && let Err(e) = super::dashboard_frame::write_dashboard(&h, oracle, run_dir)
        {
            progress.note(&format!("dashboard frame not written: {e}"));
        }
        idle = if h.steps() == last_steps { idle + 1 } else { 0 };
        last_steps = h.steps();
        short_of_budget_while_idle =
            idle > 0 && (short_of_budget_while_idle || refused_for_budget(&h));
        if h.decision() >= max_decisions || idle >= MAX_IDLE_DECISIONS {
            let reason = if short_of_budget_while_idle {
                "step_budget"
            } else {
                "no_progress"
            };
            h.end(false, reason);
        }
    }
}

/// The last decision's action failed because fewer steps were left than it needs.
fn refused_for_budget(h: &Harness) -> bool {
    h.last_line()
        .and_then(|l| l.feedback.as_ref())
        .and_then(|f| f.failure.as_ref())
        .is_some_and(|f| f.kind == "step_budget")
}

/// A script error ends the episode as failed (`script_error`) with the error recorded,
/// unless it is `h.plan` giving up on the endpoint: then the episode is
/// `planner_unavailable`.
fn end_on_script_error(handle: &HarnessHandle, err: &str, progress: &mut Progress) {
    let unavailable = handle.planner.borrow().unavailable.clone();
    let mut h = handle.harness.borrow_mut();
    match unavailable {
        Some(u) => end_episode_planner_unavailable(&mut h, &u, progress),
        None => {
            if !handle.planner.borrow().prompt_captured() {
                progress.note(&format!("script error: {err}"));
            }
            let _ = h.record_script_error(err);
        }
    }
}

/// The planner endpoint was given up on (a 401/403/404, or N failed calls in a row): the
/// decision line carries the last call's planner record and a `planner_unavailable` event
/// with the last error, and the episode ends with that terminal reason (failure category
/// `planner_unavailable`; `run_episode` copies the error into metrics.json).
fn end_episode_planner_unavailable(h: &mut Harness, u: &Unavailable, progress: &mut Progress) {
    progress.note(&format!(
        "planner unavailable after {} failed call(s): {}",
        u.failed_calls, u.error
    ));
    let mut note = EventNote::new("planner_unavailable").detail(&u.error);
    note.failed_calls = Some(u.failed_calls);
    note.final_failure = Some(u.final_failure);
    let _ = h.end_for("planner_unavailable", note);
}

/// A scene mesh whose walkable surfaces show more than one floor turns on `map.climb_steps`
/// (a generated house says it in its scenario; an imported scan cannot know its floors
/// before the mesh world has read it).
fn climbs_a_scan(scenario: &Scenario, cfg: &HarnessConfig, world: &PyWorld) -> bool {
    scenario.world.mesh.is_some() && world.has_storeys() && !cfg.map.climb_steps
}
