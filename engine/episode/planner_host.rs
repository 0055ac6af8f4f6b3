use std::cell::RefCell;
use std::str::FromStr;

use rhai::{Dynamic, Engine};
use serde_json::{Value, json};

use crate::harness::Harness;
use crate::jpeg::{ImageError, jpeg_data_url};
use crate::planner::budget::history_cap;
use crate::planner::roles::UnknownRole;
use crate::planner::{
    Availability, BboxScale, BudgetError, ChatBackend, ChatRequest, ContentPart, ImageSlot,
    RequestBudget, Role, Transcript, TrimReport, Unavailable, enforce, fallback_for,
    plan_with_reask,
};
use crate::scenario::PlannerKind;
use crate::script::{ScriptError, ScriptSet, describe_eval_error, from_dyn};
use crate::tools::ToolRegistry;

/// What a planner call reads: the harness (state and frames for the request), the tool
/// registry (exported to a model with native tools) and the planner side itself.
pub struct PlanSession<'a> {
    pub harness: &'a RefCell<Harness>,
    pub tools: &'a ToolRegistry,
    pub planner: &'a RefCell<PlannerHost>,
}

/// Which planner answers `h.plan(role, context)`.
pub enum PlannerBackend {
    /// `scripts/planners/heuristic.rhai`: the offline default, same JSON as the MLLM.
    Heuristic,
    /// An OpenAI-compatible server, or a recorded transcript replayed without network.
    Chat {
        backend: Box<dyn ChatBackend>,
        reask_limit: u32,
        native_tools: bool,
        roles: crate::planner::RoleTable,
        /// Counts failed calls; says when to give up on the endpoint.
        availability: Availability,
    },
}

/// The planner side of a run: scripts (loop, prompt flows, heuristic) and the backend.
pub struct PlannerHost {
    pub scripts: ScriptSet,
    pub backend: PlannerBackend,
    pub transcript: Option<Transcript>,
    pub kind: PlannerKind,
    pub model: Option<String>,
    /// Set by `harnessvln prompt`: capture one request instead of sending it.
    pub capture: Option<PromptCapture>,
    /// Set once the endpoint is given up on; the loop driver then ends the episode as
    /// `planner_unavailable` (see `run::end_episode_planner_unavailable`).
    pub unavailable: Option<Unavailable>,
}

/// `harnessvln prompt`: stop the episode just before the planner is asked `role` during
/// decision `decision` (numbered as in events.jsonl; init belongs to decision 1), keeping
/// what the current prompt flow would send.
#[derive(Debug, Clone)]
pub struct PromptCapture {
    pub decision: u32,
    pub role: String,
    pub captured: Option<CapturedPrompt>,
}

#[derive(Debug, Clone)]
pub struct CapturedPrompt {
    pub decision: u32,
    pub step: u32,
    /// The context the prompt flow built (`system`, `text`, `images`, `state`).
    pub context: Value,
    /// The request as it would go on the wire, after the budget.
    pub request: ChatRequest,
    pub trim: TrimReport,
}

/// Why `h.plan(role, context)` has no proposal. It reaches the loop script as a script
/// error (`code` `planner`) with this message; the loop driver reads how the episode ends
/// from the host's state (`unavailable`, a captured prompt), never from the message.
#[derive(Debug, thiserror::Error)]
pub enum PlanError {
    #[error(transparent)]
    Role(#[from] UnknownRole),
    #[error("no planner script loaded")]
    NoPlannerScript,
    /// The prompt context did not convert to a script value.
    #[error("{0}")]
    Context(Box<rhai::EvalAltResult>),
    /// The planner script's `plan` failed.
    #[error("{0}")]
    Script(ScriptError),
    /// The planner script's reply is not JSON-like.
    #[error("{0}")]
    Reply(Box<rhai::EvalAltResult>),
    #[error("{0}")]
    Image(#[from] ImageError),
    /// A map or recalled view named in the prompt's images could not be read back.
    #[error("image {id}: {cause}")]
    Picture { id: String, cause: String },
    #[error("request over budget: {0}")]
    OverBudget(BudgetError),
    #[error("chat planner expected")]
    NotChat,
    #[error("serializing {what}: {cause}")]
    Serialize {
        what: &'static str,
        cause: serde_json::Error,
    },
    /// The endpoint was given up on (`PlannerHost::unavailable` holds why).
    #[error("planner unavailable: {0}")]
    Unavailable(String),
    /// `harnessvln prompt` holds its request (`PromptCapture::captured`): the expected end
    /// of a capture re-run, not a failure.
    #[error("prompt captured for `harnessvln prompt`; episode stopped before planning")]
    PromptCaptured,
}

/// The message of a script error (`script_err` takes it as a string).
impl From<PlanError> for String {
    fn from(e: PlanError) -> String {
        e.to_string()
    }
}

fn to_json(what: &'static str, v: &impl serde::Serialize) -> Result<Value, PlanError> {
    serde_json::to_value(v).map_err(|cause| PlanError::Serialize { what, cause })
}

/// One image a prompt flow asks for: an observation id, labelled by the host (a current
/// or past view), or `#{observation_id, caption}` labelled by the flow (a map image, a
/// recalled view), which the budget keeps like a current view.
#[derive(Debug, Clone, PartialEq)]
struct ImageRef {
    id: String,
    caption: Option<String>,
}

fn image_ref(v: &Value) -> Option<ImageRef> {
    match v {
        Value::String(id) => Some(ImageRef {
            id: id.clone(),
            caption: None,
        }),
        Value::Object(m) => Some(ImageRef {
            id: m.get("observation_id")?.as_str()?.to_string(),
            caption: m.get("caption").and_then(Value::as_str).map(str::to_string),
        }),
        _ => None,
    }
}

/// Prompt context as the prompt flows build it: `#{system, text, tail, images: [ob ids or
/// #{observation_id, caption}], state}`. `text` is the stable part (task, instructions),
/// `tail` what changes each step.
fn context_parts(context: &Value) -> (String, String, String, Vec<ImageRef>) {
    let field = |key: &str| {
        context
            .get(key)
            .and_then(Value::as_str)
            .unwrap_or("")
            .to_string()
    };
    let (system, text, tail) = (field("system"), field("text"), field("tail"));
    let images = context
        .get("images")
        .and_then(Value::as_array)
        .map(|a| a.iter().filter_map(image_ref).collect())
        .unwrap_or_default();
    (system, text, tail, images)
}

/// The strings of a list the prompt flow returned under `key`, if it returned one.
fn string_list(context: &Value, key: &str) -> Option<Vec<String>> {
    let items = context.get(key)?.as_array()?;
    Some(
        items
            .iter()
            .filter_map(|v| v.as_str().map(str::to_string))
            .collect(),
    )
}

/// The prompt text as one string, for records (`text` then `tail`).
fn context_text(context: &Value) -> (String, String, Vec<ImageRef>) {
    let (system, text, tail, images) = context_parts(context);
    let joined = if tail.is_empty() {
        text
    } else {
        format!("{text}\n{tail}")
    };
    (system, joined, images)
}

/// A prompt flow asks for forward-view history with `history: true` in its context.
fn wants_history(context: &Value) -> bool {
    context
        .get("history")
        .and_then(Value::as_bool)
        .unwrap_or(false)
}

impl PlannerHost {
    /// `capture`: the (decision, role) of `harnessvln prompt`.
    pub fn new(
        scripts: ScriptSet,
        backend: PlannerBackend,
        transcript: Option<Transcript>,
        kind: PlannerKind,
        model: Option<String>,
        capture: Option<(u32, String)>,
    ) -> Self {
        let capture = capture.map(|(decision, role)| PromptCapture {
            decision,
            role,
            captured: None,
        });
        Self {
            scripts,
            backend,
            transcript,
            kind,
            model,
            capture,
            unavailable: None,
        }
    }

    /// `harnessvln prompt` holds its request (`plan` refused with
    /// `PlanError::PromptCaptured`): the expected end of the re-run, not a script failure
    /// to report.
    pub fn prompt_captured(&self) -> bool {
        self.capture.as_ref().is_some_and(|c| c.captured.is_some())
    }

    /// How `role`'s replies write boxes (`normalized_1000` | `pixels`), for its prompt
    /// flow; the offline planner and unknown roles use the harness's 0..1000.
    pub fn bbox_scale(&self, role: &str) -> BboxScale {
        match (&self.backend, Role::from_str(role)) {
            (PlannerBackend::Chat { backend, .. }, Ok(role)) => backend.bbox_scale(role),
            _ => BboxScale::Normalized1000,
        }
    }

    /// Ask the planner for `role`. Returns the proposal JSON and the record for events.jsonl.
    pub fn plan(
        handle: &PlanSession<'_>,
        engine: &Engine,
        role: &str,
        context: &Value,
    ) -> Result<(Value, Value), PlanError> {
        if Self::capture_due(handle, role) {
            let (request, trim) = Self::build_request(handle, Role::from_str(role)?, context)?;
            let (decision, step) = {
                let h = handle.harness.borrow();
                (h.decision() + 1, h.steps())
            };
            if let Some(cap) = handle.planner.borrow_mut().capture.as_mut() {
                cap.captured = Some(CapturedPrompt {
                    decision,
                    step,
                    context: context.clone(),
                    request,
                    trim,
                });
            }
            return Err(PlanError::PromptCaptured);
        }
        let is_heuristic = matches!(handle.planner.borrow().backend, PlannerBackend::Heuristic);
        if is_heuristic {
            return Self::plan_heuristic(handle, engine, role, context);
        }
        Self::plan_chat(handle, role, context)
    }

    fn capture_due(handle: &PlanSession<'_>, role: &str) -> bool {
        let p = handle.planner.borrow();
        let Some(cap) = &p.capture else { return false };
        cap.captured.is_none()
            && cap.role == role
            && handle.harness.borrow().decision() + 1 == cap.decision
    }

    fn plan_heuristic(
        handle: &PlanSession<'_>,
        engine: &Engine,
        role: &str,
        context: &Value,
    ) -> Result<(Value, Value), PlanError> {
        let (ast, display) = {
            let p = handle.planner.borrow();
            (
                p.scripts.ast("planner").cloned(),
                p.scripts.display("planner"),
            )
        };
        let ast = ast.ok_or(PlanError::NoPlannerScript)?;
        let ctx = rhai::serde::to_dynamic(context).map_err(PlanError::Context)?;
        let mut scope = rhai::Scope::new();
        let reply = engine
            .call_fn::<Dynamic>(&mut scope, &ast, "plan", (role.to_string(), ctx))
            .map_err(|e| PlanError::Script(describe_eval_error(&display, &e)))?;
        let proposal = from_dyn(&reply).map_err(PlanError::Reply)?;
        let (_, text, images) = context_text(context);
        let record = json!({
            "kind": "heuristic",
            "role": role,
            "prompt": text,
            "images": images.len(),
            "reply": proposal.to_string(),
            "latency_ms": 0,
        });
        Ok((proposal, record))
    }

    /// The chat request `plan_chat` would send for `context`: the prompt text, forward-view
    /// history when the flow asks for it, the current views, trimmed to the budget.
    pub fn build_request(
        handle: &PlanSession<'_>,
        role: Role,
        context: &Value,
    ) -> Result<(ChatRequest, TrimReport), PlanError> {
        let (system, text, tail, image_ids) = context_parts(context);
        // Images are encoded while holding the harness; no Python is involved here.
        // Order: stable text, history (oldest first, grouped by waypoint), the changing
        // text, then the current views. Every image is preceded by a label naming its
        // observation id, and sent once.
        let (parts, budget, tools) = {
            let h = handle.harness.borrow();
            let mut parts = vec![ContentPart::Text { text }];
            let budget = RequestBudget::from(&h.cfg().context);
            if wants_history(context)
                && let Some(store) = h.views().history()
            {
                // Paper: forward-view history, subsampled so it fits the image budget
                // together with the current views.
                let cap = history_cap(&budget, image_ids.len());
                let mut waypoint: Option<crate::state::Pose2> = None;
                let mut waypoints = 0;
                for (step, img) in store.select(h.steps(), cap) {
                    if image_ids.iter().any(|r| r.id == img.observation_id) {
                        continue;
                    }
                    let pose = h.views().meta(&img.observation_id).map(|m| m.agent_pose);
                    let mut caption = String::new();
                    if let Some(p) = pose
                        && !waypoint.is_some_and(|w| w.dist_to(p.xy()) < 0.05)
                    {
                        waypoints += 1;
                        waypoint = Some(p);
                        caption = format!(
                            "Waypoint {waypoints} (x {:.2} m, y {:.2} m):\n",
                            p.x_m, p.y_m
                        );
                    }
                    caption += &format!("History step {step} [{}]", img.observation_id);
                    parts.push(ContentPart::Image {
                        data_url: img.data_url,
                        caption: Some(caption),
                        slot: ImageSlot::History(step),
                    });
                }
            }
            if !tail.is_empty() {
                parts.push(ContentPart::Text { text: tail });
            }
            for ImageRef { id, caption } in &image_ids {
                let labelled = caption
                    .clone()
                    .or_else(|| h.rendered_image(id).map(|r| r.caption.clone()));
                if let Some(caption) = labelled {
                    let url = h
                        .picture_data_url(id, h.cfg().context.image_max_side_px)
                        .map_err(|e| PlanError::Picture {
                            id: id.clone(),
                            cause: e.to_string(),
                        })?;
                    if let Some(data_url) = url {
                        parts.push(ContentPart::Image {
                            data_url,
                            caption: Some(caption),
                            slot: ImageSlot::Current,
                        });
                    }
                    continue;
                }
                let Some(frame) = h.views().frame(id) else {
                    continue;
                };
                let Some(meta) = h.views().meta(id) else {
                    continue;
                };
                let url = jpeg_data_url(
                    &frame.rgb,
                    frame.width,
                    frame.height,
                    h.cfg().context.image_max_side_px,
                )?;
                // The last views of the list are the current observation; the rest history.
                let current = h.views().latest().contains(id);
                let (slot, caption) = if current {
                    (
                        ImageSlot::Current,
                        format!("Current {} view [{}]", meta.view.to_uppercase(), meta.id),
                    )
                } else {
                    (
                        ImageSlot::History(meta.step),
                        format!("{} view at step {} [{}]", meta.view, meta.step, meta.id),
                    )
                };
                parts.push(ContentPart::Image {
                    data_url: url,
                    caption: Some(caption),
                    slot,
                });
            }
            (parts, budget, handle.tools.openai_tools())
        };
        let p = handle.planner.borrow();
        let (settings, native_tools, model) = match &p.backend {
            PlannerBackend::Chat {
                backend,
                native_tools,
                roles,
                ..
            } => (roles.get(role), *native_tools, backend.model().to_string()),
            // A heuristic run rendered for an MLLM (`harnessvln prompt`): paper defaults.
            PlannerBackend::Heuristic => (
                crate::planner::RoleTable::default().get(role),
                false,
                p.model.clone().unwrap_or_default(),
            ),
        };
        let mut request = ChatRequest::new(role, settings, system, parts);
        if native_tools {
            request.tools = tools.as_array().cloned();
        }
        request.send_each_image_once();
        request.action_ids = string_list(context, "actions");
        let trim = enforce(&budget, &mut request, &model).map_err(PlanError::OverBudget)?;
        Ok((request, trim))
    }

    fn plan_chat(
        handle: &PlanSession<'_>,
        role_name: &str,
        context: &Value,
    ) -> Result<(Value, Value), PlanError> {
        let role = Role::from_str(role_name)?;
        let (_, text, _) = context_text(context);
        let (request, trim) = Self::build_request(handle, role, context)?;
        let decision = handle.harness.borrow().decision() + 1;
        let mut p = handle.planner.borrow_mut();
        let PlannerHost {
            backend,
            transcript,
            ..
        } = &mut *p;
        if let Some(t) = transcript.as_mut() {
            t.set_decision(decision);
        }
        let PlannerBackend::Chat {
            backend,
            reask_limit,
            availability,
            ..
        } = backend
        else {
            return Err(PlanError::NotChat);
        };
        let model = backend.model().to_string();
        let outcome = plan_with_reask(
            backend.as_mut(),
            &request,
            *reask_limit,
            Some(fallback_for(role)),
            transcript.as_mut(),
        );
        // The role's own model, where the run gives it one.
        let model = outcome
            .records
            .last()
            .map(|r| r.model.clone())
            .unwrap_or(model);
        let latency: u64 = outcome.records.iter().map(|r| r.latency_ms).sum();
        let unavailable = outcome
            .records
            .iter()
            .filter_map(|r| availability.observe(r))
            .last();
        let outcomes = outcome
            .records
            .iter()
            .map(|r| to_json("a call outcome", &r.outcome))
            .collect::<Result<Vec<_>, _>>()?;
        let attempts = outcome
            .records
            .iter()
            .map(|r| to_json("a call's attempts", &r.attempts))
            .collect::<Result<Vec<_>, _>>()?;
        let mut record = json!({
            "kind": "llm",
            "role": role_name,
            "model": model,
            "prompt": text,
            "images": request.image_count(),
            "trimmed": to_json("the trim report", &trim)?,
            "reply": outcome.records.last().and_then(|r| r.reply_text.clone()),
            "latency_ms": latency,
            "calls": outcome.records.len(),
            "reasks": outcome.reasks,
            "fallback_used": outcome.fallback_used,
            "error": outcome.error,
            "prompt_tokens": outcome.records.iter().filter_map(|r| r.prompt_tokens).sum::<u64>(),
            "completion_tokens": outcome.records.iter().filter_map(|r| r.completion_tokens).sum::<u64>(),
            "outcomes": outcomes,
            // Per call, each HTTP attempt (status or error, wait before the retry), so a
            // 429 that a retry absorbed is still visible in events.jsonl.
            "attempts": attempts,
            "failed_in_a_row": availability.failed_in_a_row(),
        });
        // The prompt and reply are written to events.jsonl: no key in any encoding.
        backend.redactor().redact_json(&mut record);
        if let Some(u) = unavailable {
            // No proposal: the decision ends here, and the loop driver ends the episode.
            let error = PlanError::Unavailable(u.error.clone());
            p.unavailable = Some(u);
            drop(p);
            handle.harness.borrow_mut().record_mut().planner = Some(record);
            return Err(error);
        }
        let proposal = outcome.value.unwrap_or_else(|| fallback_for(role));
        Ok((proposal, record))
    }
}
