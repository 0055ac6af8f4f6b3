//! `harnessvln prompt`: what the CURRENT prompt flow would send at a recorded decision.
//! The recorded episode is re-run from its run folder (same scenario, switches and seed;
//! the planner replayed from its transcript, or the heuristic for heuristic runs) up to the
//! decision, where the host captures the request instead of planning. `--send` sends it
//! and prints the reply beside the one recorded at that decision.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::str::FromStr;

use clap::{Args, ValueEnum};
use serde_json::{Value, json};

use crate::episode::{CapturedPrompt, EpisodeOptions, llm_config, run_episode};
use crate::eval::RunOverrides;
use crate::planner::cache::image_hash;
use crate::planner::{
    ChatRequest, ContentPart, ImageSlot, LlmClient, Role, fallback_for, plan_with_reask,
};
use crate::record::DecisionLine;
use crate::scenario::{PerceptionProfile, PlannerKind};
use crate::state::Renderer;

#[derive(Args, Clone, Debug)]
pub struct PromptArgs {
    /// Run folder (runs/<id>) or evaluation folder (with episodes/<id>/).
    #[arg(long)]
    pub run: PathBuf,
    /// Episode id inside an evaluation folder; optional when there is one episode.
    #[arg(long)]
    pub episode: Option<String>,
    /// Decision number as in events.jsonl (`decision`, from 1).
    #[arg(long)]
    pub step: u32,
    /// init | plan | verify | ground | recover
    #[arg(long, default_value = "plan")]
    pub role: String,
    /// Send the rendered request and print the reply beside the recorded one.
    #[arg(long)]
    pub send: bool,
    /// With --send: the endpoint, model and key variable instead of the run's.
    #[command(flatten)]
    pub endpoint: super::flags::EndpointFlags,
    /// Scripts folder holding the prompt flows to render (default the project's scripts/).
    #[arg(long)]
    pub scripts: Option<PathBuf>,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, thiserror::Error)]
pub enum PromptError {
    #[error("{path}: {message}")]
    RunFolder { path: String, message: String },
    #[error("unknown role `{0}` (init | plan | verify | ground | recover)")]
    Role(String),
    #[error("re-running the episode: {0}")]
    Rerun(String),
    #[error(
        "decision {decision} of {run} made no `{role}` planner call before the re-run ended \
         (it has {decisions} decisions; use a decision number from events.jsonl, and --role verify only where a stop was verified)"
    )]
    NotReached {
        decision: u32,
        role: String,
        run: String,
        decisions: usize,
    },
    #[error("{run} has no decision {decision}: its events.jsonl holds {held} (decisions count from 1)", held = decisions_held(*.decisions))]
    NoSuchDecision {
        decision: u32,
        run: String,
        decisions: usize,
    },
    #[error("--send: {0}")]
    Send(String),
    #[error("serializing {what}: {cause}")]
    Serialize {
        what: &'static str,
        cause: serde_json::Error,
    },
}

fn decisions_held(n: usize) -> String {
    match n {
        0 => "no decisions".to_string(),
        1 => "1 decision".to_string(),
        n => format!("{n} decisions"),
    }
}

fn to_json(what: &'static str, v: &impl serde::Serialize) -> Result<Value, PromptError> {
    serde_json::to_value(v).map_err(|cause| PromptError::Serialize { what, cause })
}

fn folder_err(path: &Path, message: impl Into<String>) -> PromptError {
    PromptError::RunFolder {
        path: path.display().to_string(),
        message: message.into(),
    }
}

/// The episode run folder named by `--run` and `--episode`.
pub fn resolve_run(run: &Path, episode: Option<&str>) -> Result<PathBuf, PromptError> {
    let episodes = run.join("episodes");
    let dir = if episodes.is_dir() {
        let mut ids: Vec<String> = std::fs::read_dir(&episodes)
            .map_err(|e| folder_err(&episodes, e.to_string()))?
            .filter_map(|e| e.ok())
            .filter(|e| e.path().join("run.json").is_file())
            .map(|e| e.file_name().to_string_lossy().to_string())
            .collect();
        ids.sort();
        // Folders are named by the episode id, made file-safe when it is not (a folder name
        // given as --episode maps to itself; an older eval may hold the raw id).
        match episode.map(|id| (id, crate::eval::episode_folder_name(id))) {
            Some((id, _)) if ids.iter().any(|i| i == id) => episodes.join(id),
            Some((_, folder)) if ids.contains(&folder) => episodes.join(folder),
            Some((id, _)) => {
                return Err(folder_err(
                    run,
                    format!("no episode `{id}`; episodes: {}", ids.join(", ")),
                ));
            }
            None if ids.len() == 1 => episodes.join(&ids[0]),
            None => {
                return Err(folder_err(
                    run,
                    format!(
                        "{} episodes; pick one with --episode ({})",
                        ids.len(),
                        ids.join(", ")
                    ),
                ));
            }
        }
    } else {
        if let Some(id) = episode {
            let name = run
                .file_name()
                .map(|n| n.to_string_lossy().to_string())
                .unwrap_or_default();
            let recorded = read_json(&run.join("metrics.json"))
                .ok()
                .and_then(|m| m["episode_id"].as_str().map(str::to_string));
            if name != id && recorded.as_deref() != Some(id) {
                return Err(folder_err(
                    run,
                    format!("is a single-episode run folder whose episode is not `{id}`"),
                ));
            }
        }
        run.to_path_buf()
    };
    for needed in ["run.json", "scenario.yaml", "events.jsonl"] {
        if !dir.join(needed).is_file() {
            return Err(folder_err(
                &dir,
                format!("not a run folder: {needed} is missing"),
            ));
        }
    }
    Ok(dir)
}

fn read_json(path: &Path) -> Result<Value, PromptError> {
    let text = std::fs::read_to_string(path).map_err(|e| folder_err(path, e.to_string()))?;
    serde_json::from_str(&text).map_err(|e| folder_err(path, format!("not JSON: {e}")))
}

fn read_events(dir: &Path) -> Result<Vec<DecisionLine>, PromptError> {
    let path = dir.join("events.jsonl");
    let text = std::fs::read_to_string(&path).map_err(|e| folder_err(&path, e.to_string()))?;
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, l)| {
            serde_json::from_str(l).map_err(|e| folder_err(&path, format!("line {}: {e}", i + 1)))
        })
        .collect()
}

/// Options that re-run the recorded episode as it was run.
fn rerun_options(
    dir: &Path,
    run_json: &Value,
    args: &PromptArgs,
    out: PathBuf,
) -> Result<EpisodeOptions, PromptError> {
    let kind = run_json
        .pointer("/planner/kind")
        .and_then(Value::as_str)
        .unwrap_or("heuristic");
    let replayed = kind != "heuristic";
    let switch = |name: &str| {
        run_json
            .pointer(&format!("/harness/{name}"))
            .and_then(Value::as_bool)
    };
    let profile = match run_json
        .pointer("/perception/profile")
        .and_then(Value::as_str)
    {
        None => None,
        Some(name) => Some(
            <PerceptionProfile as ValueEnum>::from_str(name, false).map_err(|_| {
                folder_err(
                    &dir.join("run.json"),
                    format!(
                        "unknown perception profile `{name}` (clean | noisy | hard | calibrated)"
                    ),
                )
            })?,
        ),
    };
    let overrides = RunOverrides {
        planner: Some(if replayed {
            PlannerKind::Replay
        } else {
            PlannerKind::Heuristic
        }),
        replay_from: replayed.then(|| dir.to_path_buf()),
        memory: switch("memory"),
        graph: switch("graph"),
        stop_validation: switch("stop_validation"),
        profile,
        max_steps: run_json["max_steps"]
            .as_u64()
            .and_then(|n| u32::try_from(n).ok()),
        seed: run_json["seed"].as_u64(),
        // The same renderer draws the re-run's frames (the planner's images).
        renderer: run_json
            .pointer("/renderer/active")
            .and_then(Value::as_str)
            .and_then(|r| Renderer::parse(r).ok()),
        // The recorded run's planner settings, so its requests are rebuilt as they were.
        planner_config: recorded_planner_config(dir),
        ..RunOverrides::default()
    };
    Ok(EpisodeOptions {
        out_dir: Some(out),
        overrides,
        quiet: true,
        scripts_dir: args.scripts.clone(),
        capture: Some((args.step, args.role.clone())),
        ..EpisodeOptions::default()
    })
}

/// The `--planner-config` file a run was given, as kept in its folder.
fn recorded_planner_config(dir: &Path) -> Option<PathBuf> {
    Some(dir.join("planner_config.yaml")).filter(|p| p.is_file())
}

/// A scratch folder for the re-run, removed when dropped.
struct Scratch(PathBuf);

impl Scratch {
    fn new() -> Self {
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos())
            .unwrap_or(0);
        Self(std::env::temp_dir().join(format!("harnessvln-prompt-{}-{nanos}", std::process::id())))
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The request as JSON for `--json` and the text rendering: messages, images, budget.
fn describe(captured: &CapturedPrompt) -> Result<Value, PromptError> {
    let req = &captured.request;
    let mut messages = Vec::new();
    let mut images = Vec::new();
    for m in &req.messages {
        let mut text = Vec::new();
        for part in &m.content {
            match part {
                ContentPart::Text { text: t } => text.push(t.clone()),
                ContentPart::Image { data_url, caption, slot } => images.push(json!({
                    "caption": caption,
                    "slot": match slot { ImageSlot::Current => "current".to_string(), ImageSlot::History(s) => format!("history step {s}") },
                    "bytes": data_url.len(),
                    "sha256": image_hash(data_url),
                })),
            }
        }
        messages.push(json!({"role": m.role, "text": text.join("\n")}));
    }
    Ok(json!({
        "decision": captured.decision,
        "step": captured.step,
        "role": req.role,
        "temperature": req.temperature,
        "max_tokens": req.max_tokens,
        "messages": messages,
        "images": images,
        "image_ids_from_prompt_flow": captured.context.get("images").cloned().unwrap_or_default(),
        "trim": to_json("the trim report", &captured.trim)?,
    }))
}

fn render_text(run: &Path, d: &Value) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "prompt of decision {} (env step {}), role {}, run {}",
        d["decision"],
        d["step"],
        d["role"].as_str().unwrap_or(""),
        run.display()
    );
    let _ = writeln!(
        out,
        "temperature {}, max_tokens {}",
        d["temperature"], d["max_tokens"]
    );
    for m in d["messages"].as_array().into_iter().flatten() {
        let _ = writeln!(
            out,
            "\n--- {} ---\n{}",
            m["role"].as_str().unwrap_or("?"),
            m["text"].as_str().unwrap_or("")
        );
    }
    let images = d["images"].as_array().cloned().unwrap_or_default();
    let _ = writeln!(out, "\n--- images ({}) ---", images.len());
    for (i, im) in images.iter().enumerate() {
        let _ = writeln!(
            out,
            "{:>3}. [{}] {}  {} bytes  {}",
            i + 1,
            im["slot"].as_str().unwrap_or(""),
            im["caption"].as_str().unwrap_or(""),
            im["bytes"],
            im["sha256"]
                .as_str()
                .map(|h| &h[..h.len().min(12)])
                .unwrap_or("")
        );
    }
    let dropped = d
        .pointer("/trim/dropped_history_steps")
        .and_then(Value::as_array)
        .map(Vec::len)
        .unwrap_or(0);
    let _ = writeln!(
        out,
        "budget: {} -> {} bytes, {dropped} history images dropped",
        d["trim"]["bytes_before"], d["trim"]["bytes_after"]
    );
    out
}

/// The `--send` part of the text rendering: the reply now beside the recorded one.
fn render_sent(d: &Value, step: u32) -> String {
    let mut out = String::new();
    let sent = &d["sent"];
    let _ = writeln!(
        out,
        "\n--- reply now ({} ms, outcomes {}) ---",
        sent["latency_ms"], sent["outcomes"]
    );
    let _ = writeln!(out, "{}", sent["reply"].as_str().unwrap_or("(no reply)"));
    if !sent["error"].is_null() {
        let _ = writeln!(out, "error: {}", sent["error"]);
    }
    let fallback = if sent["fallback_used"] == true {
        " (fallback)"
    } else {
        ""
    };
    let _ = writeln!(out, "parsed: {}{fallback}", sent["parsed"]);
    let rec = &d["recorded"];
    let _ = writeln!(out, "\n--- recorded at decision {step} ---");
    match rec.get("reply") {
        Some(r) => {
            let _ = writeln!(
                out,
                "{}\n-> {} {}",
                r.as_str().unwrap_or("(no reply)"),
                rec["tool"],
                rec["args"]
            );
        }
        None => {
            let _ = writeln!(
                out,
                "{}",
                rec["note"]
                    .as_str()
                    .unwrap_or("(decision not in events.jsonl)")
            );
        }
    }
    out
}

/// The reply recorded at the decision, if its planner record is of `role`.
fn recorded_reply(events: &[DecisionLine], decision: u32, role: &str) -> Value {
    let Some(line) = events.iter().find(|e| e.decision == decision) else {
        return Value::Null;
    };
    let planner = line.planner.clone().unwrap_or_default();
    if planner["role"].as_str() == Some(role) {
        json!({"kind": planner["kind"], "reply": planner["reply"], "tool": line.tool, "args": line.args})
    } else {
        json!({"note": format!("the recorded planner record of decision {decision} is for role {}", planner["role"])})
    }
}

fn send(
    dir: &Path,
    args: &PromptArgs,
    request: &ChatRequest,
    role: Role,
) -> Result<Value, PromptError> {
    let mut scenario = crate::scenario::load(dir.join("scenario.yaml"))
        .map_err(|e| PromptError::Send(e.to_string()))?;
    let planner_config = args
        .endpoint
        .planner_config
        .clone()
        .or_else(|| recorded_planner_config(dir));
    if let Some(path) = planner_config {
        let file = crate::scenario::load_planner_file(&path)
            .map_err(|e| PromptError::Send(e.to_string()))?;
        scenario.planner.overlay(&file.spec, file.sets_kind);
    }
    let mut cfg = llm_config(&scenario);
    if let Some(u) = &args.endpoint.base_url {
        cfg.base_url = u.clone();
    }
    if let Some(m) = &args.endpoint.model {
        cfg.model = m.clone();
    }
    if args.endpoint.api_key_env.is_some() {
        cfg.api_key_env = args.endpoint.api_key_env.clone();
    }
    if let Some(t) = args.endpoint.limits.llm_timeout {
        cfg.call_timeout_s = t;
    }
    let reask_limit = cfg.reask_limit;
    let mut client = LlmClient::new(cfg).map_err(|e| PromptError::Send(e.to_string()))?;
    let outcome = plan_with_reask(
        &mut client,
        request,
        reask_limit,
        Some(fallback_for(role)),
        None,
    );
    let outcomes = outcome
        .records
        .iter()
        .map(|r| to_json("a call outcome", &r.outcome))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(json!({
        "reply": outcome.records.last().and_then(|r| r.reply_text.clone()),
        "parsed": outcome.value,
        "fallback_used": outcome.fallback_used,
        "error": outcome.error,
        "outcomes": outcomes,
        "latency_ms": outcome.records.iter().map(|r| r.latency_ms).sum::<u64>(),
    }))
}

/// Renders (and with --send, sends) the request; prints to stdout.
pub fn run_prompt(args: &PromptArgs) -> Result<(), PromptError> {
    let role = Role::from_str(&args.role).map_err(|_| PromptError::Role(args.role.clone()))?;
    let dir = resolve_run(&args.run, args.episode.as_deref())?;
    let run_json = read_json(&dir.join("run.json"))?;
    let events = read_events(&dir)?;
    // The re-run would reach a decision the recorded episode never made (an empty or short
    // log) and render a prompt for it as if it had been recorded.
    if args.step == 0 || args.step as usize > events.len() {
        return Err(PromptError::NoSuchDecision {
            decision: args.step,
            run: dir.display().to_string(),
            decisions: events.len(),
        });
    }
    let scratch = Scratch::new();
    let opts = rerun_options(&dir, &run_json, args, scratch.0.clone())?;
    let outcome = run_episode(&dir.join("scenario.yaml"), &opts)
        .map_err(|e| PromptError::Rerun(e.to_string()))?;
    let captured = outcome.captured.ok_or_else(|| PromptError::NotReached {
        decision: args.step,
        role: args.role.clone(),
        run: dir.display().to_string(),
        decisions: events.len(),
    })?;
    let mut description = describe(&captured)?;
    if args.send {
        let sent = send(&dir, args, &captured.request, role)?;
        description["sent"] = sent;
        description["recorded"] = recorded_reply(&events, args.step, &args.role);
    }
    if args.json {
        let text =
            super::output::json_text(&description).map_err(|cause| PromptError::Serialize {
                what: "the prompt description",
                cause,
            })?;
        println!("{text}");
        return Ok(());
    }
    let mut text = render_text(&dir, &description);
    if args.send {
        text.push_str(&render_sent(&description, args.step));
    }
    // Prompts and replies carry scenario text and server output: escaped for the terminal.
    print!("{}", crate::record::names::terminal_text(&text));
    Ok(())
}
