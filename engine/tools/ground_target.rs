//! `ground_target`: find the query on the current views — the best box, its depth and the
//! world point it projects to. A hit becomes an entity hypothesis in the graph and the
//! target hypothesis in working memory. Grounding the target right after an approach
//! arrived judges that approach: nothing found means the hypothesis vanished (reflection
//! memory, `inconsistent_grounding`), and a box where one vanished before is offered only
//! when no other is, flagged.

use serde_json::{Value, json};

use super::depth::{anchor, to_normalized};
use super::python_faults::{python_failure, python_fault};
use super::tool::{Builtin, spec};
use crate::geometry::Camera;
use crate::graph::EntityObservation;
use crate::graph::FailureTarget;
use crate::harness::{Grounding, Harness, HarnessError, Vanished, injects};
use crate::memory::{FailureKind, TargetHypothesis};
use crate::record::EventNote;
use crate::scenario::FaultKind;
use crate::state::Detection;
use crate::tool_api::{Feedback, ToolName, ToolSpec};
use crate::validate::Rejection;

pub struct GroundTarget;

impl Builtin for GroundTarget {
    type Plan = ();

    fn spec(&self) -> ToolSpec {
        spec(
            ToolName::GroundTarget.as_str(),
            "Ground a subgoal or target category to a candidate view and image region on the current views.",
            json!({"type": "object", "properties": {
                "query": {"type": "string", "minLength": 1, "maxLength": 200},
                "view": {"type": "string"}
            }, "additionalProperties": false}),
        )
    }

    fn check(&self, _h: &Harness, _args: &Value) -> Result<(), Rejection> {
        Ok(())
    }

    fn run(&self, h: &mut Harness, args: &Value, _plan: ()) -> Result<Feedback, HarnessError> {
        ground(h, args)
    }
}

fn ground(h: &mut Harness, args: &Value) -> Result<Feedback, HarnessError> {
    let tool = ToolName::GroundTarget.as_str();
    let query = args
        .get("query")
        .and_then(Value::as_str)
        .map(str::to_string)
        .or_else(|| h.task().target.clone())
        .unwrap_or_default();
    let faults = h.take_faults(tool);
    if injects(&faults, FaultKind::PythonException) {
        return Ok(python_fault(h, tool));
    }
    let inject = faults
        .iter()
        .find(|f| matches!(f.inject, FaultKind::FalsePositive | FaultKind::Miss))
        .map(|f| f.inject.as_str());
    let wanted_view = args.get("view").and_then(Value::as_str).map(str::to_string);
    let mut candidates: Vec<(String, Detection, f64)> = Vec::new();
    let views = h.views().latest().to_vec();
    for id in &views {
        let Some(meta) = h.views().meta(id) else {
            continue;
        };
        if wanted_view
            .as_deref()
            .is_some_and(|v| v != meta.view && v != id)
        {
            continue;
        }
        let Some(frame) = h.views().frame(id) else {
            continue;
        };
        let hits = match h.detect(&frame, &query, inject) {
            Ok(hits) => hits,
            Err(e) => return Ok(python_failure(h, tool, &e)),
        };
        for d in hits {
            let rank = d.score * (d.area_px as f64).sqrt();
            candidates.push((id.clone(), d, rank));
        }
    }
    // Best first; a stable sort keeps the first of equal ranks, as a running maximum would.
    candidates.sort_by(|a, b| b.2.total_cmp(&a.2));
    let camera = Camera::from_sim(&h.cfg().sim)?;
    let is_target = h.task().names_target(&query);
    let approached = if is_target {
        h.targets_mut().take_approached()
    } else {
        None
    };
    let mut skipped = 0usize;
    let mut chosen = None;
    let mut vanished_fallback = None;
    for (obs_id, det, _) in candidates {
        let (Some(frame), Some(meta)) =
            (h.views().frame(&obs_id), h.views().meta(&obs_id).cloned())
        else {
            return Ok(Feedback::failed(
                tool,
                "frame_evicted",
                format!("{obs_id} is no longer in memory; observe again"),
            ));
        };
        let anchor_px = match det.anchor {
            Some([u, v]) => [
                (u.max(0.0) as u32).min(frame.width - 1),
                (v.max(0.0) as u32).min(frame.height - 1),
            ],
            None => anchor(det.bbox_px, frame.width, frame.height),
        };
        let seed = h.seed();
        let stats = match h.measure_depth(&frame, anchor_px, 0.0, seed) {
            Ok(s) => s,
            Err(e) => return Ok(python_failure(h, tool, &e)),
        };
        let depth_ok = stats.valid > 0 && stats.median < h.cfg().sim.depth_max_m - 1e-3;
        let projected = depth_ok.then(|| {
            let p = camera.pixel_to_world(
                anchor_px[0] as f64,
                anchor_px[1] as f64,
                stats.median,
                meta.camera_pose,
            );
            [p.x, p.y]
        });
        // Reflection: an object the verifier refused at stop time is not offered again.
        let radius = h.cfg().stop.not_target_radius_m;
        if projected.is_some_and(|xy| h.stops().is_not_target(&query, xy, radius)) {
            skipped += 1;
            continue;
        }
        let candidate = (
            obs_id, det, frame, meta, anchor_px, stats, depth_ok, projected,
        );
        if is_target
            && projected.is_some_and(|xy| h.targets().vanished_near(&query, xy, radius).is_some())
        {
            vanished_fallback = vanished_fallback.or(Some(candidate));
            continue;
        }
        chosen = Some(candidate);
        break;
    }
    let vanished_before = chosen.is_none() && vanished_fallback.is_some();
    let chosen = chosen.or(vanished_fallback);
    if skipped > 0 {
        h.record_mut()
            .note(EventNote::new("not_target_skipped").detail(format!(
                "{skipped} detection(s) of objects refused as not the {query}"
            )));
    }
    let Some((obs_id, det, frame, meta, anchor_px, stats, depth_ok, projected)) = chosen else {
        let mut fb = Feedback::ok(tool)
            .with("found", false)
            .with("query", query.clone());
        if skipped > 0 {
            fb = fb.with("skipped_not_target", skipped).with(
                "note",
                format!("{skipped} detection(s) of objects already refused as not the {query}"),
            );
        }
        if let (Some(xy), true) = (approached, h.switches().memory) {
            fb = fb.with("vanished_xy", json!(xy));
            remember_vanished(h, &query, xy);
        }
        return Ok(fb);
    };
    let bbox_2d = to_normalized(det.bbox_px, frame.width, frame.height);
    let mut grounding = Grounding {
        query: query.clone(),
        observation_id: obs_id.clone(),
        view: meta.view.clone(),
        box_px: det.bbox_px,
        bbox_2d,
        anchor_px,
        score: det.score,
        depth_m: depth_ok.then_some(stats.median),
        projected_xy: projected,
        entity_id: None,
        step: h.steps(),
        vanished_before,
    };
    if let Some(xy) = projected {
        let aliases = h.task().aliases.clone();
        h.push_pending_entity(EntityObservation {
            category: query.clone(),
            aliases,
            position: xy,
            confidence: det.score,
            observation_id: obs_id.clone(),
            floor: h.floors().number(),
        });
    }
    h.targets_mut().set_grounding(grounding.clone());
    h.consolidate_graph()?;
    grounding.entity_id = h.targets().grounding().and_then(|g| g.entity_id.clone());
    if let (Some(xy), true) = (projected, h.switches().memory) {
        let step = h.steps();
        h.working_mut().set_target(TargetHypothesis {
            entity_id: grounding.entity_id.clone().unwrap_or_default(),
            category: query.clone(),
            position: xy,
            confidence: det.score,
            observation_id: Some(obs_id.clone()),
            step,
        });
    }
    h.record_mut().box_px = Some(det.bbox_px);
    let mut fb = Feedback::ok(tool)
        .with("found", true)
        .with("query", query)
        .with("observation_id", obs_id.clone())
        .with("view", meta.view)
        .with("score", det.score)
        .with("box_px", json!(det.bbox_px))
        .with("bbox_2d", json!(bbox_2d))
        .with("anchor_px", json!(anchor_px))
        .with("depth_m", json!(grounding.depth_m))
        .with("depth_std_m", stats.std)
        .with("projected_xy", json!(projected))
        .with("entity_id", json!(grounding.entity_id))
        .evidence(obs_id);
    if let Some(by) = &det.answered_by {
        fb = fb.with("answered_by", by.clone());
    }
    if let Some(label) = &det.label {
        fb = fb.with("detector_label", label.clone());
    }
    if skipped > 0 {
        fb = fb.with("skipped_not_target", skipped);
    }
    if vanished_before {
        h.record_mut()
            .note(EventNote::new("vanished_box").detail(format!(
                "the only {} box lies where an approach found nothing before",
                grounding.query
            )));
        fb = fb.with("vanished_before", true).with(
            "note",
            "an approach arrived here before and found nothing; the only box offered",
        );
    }
    if projected.is_none() {
        fb = fb.with(
            "note",
            "no depth return at the box anchor; no position hypothesis",
        );
    }
    Ok(fb)
}

/// Inconsistent grounding: the approach to `xy` arrived and the target is not found from
/// there. Reflection memory keeps the event; the hypothesis stops being the one to return
/// to (working memory, and a failure on its graph entity for this subgoal).
fn remember_vanished(h: &mut Harness, query: &str, xy: [f64; 2]) {
    let radius = h.cfg().stop.not_target_radius_m;
    let step = h.steps();
    let near = |p: [f64; 2]| (p[0] - xy[0]).hypot(p[1] - xy[1]) <= radius;
    let entity = h
        .working()
        .target()
        .filter(|t| near(t.position) && !t.entity_id.is_empty())
        .map(|t| t.entity_id.clone());
    if h.working().target().is_some_and(|t| near(t.position)) {
        h.working_mut().clear_target();
    }
    let vanished = Vanished {
        query: query.to_string(),
        position: xy,
        step,
    };
    if !h.targets_mut().remember_vanished(vanished, radius) {
        return;
    }
    let detail = format!(
        "the {query} grounded at ({:.2}, {:.2}) was not found again once the approach arrived",
        xy[0], xy[1]
    );
    let observation = h.views().latest().first().cloned();
    let feedback = json!({"query": query, "position": xy});
    let event_id = h.record_failure(
        FailureKind::InconsistentGrounding,
        feedback,
        observation,
        &detail,
    );
    if let Some(entity_id) = entity {
        h.annotate_failure(
            &FailureTarget::Entity { entity_id },
            FailureKind::InconsistentGrounding.as_str(),
            &event_id,
        );
    }
}
