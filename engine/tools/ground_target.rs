//! `ground_target`: find the query on the current views — the best box, its depth and the
//! world point it projects to. A hit becomes an entity hypothesis in the graph and the
//! target hypothesis in working memory.

use serde_json::{Value, json};

use super::depth::{anchor, to_normalized};
use super::python_faults::{python_failure, python_fault};
use super::tool::{Builtin, spec};
use crate::geometry::Camera;
use crate::graph::EntityObservation;
use crate::harness::{Grounding, Harness, HarnessError, injects};
use crate::memory::TargetHypothesis;
use crate::python::Detection;
use crate::record::EventNote;
use crate::scenario::FaultKind;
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
    let mut skipped = 0usize;
    let mut chosen = None;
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
        chosen = Some((
            obs_id, det, frame, meta, anchor_px, stats, depth_ok, projected,
        ));
        break;
    }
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
    };
    if let Some(xy) = projected {
        let aliases = h.task().aliases.clone();
        h.push_pending_entity(EntityObservation {
            category: query.clone(),
            aliases,
            position: xy,
            confidence: det.score,
            observation_id: obs_id.clone(),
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
    if skipped > 0 {
        fb = fb.with("skipped_not_target", skipped);
    }
    if projected.is_none() {
        fb = fb.with(
            "note",
            "no depth return at the box anchor; no position hypothesis",
        );
    }
    Ok(fb)
}
