use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::time::Instant;

use serde_json::{Value, json};

use super::planner_host::{PlannerBackend, PlannerHost};
use super::script_api::{HarnessHandle, register_api};
use crate::harness::{
    FaultPlan, FaultRule, Harness, HarnessError, HarnessInit, HistoryStore, Switches, TaskView,
    Terminal, ToolLoadError, builtin_registry, load_user_tools, resolve_tool_path,
};
use crate::planner::{LlmClient, LlmConfig, ReplayPlanner, Transcript};
use crate::python::{PyDetector, PyWorld, project_root};
use crate::record::{RunDir, git_revision, new_run_id, sha256_hex};
use crate::scenario::{PerceptionProfile, PlannerKind, Scenario};
use crate::score::{EpisodeTrace, Oracle};
use crate::script::{ScriptError, ScriptLimits, ScriptSet, describe_eval_error, new_engine};

/// Command-line overrides of a scenario (the ablation and planner switches).
#[derive(Debug, Clone, Default)]
pub struct EpisodeOptions {
    pub out_dir: Option<PathBuf>,
    pub planner: Option<String>,
    pub base_url: Option<String>,
    pub model: Option<String>,
    pub api_key_env: Option<String>,
    pub replay_from: Option<PathBuf>,
    pub memory: Option<bool>,
    pub graph: Option<bool>,
    pub stop_validation: Option<bool>,
    pub profile: Option<String>,
    pub max_steps: Option<u32>,
    pub seed: Option<u64>,
    pub dashboard: bool,
    pub watch: bool,
    pub quiet: bool,
    pub scripts_dir: Option<PathBuf>,
    /// `harnessvln prompt`: (decision, role) at which to capture the request and stop.
    pub capture: Option<(u32, String)>,
}

#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error("{0}")]
    Scenario(#[from] crate::scenario::ScenarioError),
    #[error("{0}")]
    Harness(#[from] HarnessError),
    #[error("{0}")]
    Script(#[from] ScriptError),
    #[error("planner: {0}")]
    Planner(String),
    #[error("run folder {path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("{0}")]
    Python(#[from] crate::python::PyToolError),
    #[error(transparent)]
    Tool(#[from] ToolLoadError),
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
    move |source| RunError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// Apply command-line overrides to the loaded scenario.
pub fn apply_overrides(s: &mut Scenario, o: &EpisodeOptions) -> Result<(), RunError> {
    if let Some(m) = o.memory {
        s.harness.memory = m;
    }
    if let Some(g) = o.graph {
        s.harness.graph = g;
    }
    if let Some(v) = o.stop_validation {
        s.harness.stop_validation = v;
    }
    if let Some(p) = &o.profile {
        s.perception.profile = match p.as_str() {
            "clean" => PerceptionProfile::Clean,
            "noisy" => PerceptionProfile::Noisy,
            "hard" => PerceptionProfile::Hard,
            other => {
                return Err(RunError::Planner(format!(
                    "unknown perception profile `{other}` (clean | noisy | hard)"
                )));
            }
        };
    }
    if let Some(n) = o.max_steps {
        s.limits.max_steps = Some(n);
    }
    if let Some(seed) = o.seed {
        s.seed = seed;
    }
    if let Some(kind) = &o.planner {
        s.planner.kind = match kind.as_str() {
            "heuristic" => PlannerKind::Heuristic,
            "llm" => PlannerKind::Llm,
            "replay" => PlannerKind::Replay,
            other => {
                return Err(RunError::Planner(format!(
                    "unknown planner `{other}` (heuristic | llm | replay)"
                )));
            }
        };
    }
    if o.base_url.is_some() {
        s.planner.base_url = o.base_url.clone();
    }
    if o.model.is_some() {
        s.planner.model = o.model.clone();
    }
    if o.api_key_env.is_some() {
        s.planner.api_key_env = o.api_key_env.clone();
    }
    if let Some(from) = &o.replay_from {
        s.planner.from = Some(from.display().to_string());
    }
    Ok(())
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
                inject: serde_json::to_value(f.inject)
                    .ok()
                    .and_then(|v| v.as_str().map(str::to_string))
                    .unwrap_or_default(),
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
    let mut cfg = LlmConfig::default();
    if let Some(u) = &s.planner.base_url {
        cfg.base_url = u.clone();
    }
    if let Some(m) = &s.planner.model {
        cfg.model = m.clone();
    }
    if s.planner.api_key_env.is_some() {
        cfg.api_key_env = s.planner.api_key_env.clone();
    }
    if let Some(t) = s.planner.timeout_s {
        cfg.timeout_s = t;
    }
    if let Some(r) = s.planner.max_retries {
        cfg.max_retries = r;
    }
    cfg
}

fn planner_backend(s: &Scenario) -> Result<(PlannerBackend, String, Option<String>), RunError> {
    match s.planner.kind {
        PlannerKind::Heuristic => Ok((PlannerBackend::Heuristic, "heuristic".into(), None)),
        PlannerKind::Llm => {
            let cfg = llm_config(s);
            let model = cfg.model.clone();
            let (reask_limit, native_tools, roles) =
                (cfg.reask_limit, cfg.native_tools, cfg.roles.clone());
            let client = LlmClient::new(cfg).map_err(|e| RunError::Planner(e.to_string()))?;
            Ok((
                PlannerBackend::Chat {
                    backend: Box::new(client),
                    reask_limit,
                    native_tools,
                    roles,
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
            let cfg = LlmConfig::default();
            Ok((
                PlannerBackend::Chat {
                    backend: Box::new(replay),
                    reask_limit: cfg.reask_limit,
                    native_tools: false,
                    roles: cfg.roles,
                },
                "replay".into(),
                Some(from),
            ))
        }
    }
}

/// The built-in tools plus the scenario's `tools:` files.
pub fn scenario_registry(
    scenario_path: &Path,
    scenario: &Scenario,
) -> Result<crate::tools::ToolRegistry, RunError> {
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

/// Run one episode end to end and write its run folder.
pub fn run_episode(
    scenario_path: &Path,
    opts: &EpisodeOptions,
) -> Result<EpisodeOutcome, RunError> {
    let started = Instant::now();
    let mut scenario = crate::scenario::load(scenario_path)?;
    apply_overrides(&mut scenario, opts)?;
    // User tools load before anything is written, so a broken tool file leaves no run folder.
    let registry = scenario_registry(scenario_path, &scenario)?;
    let root = project_root();
    let run_root = opts
        .out_dir
        .clone()
        .unwrap_or_else(|| root.join("runs").join(new_run_id(&scenario.name)));
    if let Some(from) = &opts.replay_from {
        let same = std::fs::canonicalize(from)
            .ok()
            .zip(std::fs::canonicalize(&run_root).ok())
            .is_some_and(|(a, b)| a == b);
        if same {
            return Err(RunError::Planner(format!(
                "replay source {} and --out must be different folders",
                from.display()
            )));
        }
    }
    let run_dir = RunDir::create(&run_root).map_err(io_err(&run_root))?;
    // A run folder holds one episode: a re-run into the same folder starts clean.
    for stale in [
        "events.jsonl",
        "transcripts.jsonl",
        "metrics.json",
        "viewer.html",
        "dashboard.gif",
    ] {
        let _ = std::fs::remove_file(run_root.join(stale));
    }
    for stale in ["dashboard", "frames"] {
        let _ = std::fs::remove_dir_all(run_root.join(stale));
    }
    std::fs::create_dir_all(run_root.join("frames")).map_err(io_err(&run_root))?;
    let scenario_text = std::fs::read(scenario_path).map_err(io_err(scenario_path))?;
    run_dir
        .write_atomic("scenario.yaml", &scenario_text)
        .map_err(io_err(&run_root))?;
    let mut cfg = scenario.config.clone();
    cfg.sim.max_steps = scenario.max_steps();
    run_dir
        .write_json("config.json", &cfg)
        .map_err(io_err(&run_root))?;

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
    let (backend, planner_kind, model) = planner_backend(&scenario)?;

    let perception = perception_json(&scenario)?;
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
        "planner": {"kind": planner_kind, "model": model},
        "seed": scenario.seed,
        "success_distance_m": scenario.success_distance_m(),
        "max_steps": scenario.max_steps(),
        "harness": scenario.harness,
        "perception": perception,
    });
    run_dir
        .write_json("run.json", &provenance)
        .map_err(io_err(&run_root))?;

    let sim = serde_json::to_value(&cfg.sim).unwrap_or(Value::Null);
    let world_json = scenario
        .world_json()
        .map_err(|e| RunError::Planner(e.to_string()))?;
    let mut world = PyWorld::new(&world_json, &scenario.start_json(), &sim)?;
    let oracle = Oracle::new(&world, &scenario, &cfg)?;
    let detector_started = Instant::now();
    let detector = PyDetector::new(
        &world,
        &perception,
        scenario.perception.seed.unwrap_or(scenario.seed),
    )?;
    // Importing cv2 and building the detector is Python time too.
    world.timers.other += detector_started.elapsed();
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
        world,
        detector,
        seed: scenario.seed,
        faults: fault_plan(&scenario),
        registry,
        run_dir: Some(run_dir.clone()),
    })?;
    if transcript.is_some() || opts.capture.is_some() {
        // Only an MLLM looks at pictures; the heuristic reads state, so it keeps no history.
        harness.history = Some(HistoryStore::new(&cfg.context));
    }
    let handle = HarnessHandle {
        harness: Rc::new(RefCell::new(harness)),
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
        })),
    };
    if !opts.quiet {
        eprintln!(
            "harnessvln: {} [{}] planner={} seed={} success_distance={} m max_steps={} -> {}",
            scenario.name,
            scenario.task.kind.as_str(),
            planner_kind,
            scenario.seed,
            scenario.success_distance_m(),
            scenario.max_steps(),
            run_root.display()
        );
    }
    let mut progress = super::progress::Progress::new(scenario.max_steps(), opts.quiet);
    drive_loop(&engine, &handle, &oracle, opts, &mut progress, &run_dir);
    progress.finish();

    let h = handle.harness.borrow();
    let metrics = oracle.episode_metrics(
        &episode_trace(&h),
        &scenario,
        started.elapsed().as_secs_f64(),
    );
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
            let _ = handle
                .harness
                .borrow_mut()
                .record_script_error(&err.to_string());
            progress.note(&format!("script error: {err}"));
            return;
        }
    }
    // A planner that never spends steps (only rejected proposals, only retrievals) would
    // loop forever: after this many idle decisions the episode ends as stuck.
    const MAX_IDLE_DECISIONS: u32 = 30;
    let max_decisions = handle.harness.borrow().max_steps.saturating_mul(2).max(50);
    let mut idle = 0u32;
    let mut last_steps = 0u32;
    while handle.harness.borrow().terminal.is_none() {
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
        let decision_before = handle.harness.borrow().decision;
        let result = engine.call_fn::<rhai::Dynamic>(
            &mut rhai::Scope::new(),
            &ast,
            "decide",
            (handle.clone(),),
        );
        if let Err(e) = result {
            let err = describe_eval_error(&loop_display, &e);
            progress.note(&format!("script error: {err}"));
            let _ = handle
                .harness
                .borrow_mut()
                .record_script_error(&err.to_string());
            break;
        }
        let mut h = handle.harness.borrow_mut();
        if h.decision == decision_before {
            // decide() must end with h.update(feedback); without it nothing is recorded.
            let _ = h.record_script_error(&format!(
                "{loop_display}: decide(h) returned without calling h.update(feedback)"
            ));
            break;
        }
        let goal_dist = oracle.goal_distance(h.pose);
        progress.update(&h, goal_dist);
        if opts.dashboard
            && let Err(e) = super::dashboard_frame::write_dashboard(&h, oracle, run_dir)
        {
            progress.note(&format!("dashboard frame not written: {e}"));
        }
        idle = if h.steps == last_steps { idle + 1 } else { 0 };
        last_steps = h.steps;
        if (h.decision >= max_decisions || idle >= MAX_IDLE_DECISIONS) && h.terminal.is_none() {
            h.terminal = Some(Terminal {
                stopped: false,
                reason: "no_progress".into(),
            });
        }
    }
}

/// What the oracle scores: the trajectory and the counters, read off the harness once.
fn episode_trace(h: &Harness) -> EpisodeTrace {
    EpisodeTrace {
        trajectory: h.trajectory.clone(),
        final_pose: h.pose,
        stopped: h.terminal.as_ref().is_some_and(|t| t.stopped),
        terminal_reason: h.terminal.as_ref().map(|t| t.reason.clone()),
        steps: h.steps,
        max_steps: h.max_steps,
        rotation_steps: h.rotation_steps,
        collisions: h.collisions,
        decisions: h.decision,
        stop_rejections: h
            .reflection
            .by_kind(crate::memory::FailureKind::StopRejected)
            .count(),
        py_timers: h.py_timers(),
        planner_s: h.timing.planner.as_secs_f64(),
    }
}
