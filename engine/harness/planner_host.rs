use std::str::FromStr;

use rhai::{Dynamic, Engine};
use serde_json::{Value, json};

use crate::planner::{
    ChatBackend, ChatRequest, ContentPart, ImageSlot, RequestBudget, Role, Transcript, enforce, fallback_for,
    jpeg_data_url, plan_with_reask,
};
use crate::script::{HarnessHandle, ScriptSet, describe_eval_error, from_dyn};

/// Which planner answers `h.plan(role, context)`.
pub enum PlannerBackend {
    /// `scripts/planners/heuristic.rhai`: the offline default, same JSON as the MLLM.
    Heuristic,
    /// An OpenAI-compatible server, or a recorded transcript replayed without network.
    Chat { backend: Box<dyn ChatBackend>, reask_limit: u32, native_tools: bool, roles: crate::planner::RoleTable },
}

/// The planner side of a run: scripts (loop, prompt flows, heuristic) and the backend.
pub struct PlannerHost {
    pub scripts: ScriptSet,
    pub backend: PlannerBackend,
    pub transcript: Option<Transcript>,
    pub kind: String,
    pub model: Option<String>,
}

/// Prompt context as the prompt flows build it: `#{system, text, images: [ob ids], state}`.
fn context_text(context: &Value) -> (String, String, Vec<String>) {
    let system = context.get("system").and_then(Value::as_str).unwrap_or("").to_string();
    let text = context.get("text").and_then(Value::as_str).unwrap_or("").to_string();
    let images = context
        .get("images")
        .and_then(Value::as_array)
        .map(|a| a.iter().filter_map(|v| v.as_str().map(str::to_string)).collect())
        .unwrap_or_default();
    (system, text, images)
}

impl PlannerHost {
    /// Ask the planner for `role`. Returns the proposal JSON and the record for events.jsonl.
    pub fn plan(handle: &HarnessHandle, engine: &Engine, role: &str, context: &Value) -> Result<(Value, Value), String> {
        let is_heuristic = matches!(handle.planner.borrow().backend, PlannerBackend::Heuristic);
        if is_heuristic {
            return Self::plan_heuristic(handle, engine, role, context);
        }
        Self::plan_chat(handle, role, context)
    }

    fn plan_heuristic(handle: &HarnessHandle, engine: &Engine, role: &str, context: &Value) -> Result<(Value, Value), String> {
        let (ast, display) = {
            let p = handle.planner.borrow();
            (p.scripts.ast("planner").cloned(), p.scripts.display("planner"))
        };
        let ast = ast.ok_or("no planner script loaded")?;
        let ctx = rhai::serde::to_dynamic(context).map_err(|e| e.to_string())?;
        let mut scope = rhai::Scope::new();
        let reply = engine
            .call_fn::<Dynamic>(&mut scope, &ast, "plan", (role.to_string(), ctx))
            .map_err(|e| describe_eval_error(&display, &e).to_string())?;
        let proposal = from_dyn(&reply).map_err(|e| e.to_string())?;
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

    fn plan_chat(handle: &HarnessHandle, role_name: &str, context: &Value) -> Result<(Value, Value), String> {
        let role = Role::from_str(role_name).map_err(|e| e.to_string())?;
        let (system, text, image_ids) = context_text(context);
        // Images are encoded while holding the harness; no Python is involved here.
        let (parts, budget, tools) = {
            let h = handle.harness.borrow();
            let mut parts = vec![ContentPart::Text { text: text.clone() }];
            for id in &image_ids {
                let Some(frame) = h.frame(id) else { continue };
                let Some(meta) = h.observations.get(id) else { continue };
                let url = jpeg_data_url(&frame.rgb, frame.width, frame.height, h.cfg.context.image_max_side_px)
                    .map_err(|e| e.to_string())?;
                // The last views of the list are the current observation; the rest history.
                let current = h.latest_views.contains(id);
                let slot = if current { ImageSlot::Current } else { ImageSlot::History(meta.step) };
                parts.push(ContentPart::Image { data_url: url, caption: Some(format!("{} {} (step {})", meta.id, meta.view, meta.step)), slot });
            }
            (parts, RequestBudget::from(&h.cfg.context), h.registry.openai_tools())
        };
        let mut p = handle.planner.borrow_mut();
        let PlannerHost { backend, transcript, .. } = &mut *p;
        let PlannerBackend::Chat { backend, reask_limit, native_tools, roles } = backend else {
            return Err("chat planner expected".into());
        };
        let mut request = ChatRequest::new(role, roles.get(role), system, parts);
        if *native_tools {
            request.tools = tools.as_array().cloned();
        }
        let model = backend.model().to_string();
        let trim = enforce(&budget, &mut request, &model).map_err(|e| format!("request over budget: {e}"))?;
        let outcome = plan_with_reask(backend.as_mut(), &request, *reask_limit, Some(fallback_for(role)), transcript.as_mut());
        let latency: u64 = outcome.records.iter().map(|r| r.latency_ms).sum();
        let record = json!({
            "kind": "llm",
            "role": role_name,
            "model": model,
            "prompt": text,
            "images": request.image_count(),
            "trimmed": serde_json::to_value(&trim).unwrap_or(Value::Null),
            "reply": outcome.records.last().and_then(|r| r.reply_text.clone()),
            "latency_ms": latency,
            "calls": outcome.records.len(),
            "reasks": outcome.reasks,
            "fallback_used": outcome.fallback_used,
            "error": outcome.error,
            "prompt_tokens": outcome.records.iter().filter_map(|r| r.prompt_tokens).sum::<u64>(),
            "completion_tokens": outcome.records.iter().filter_map(|r| r.completion_tokens).sum::<u64>(),
            "outcomes": outcome.records.iter().map(|r| serde_json::to_value(r.outcome).unwrap_or(Value::Null)).collect::<Vec<_>>(),
        });
        let proposal = outcome.value.unwrap_or_else(|| fallback_for(role));
        Ok((proposal, record))
    }
}
