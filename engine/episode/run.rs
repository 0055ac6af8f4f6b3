use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::time::Instant;

use serde_json::{Value, json};

use super::options::EpisodeOptions;
use super::planner_host::{PlannerBackend, PlannerHost};
use super::script_api::{HarnessHandle, register_api};
use crate::harness::{
    FaultPlan, FaultRule, Harness, HarnessError, HarnessInit, HistoryStore, Switches, TaskView,
};
use crate::planner::{
    Availability, GateConfig, LlmClient, LlmConfig, ReplayPlanner, RequestGate, Role, Transcript,
    Unavailable, UsageReport, transcript::TRANSCRIPT_FILE,
};
use crate::python::{PySensors, PyWorld, project_root};
use crate::record::names::{terminal_name, terminal_text};
use crate::record::{EventNote, RunDir, RunDirError, git_revision, sha256_hex};
use crate::scenario::{PlannerKind, Scenario};
use crate::score::{EpisodeTrace, Oracle};
use crate::script::{ScriptError, ScriptLimits, ScriptSet, describe_eval_error, new_engine};
use crate::tools::{
    ToolLoadError, ToolRegistry, builtin_registry, load_user_tools, resolve_tool_path,
};

/// Each message is complete (it includes its cause), so a variant that prints its cause does
/// not also report it as `source()`: an error chain printed link by link says it once.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error(transparent)]
    Scenario(#[from] crate::scenario::ScenarioError),
    #[error(transparent)]
    Harness(#[from] HarnessError),
    #[error(transparent)]
    Script(#[from] ScriptError),
    #[error("planner: {0}")]
    Planner(String),
    #[error("run folder {path}: {cause}")]
    Io { path: String, cause: std::io::Error },
    #[error(transparent)]
    Python(#[from] crate::state::SensorError),
    #[error(transparent)]
    Tool(#[from] ToolLoadError),
    #[error(transparent)]
    RunDir(#[from] RunDirError),
    #[error("perception profiles: {0}")]
    Profiles(#[from] crate::python::ProfileError),
}

/// What a finished episode reports.
#[derive(Debug, Clone)]
pub struct EpisodeOutcome {
    pub run_dir: PathBuf,
    pub metrics: Value,
    /// The request captured for `harnessvln prompt`, if one was asked for and reached.
    pub captured: Option<super::planner_host::CapturedPrompt>,
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> RunError + '_ {
    move |cause| RunError::Io {
        path: path.display().to_string(),
        cause,
    }
}

fn task_view(s: &Scenario) -> TaskView {
    TaskView {
        kind: s.task.kind.as_str().to_string(),
        target: s.task.target.clone(),
        aliases: s.task.aliases.clone(),
        instruction: s.task.instruction.clone(),
    }
}

/// Every sensor-model parameter of the episode: its profile's row of
/// `python_tools/perception_profiles.json` with the scenario's `perception:` overrides on top
/// (not on `clean`, which the scenario checks refuse to override). Recorded in run.json and handed to the
/// Python sensors.
pub fn perception_json(s: &Scenario) -> Result<Value, RunError> {
    let p = &s.perception;
    let name = p.profile.as_str();
    let mut out = crate::python::perception_profile(name)?;
    let overrides = [
        ("miss_rate", p.miss_rate),
        ("false_positive_rate", p.false_positive_rate),
        ("lookalike_rate", p.lookalike_rate),
        ("occlusion_miss", p.occlusion_miss),
        ("depth_noise_m", p.depth_noise_m),
    ];
    // Clean is exact whatever a scenario carries along (the Python side ignores them too).
    for (key, value) in overrides.into_iter().filter(|_| name != "clean") {
        if let Some(v) = value {
            out.insert(key.to_string(), json!(v));
        }
    }
    out.insert("profile".to_string(), json!(name));
    Ok(Value::Object(out))
}

fn fault_plan(s: &Scenario) -> FaultPlan {
    FaultPlan {
        rules: s
            .faults
            .iter()
            .map(|f| FaultRule {
                tool: f.tool.clone(),
                call: f.call,
                at_step: f.at_step,
                inject: f.inject,
                magnitude: f.magnitude,
                fired: false,
            })
            .collect(),
    }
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

/// The MLLM client settings of a scenario's `planner:` section (after overrides).
pub fn llm_config(s: &Scenario) -> LlmConfig {
    LlmConfig::from(&s.planner)
}

fn planner_backend(
    s: &Scenario,
    gate: Option<&GateConfig>,
) -> Result<(PlannerBackend, String, Option<String>), RunError> {
    match s.planner.kind {
        PlannerKind::Heuristic => Ok((PlannerBackend::Heuristic, "heuristic".into(), None)),
        PlannerKind::Llm => {
            let cfg = llm_config(s);
            let model = cfg.model.clone();
            let (reask_limit, native_tools, roles) =
                (cfg.reask_limit, cfg.native_tools, cfg.roles.clone());
            let availability = Availability::new(cfg.max_consecutive_failures);
            let mut client = LlmClient::new(cfg).map_err(|e| RunError::Planner(e.to_string()))?;
            if let Some(g) = gate {
                let gate =
                    RequestGate::new(g.clone()).map_err(|e| RunError::Planner(e.to_string()))?;
                client = client.with_gate(gate);
            }
            Ok((
                PlannerBackend::Chat {
                    backend: Box::new(client),
                    reask_limit,
                    native_tools,
                    roles,
                    availability,
                },
                "llm".into(),
                Some(model),
            ))
        }
        PlannerKind::Replay => {
            let from = s
                .planner
                .from
                .clone()
                .ok_or_else(|| RunError::Planner("replay needs --from runs/<id>".into()))?;
            let replay = ReplayPlanner::from_run_dir(Path::new(&from))
                .map_err(|e| RunError::Planner(format!("replay from {from}: {e}")))?;
            // The run's sampling settings, so the requests hash as the recorded ones did.
            let cfg = llm_config(s);
            Ok((
                PlannerBackend::Chat {
                    backend: Box::new(replay),
                    reask_limit: cfg.reask_limit,
                    native_tools: false,
                    roles: cfg.roles,
                    // The recorded run's limit, so a replay gives up where the run did.
                    availability: Availability::new(llm_config(s).max_consecutive_failures),
                },
                "replay".into(),
                Some(from),
            ))
        }
    }
}

/// run.json `planner`: kind and model, and for an MLLM where it was reached (the key's
/// variable name, never the key) and the request limits it ran under.
fn planner_provenance(
    s: &Scenario,
    kind: &str,
    model: Option<&str>,
    gate: Option<&GateConfig>,
    planner_config: Option<&Path>,
) -> Value {
    let mut p = json!({"kind": kind, "model": model});
    if kind == "llm" {
        let cfg = llm_config(s);
        let endpoint = crate::planner::wire::chat_endpoint(&cfg.base_url)
            .map(|e| crate::planner::wire::display_endpoint(&e))
            .unwrap_or_default();
        p["endpoint"] = json!(endpoint);
        p["api_key_env"] = json!(cfg.api_key_env);
        p["call_timeout_s"] = json!(cfg.call_timeout_s);
        p["max_consecutive_failures"] = json!(cfg.max_consecutive_failures);
        p["user_agent"] = json!(crate::planner::USER_AGENT);
        // Each role's model, sampling and request options as sent.
        let roles: serde_json::Map<String, Value> = Role::ALL
            .iter()
            .map(|&r| {
                let sampling = cfg.roles.get(r);
                let v = json!({
                    "model": cfg.model_for(r),
                    "temperature": sampling.temperature,
                    "max_tokens": sampling.max_tokens,
                    "options": cfg.options_for(r),
                });
                (r.to_string(), v)
            })
            .collect();
        p["roles"] = Value::Object(roles);
        if let Some(g) = gate {
            p["llm_concurrency"] = json!(g.concurrency);
            p["llm_rpm"] = json!(g.rpm);
        }
    }
    if let Some(path) = planner_config {
        let sha = std::fs::read(path)
            .map(|b| sha256_hex(&b))
            .unwrap_or_default();
        p["planner_config"] = json!({"path": path.display().to_string(), "sha256": sha});
    }
    p
}

/// The built-in tools plus the scenario's `tools:` files.
pub fn scenario_registry(
    scenario_path: &Path,
    scenario: &Scenario,
) -> Result<ToolRegistry, RunError> {
    let mut registry = builtin_registry();
    let paths: Vec<PathBuf> = scenario
        .tools
        .iter()
        .map(|t| resolve_tool_path(scenario_path, t))
        .collect();
    load_user_tools(&mut registry, &paths, &ScriptLimits::default())?;
    Ok(registry)
}

/// Provenance of the user tool files, like the scripts' hashes.
fn tool_hashes(
    scenario_path: &Path,
    scenario: &Scenario,
) -> std::collections::BTreeMap<String, String> {
    scenario
        .tools
        .iter()
        .map(|t| {
            let path = resolve_tool_path(scenario_path, t);
            let hash = std::fs::read(&path)
                .map(|b| sha256_hex(&b))
                .unwrap_or_default();
            (path.display().to_string(), hash)
        })
        .collect()
}

/// `--from` and `--out` naming one folder would have the run overwrite what it replays.
pub fn check_replay_target(from: Option<&Path>, out: Option<&Path>) -> Result<(), RunError> {
    let (Some(from), Some(out)) = (from, out) else {
        return Ok(());
    };
    let same = std::fs::canonicalize(from)
        .ok()
        .zip(std::fs::canonicalize(out).ok())
        .is_some_and(|(a, b)| a == b);
    if same {
        return Err(RunError::Planner(format!(
            "replay source {} and --out must be different folders",
            from.display()
        )));
    }
    Ok(())
}

/// Run one episode end to end and write its run folder.
pub fn run_episode(
    scenario_path: &Path,
    opts: &EpisodeOptions,
) -> Result<EpisodeOutcome, RunError> {
    let started = Instant::now();
    let mut scenario = crate::scenario::load(scenario_path)?;
    opts.overrides.apply(&mut scenario)?;
    scenario.resolve_mesh_file(scenario_path);
    // User tools, scripts and the planner load before anything is written, so a broken
    // file leaves no run folder.
    let registry = scenario_registry(scenario_path, &scenario)?;
    let root = project_root();
    check_replay_target(
        opts.overrides.replay_from.as_deref(),
        opts.out_dir.as_deref(),
    )?;
    let scripts_dir = opts
        .scripts_dir
        .clone()
        .unwrap_or_else(|| root.join("scripts"));
    let limits = ScriptLimits::default();
    let mut engine = new_engine(&limits);
    register_api(&mut engine);
    // A scenario's own planner script is found next to the scenario file.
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
        &root,
        &script_entries(&scripts_dir, planner_script.as_deref()),
    )?;
    let gate = opts.gate();
    let (backend, planner_kind, model) = planner_backend(&scenario, gate.as_ref())?;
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
    let provenance = json!({
        "run_id": run_root.file_name().map(|n| n.to_string_lossy().to_string()),
        "created_unix": std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_secs()).unwrap_or(0),
        "git_rev": git_revision(&root),
        "scenario_path": scenario_path.display().to_string(),
        "scenario_name": scenario.name,
        "task_kind": scenario.task.kind.as_str(),
        "scenario_sha256": sha256_hex(&scenario_text),
        "script_sha256": scripts.hashes(),
        "tools": registry.user_tools().map(|t| t.spec.name.clone()).collect::<Vec<_>>(),
        "tool_sha256": tool_hashes(scenario_path, &scenario),
        "planner": planner_provenance(
            &scenario,
            &planner_kind,
            model.as_deref(),
            gate.as_ref(),
            opts.overrides.planner_config.as_deref(),
        ),
        "seed": scenario.seed,
        "success_distance_m": scenario.success_distance_m(),
        "max_steps": scenario.max_steps(),
        "harness": scenario.harness,
        "perception": perception,
    });
    // run.json first: from here on the folder is a run folder (see record::is_run_folder).
    run_dir
        .write_json("run.json", &provenance)
        .map_err(io_err(&run_root))?;
    std::fs::create_dir_all(run_root.join("frames")).map_err(io_err(&run_root))?;
    run_dir
        .write_atomic("scenario.yaml", &scenario_text)
        .map_err(io_err(&run_root))?;
    run_dir
        .write_json("config.json", &cfg)
        .map_err(io_err(&run_root))?;
    if let Some(path) = &opts.overrides.planner_config {
        // Kept beside the scenario so the run says what its planner was told.
        let bytes = std::fs::read(path).map_err(io_err(path))?;
        run_dir
            .write_atomic("planner_config.yaml", &bytes)
            .map_err(io_err(&run_root))?;
    }

    let sim = serde_json::to_value(&cfg.sim).unwrap_or(Value::Null);
    let world_json = scenario
        .world_json()
        .map_err(|e| RunError::Planner(e.to_string()))?;
    let (world, truth) = PyWorld::open(&world_json, &scenario.start_json(), &sim)?;
    let renderer = world.renderer_status().clone();
    if renderer.requested != renderer.active {
        eprintln!("harnessvln: notice: {}", renderer.reason);
    }
    let mut provenance = provenance;
    provenance["renderer"] = serde_json::to_value(&renderer).unwrap_or(Value::Null);
    run_dir
        .write_json("run.json", &provenance)
        .map_err(io_err(&run_root))?;
    // Ground truth goes to the oracle and is dropped here; the harness gets only the sensors.
    let oracle = Oracle::new(&truth, &scenario, &cfg)?;
    drop(truth);
    let sensors = PySensors::open(
        world,
        &perception,
        scenario.perception.seed.unwrap_or(scenario.seed),
    )?;
    let switches = Switches {
        memory: scenario.harness.memory,
        graph: scenario.harness.graph,
        stop_validation: scenario.harness.stop_validation,
    };
    let transcript = match planner_kind.as_str() {
        "llm" | "replay" => {
            Some(Transcript::in_run_dir(&run_root).map_err(|e| RunError::Planner(e.to_string()))?)
        }
        _ => None,
    };
    let mut harness = Harness::new(HarnessInit {
        cfg: cfg.clone(),
        switches,
        task: task_view(&scenario),
        sensors: Box::new(sensors),
        seed: scenario.seed,
        faults: fault_plan(&scenario),
        run_dir: Some(run_dir.clone()),
        // Recorded and replayed MLLM runs verify with the verify prompt.
        stop_verifier: planner_kind == "heuristic",
    })?;
    if transcript.is_some() || opts.capture.is_some() {
        // Only an MLLM looks at pictures; the heuristic reads state, so it keeps no history.
        harness.keep_history(HistoryStore::new(&cfg.context));
    }
    let handle = HarnessHandle {
        log: Rc::new(RefCell::new(super::log_budget::LogBudget::default())),
        harness: Rc::new(RefCell::new(harness)),
        tools: Rc::new(registry),
        planner: Rc::new(RefCell::new(PlannerHost {
            scripts,
            backend,
            transcript,
            kind: planner_kind.clone(),
            model: model.clone(),
            capture: opts.capture.clone().map(|(decision, role)| {
                super::planner_host::PromptCapture {
                    decision,
                    role,
                    captured: None,
                }
            }),
            unavailable: None,
        })),
    };
    if !opts.quiet {
        eprintln!(
            "harnessvln: {} [{}] planner={} seed={} success_distance={} m max_steps={} -> {}",
            terminal_name(&scenario.name),
            scenario.task.kind.as_str(),
            planner_kind,
            scenario.seed,
            scenario.success_distance_m(),
            scenario.max_steps(),
            terminal_text(&run_root.display().to_string())
        );
    }
    let mut progress = super::progress::Progress::new(scenario.max_steps(), opts.quiet);
    drive_loop(&engine, &handle, &oracle, opts, &mut progress, &run_dir);
    progress.finish();

    let h = handle.harness.borrow();
    let mut metrics = oracle.episode_metrics(
        &episode_trace(&h, &renderer.active),
        &scenario,
        started.elapsed().as_secs_f64(),
    );
    if let Some(u) = &handle.planner.borrow().unavailable {
        metrics["planner_error"] = json!(u.error);
    }
    if planner_kind != "heuristic" {
        // Every call is in the transcript (flushed as made), replayed ones marked so.
        let entries = crate::planner::transcript::read_transcript(&run_root.join(TRANSCRIPT_FILE))
            .unwrap_or_default();
        metrics["usage"] = json!(UsageReport::from_transcript(&entries));
    }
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

/// `harnessvln prompt` stops the re-run with a planner error once it holds its request: the
/// expected end of a capture, not a script failure to report.
fn prompt_captured(handle: &HarnessHandle) -> bool {
    handle
        .planner
        .borrow()
        .capture
        .as_ref()
        .is_some_and(|c| c.captured.is_some())
}

/// Algorithm 1: call the loop script's `decide(h)` until the state is terminal. Script
/// errors end the episode as failed with the error recorded; the process goes on.
fn drive_loop(
    engine: &rhai::Engine,
    handle: &HarnessHandle,
    oracle: &Oracle,
    opts: &EpisodeOptions,
    progress: &mut super::progress::Progress,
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
fn end_on_script_error(
    handle: &HarnessHandle,
    err: &str,
    progress: &mut super::progress::Progress,
) {
    let unavailable = handle.planner.borrow().unavailable.clone();
    let mut h = handle.harness.borrow_mut();
    match unavailable {
        Some(u) => end_episode_planner_unavailable(&mut h, &u, progress),
        None => {
            if !prompt_captured(handle) {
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
fn end_episode_planner_unavailable(
    h: &mut Harness,
    u: &Unavailable,
    progress: &mut super::progress::Progress,
) {
    progress.note(&format!(
        "planner unavailable after {} failed call(s): {}",
        u.failed_calls, u.error
    ));
    let mut note = EventNote::new("planner_unavailable").detail(&u.error);
    note.failed_calls = Some(u.failed_calls);
    note.final_failure = Some(u.final_failure);
    let _ = h.end_for("planner_unavailable", note);
}

/// What the oracle scores: the trajectory and the counters, read off the harness once.
fn episode_trace(h: &Harness, renderer: &str) -> EpisodeTrace {
    EpisodeTrace {
        renderer: renderer.to_string(),
        trajectory: h.body().trajectory().to_vec(),
        final_pose: h.pose(),
        stopped: h.terminal().is_some_and(|t| t.stopped),
        terminal_reason: h.terminal().map(|t| t.reason.clone()),
        steps: h.steps(),
        max_steps: h.max_steps(),
        rotation_steps: h.body().rotation_steps(),
        collisions: h.body().collisions(),
        decisions: h.decision(),
        stop_rejections: h
            .reflection()
            .by_kind(crate::memory::FailureKind::StopRejected)
            .count(),
        stop_counts: serde_json::to_value(h.stops().counts()).unwrap_or(Value::Null),
        py_timers: h.sensor_timers(),
        planner_s: h.timing().planner.as_secs_f64(),
    }
}
