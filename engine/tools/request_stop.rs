//! `request_stop`: the only path to an environment STOP. The planner's request is checked
//! against fresh evidence (F_semantic AND F_geometric AND F_progress); a rejection is
//! recorded with its measured values and the episode goes on.

use serde_json::{Value, json};

use super::depth::{bottom_anchor, to_pixels};
use super::python_faults::python_failure;
use super::tool::{Builtin, spec};
use super::views::{ViewSet, observe_views};
use crate::graph::FailureTarget;
use crate::harness::{Harness, HarnessError, NotTarget, injects, magnitude};
use crate::memory::FailureKind;
use crate::record::EventNote;
use crate::scenario::FaultKind;
use crate::state::Action;
use crate::state::DepthStats;
use crate::stop::{StopInputs, evaluate_stop, route_progress};
use crate::tool_api::{Feedback, ToolName, ToolSpec};
use crate::validate::Rejection;

pub struct RequestStop;

impl Builtin for RequestStop {
    type Plan = ();

    fn spec(&self) -> ToolSpec {
        let evidence = json!({"type": "array", "items": {"type": "string"}});
        spec(
            ToolName::RequestStop.as_str(),
            "Ask the harness to end the episode; it validates semantic, geometric and progress evidence before sending STOP.",
            json!({"type": "object", "properties": {
                "target_view": {"type": ["string", "null"]},
                "bbox_2d": {"type": "array", "items": {"type": "number"}},
                "analysis": {"type": "string"},
                "evidence_ids": evidence
            }, "additionalProperties": false}),
        )
    }

    // The stop checks need fresh evidence, which costs a view: they run in `run`.
    fn check(&self, _h: &Harness, _args: &Value) -> Result<(), Rejection> {
        Ok(())
    }

    fn run(&self, h: &mut Harness, args: &Value, _plan: ()) -> Result<Feedback, HarnessError> {
        request_stop(h, args)
    }
}

fn request_stop(h: &mut Harness, args: &Value) -> Result<Feedback, HarnessError> {
    let tool = ToolName::RequestStop.as_str();
    h.stops_mut().requested();
    if !h.switches().stop_validation {
        h.env_step(Action::Stop, false)?;
        h.stopped("stop_unvalidated");
        h.record_mut().stop_checks = Some(json!({"skipped": true}));
        return Ok(Feedback::ok(tool)
            .with("accepted", true)
            .with("validated", false)
            .steps(1));
    }
    if let Some(fb) = cooldown_refusal(h) {
        return Ok(fb);
    }
    if h.observation_stale() {
        // Fresh evidence means a view from where the agent stands now (no rotation cost).
        observe_views(h, ViewSet::Forward)?;
    }
    // Combined tasks: the route is only a stage; the stop is about the object.
    let (inputs, inputs_note) = if h.task().instruction.is_some() && h.task().target.is_none() {
        route_stop_inputs(h, args)?
    } else {
        (object_stop_inputs(h, args)?, None)
    };
    let mut inputs = inputs;
    let mut checks = evaluate_stop(&inputs, &h.cfg().stop);
    // The verifier is the slow, precise check: asked only when the cheap ones leave the stop
    // standing on a fresh grounding, so a far box is refused by depth without spending a call.
    if h.stop_verifier()
        && inputs.semantic
        && checks.geometric
        && let Some((is_target, detail)) = verify_grounding(h)?
    {
        inputs.semantic = is_target;
        inputs.semantic_detail = detail;
        checks = evaluate_stop(&inputs, &h.cfg().stop);
    }
    checks.note = inputs_note;
    let checks_json = serde_json::to_value(&checks)?;
    h.record_mut().stop_checks = Some(checks_json.clone());
    if checks.accepted {
        let mode = serde_json::to_value(checks.mode)
            .ok()
            .and_then(|m| m.as_str().map(str::to_string))
            .unwrap_or_default();
        let detail = match &checks.note {
            Some(n) => format!("{}; note: {n}", checks.detail),
            None => checks.detail.clone(),
        };
        h.record_mut()
            .note(EventNote::new("stop_accepted").reason(mode).detail(detail));
        h.env_step(Action::Stop, false)?;
        h.stopped("stop_accepted");
        let mut fb = Feedback::ok(tool)
            .with("accepted", true)
            .with("checks", checks_json)
            .steps(1);
        if let Some(g) = h.targets().grounding() {
            fb = fb.evidence(g.observation_id.clone());
        }
        return Ok(fb);
    }
    let step = h.steps();
    h.stops_mut().rejected(&checks.reason, step);
    let fb = Feedback::rejected(
        tool,
        &checks.reason,
        format!("stop rejected: {}", checks.detail),
    )
    .with("checks", checks_json);
    let obs = h.targets().grounding().map(|g| g.observation_id.clone());
    let event_id = h.record_failure(FailureKind::StopRejected, fb.to_json(), obs, &checks.detail);
    h.record_mut().reason_last_event(&checks.reason);
    if let Some(entity_id) = h.targets().grounding().and_then(|g| g.entity_id.clone()) {
        h.annotate_failure(
            &FailureTarget::Entity { entity_id },
            "stop_rejected",
            &event_id,
        );
    }
    // The rejected hypothesis is no longer the target to stop at.
    h.working_mut().clear_target();
    Ok(fb)
}

/// Within the cooldown after a rejected stop the request is refused without measuring: the
/// same evidence from the same place would be rejected again.
fn cooldown_refusal(h: &mut Harness) -> Option<Feedback> {
    let last = h.stops().last_rejection_step()?;
    let since = h.steps().saturating_sub(last);
    let cooldown = h.cfg().stop.cooldown_steps;
    if since >= cooldown {
        return None;
    }
    let tool = ToolName::RequestStop.as_str();
    let detail = format!(
        "stop rejected: a stop was rejected {since} step(s) ago (cooldown {cooldown} steps); approach or change viewpoint first"
    );
    let step = h.steps();
    h.stops_mut().rejected("stop_cooldown", step);
    let fb = Feedback::rejected(tool, "stop_cooldown", detail.clone());
    h.record_failure(FailureKind::StopRejected, fb.to_json(), None, &detail);
    h.record_mut().reason_last_event("stop_cooldown");
    Some(fb)
}

/// F_semantic with the offline planner: the verifier sensor on the grounded box of the fresh
/// view (what an MLLM double-check answers). A refused object is remembered entity-level as
/// not the target. `None` without a fresh grounding to verify.
fn verify_grounding(h: &mut Harness) -> Result<Option<(bool, String)>, HarnessError> {
    let Some(g) = h
        .targets()
        .grounding()
        .filter(|g| h.is_fresh(&g.observation_id))
        .cloned()
    else {
        return Ok(None);
    };
    let Some(frame) = h.views().frame(&g.observation_id) else {
        return Ok(None);
    };
    let verdict = match h.verify_box(&frame, g.box_px, &g.query) {
        Ok(v) => v,
        Err(e) => {
            python_failure(h, ToolName::RequestStop.as_str(), &e);
            return Ok(Some((
                false,
                "the verifier failed; no semantic evidence".into(),
            )));
        }
    };
    let detail = format!(
        "verifier on fresh view {}: {} (confidence {:.2})",
        g.observation_id, verdict.reason, verdict.confidence
    );
    h.record_mut().note(
        EventNote::new("verifier")
            .reason(if verdict.is_target {
                "target"
            } else {
                "not_target"
            })
            .detail(detail.clone()),
    );
    if !verdict.is_target
        && let Some(position) = g.projected_xy
    {
        let step = h.steps();
        h.stops_mut().remember_not_target(NotTarget {
            query: g.query.clone(),
            position,
            entity_id: g.entity_id.clone(),
            step,
        });
    }
    Ok(Some((verdict.is_target, detail)))
}

/// F_semantic and the fresh depth at the grounded box: (visible, why, depth).
fn fresh_grounding_depth(
    h: &mut Harness,
    args: &Value,
) -> Result<(bool, String, Option<DepthStats>), HarnessError> {
    let Some(g) = h.targets().grounding().cloned() else {
        return Ok((false, "no grounded target to stop at".into(), None));
    };
    if !h.is_fresh(&g.observation_id) {
        return Ok((
            false,
            format!(
                "grounding {} is stale for the current pose; ground again",
                g.observation_id
            ),
            None,
        ));
    }
    let Some(frame) = h.views().frame(&g.observation_id) else {
        return Ok((false, "grounded frame no longer in memory".into(), None));
    };
    // The planner's box (0..1000) is measured at its bottom-edge midpoint; the harness's own
    // grounding at the detector's mask anchor (a pixel on the object itself).
    let [u, v] = match args
        .get("bbox_2d")
        .and_then(|b| serde_json::from_value::<[f64; 4]>(b.clone()).ok())
    {
        Some(b)
            if b.iter().all(|v| (0.0..=1000.0).contains(v))
                && b[2] > b[0]
                && b[3] > b[1]
                && b != g.bbox_2d =>
        {
            bottom_anchor(
                to_pixels(b, frame.width, frame.height),
                frame.width,
                frame.height,
            )
        }
        _ => g.anchor_px,
    };
    let depth_faults = h.take_step_faults(ToolName::QueryDepth.as_str());
    if injects(&depth_faults, FaultKind::DepthUnavailable) {
        h.record_mut()
            .note(EventNote::new("fault").detail("depth unavailable (injected)"));
        return Ok((true, format!("{} on {}", g.query, g.observation_id), None));
    }
    let noise = magnitude(&depth_faults, FaultKind::DepthNoise).unwrap_or(0.0);
    let seed = h.seed() + h.steps() as u64;
    let depth = match h.measure_depth(&frame, [u, v], noise, seed) {
        Ok(s) => Some(s),
        Err(e) => {
            python_failure(h, ToolName::RequestStop.as_str(), &e);
            None
        }
    };
    Ok((
        true,
        format!(
            "{} visible on fresh view {} ({})",
            g.query, g.observation_id, g.view
        ),
        depth,
    ))
}

/// Distance to the projected navigation target: the grounded point the agent last
/// navigated toward (before standoff), else the current grounding's projection. Heights
/// count: a target on another floor is as far as the floors are apart, whatever the x, y.
fn projected_distance(h: &Harness) -> Option<f64> {
    let here_z = h.floors().z_m();
    let (target, z) = h.targets().nav_requested_at().or_else(|| {
        let g = h.targets().grounding()?;
        g.projected_xy.map(|xy| (xy, here_z))
    })?;
    Some(h.pose().dist_to(target).hypot(here_z - z))
}

/// Steps since the target was last grounded.
fn target_age(h: &Harness) -> Option<u32> {
    h.targets()
        .grounding()
        .map(|g| h.steps().saturating_sub(g.step))
}

fn object_stop_inputs(h: &mut Harness, args: &Value) -> Result<StopInputs, HarnessError> {
    let (semantic, semantic_detail, depth) = fresh_grounding_depth(h, args)?;
    let target = h.task().target.clone().unwrap_or_default();
    let grounded_target = h.targets().grounding().is_some_and(|g| g.query == target);
    let (progress, progress_detail) = if !grounded_target {
        (
            false,
            format!("the grounded object is not the task target `{target}`"),
        )
    } else if h.switches().memory && h.working().target().is_none() {
        (
            false,
            "no verified target hypothesis in working memory".to_string(),
        )
    } else {
        (true, "verified target hypothesis".to_string())
    };
    Ok(StopInputs {
        semantic,
        semantic_detail,
        depth,
        projected_dist_m: projected_distance(h),
        target_age_steps: target_age(h),
        progress,
        progress_detail,
    })
}

/// Instruction following: the evidence must support the final route segment (not given
/// up), and the endpoint landmark (if the planner grounded one) is measured like an object;
/// pending middle segments come back as a note for the accepted stop.
fn route_stop_inputs(
    h: &mut Harness,
    args: &Value,
) -> Result<(StopInputs, Option<String>), HarnessError> {
    let (progress, progress_detail, note) = route_progress(h.progress().items());
    let landmark_in_view = h
        .targets()
        .grounding()
        .is_some_and(|g| h.is_fresh(&g.observation_id));
    let (semantic, semantic_detail, depth) = if landmark_in_view {
        fresh_grounding_depth(h, args)?
    } else {
        // No landmark in view: the endpoint is supported by arriving at the projected target.
        (
            h.targets().nav_target().is_some(),
            "endpoint supported by the projected navigation target".to_string(),
            None,
        )
    };
    let inputs = StopInputs {
        semantic,
        semantic_detail,
        depth,
        projected_dist_m: projected_distance(h),
        // Without a landmark in view the projected target is the route's own endpoint, not
        // an object last seen some time ago.
        target_age_steps: landmark_in_view.then(|| target_age(h)).flatten(),
        progress,
        progress_detail,
    };
    Ok((inputs, note))
}
