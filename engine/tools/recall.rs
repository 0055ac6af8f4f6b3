//! `recall`: bring a past observation back into the next plan prompt as an image — by its
//! `ob-` id, or the best view of a place (its most recent observation with a picture) or of
//! an entity (of the views it was seen in, the one taken closest to it; the most recent of
//! equals). Unknown ids are refused by the shared provenance check (`unknown_observation`,
//! `unknown_place`, `unknown_entity`); this tool refuses a view without a picture and a
//! recall the next prompt's image budget cannot hold.

use serde_json::{Value, json};

use super::tool::{Builtin, spec};
use crate::harness::{Harness, HarnessError, Recalled};
use crate::tool_api::{Feedback, ToolName, ToolSpec};
use crate::validate::{RejectReason, Rejection};

pub struct Recall;

impl Builtin for Recall {
    type Plan = Recalled;

    fn spec(&self) -> ToolSpec {
        spec(
            ToolName::Recall.as_str(),
            "Show a past observation again in the next prompt: give its observation_id, or a place_id (its most recent view) or entity_id (the view taken closest to it).",
            json!({"type": "object", "properties": {
                "observation_id": {"type": "string", "pattern": "^ob-[0-9]{6}$"},
                "place_id": {"type": "string", "maxLength": 64},
                "entity_id": {"type": "string", "maxLength": 64}
            }, "minProperties": 1, "maxProperties": 1, "additionalProperties": false}),
        )
    }

    fn check(&self, h: &Harness, args: &Value) -> Result<Recalled, Rejection> {
        let arg = |k: &str| args.get(k).and_then(Value::as_str);
        let (asked_for, id) = if let Some(ob) = arg("observation_id") {
            if !h.has_picture(ob) {
                return Err(Rejection::new(
                    RejectReason::NoPicture,
                    format!("`{ob}` has no picture to show (a navigation view keeps depth only)"),
                ));
            }
            (ob, ob.to_string())
        } else if let Some(place) = arg("place_id") {
            (place, best_place_view(h, place)?)
        } else if let Some(entity) = arg("entity_id") {
            (entity, best_entity_view(h, entity)?)
        } else {
            return Err(Rejection::new(
                RejectReason::InvalidArguments,
                "recall needs one of observation_id, place_id, entity_id",
            ));
        };
        let queued = h.pending_recalls().iter().any(|r| r.observation_id == id);
        let in_prompt =
            h.views().latest().len() + h.pending_recalls().len() + usize::from(!queued) + 1; // room for a map image
        let max = h.cfg().context.max_images;
        if in_prompt > max {
            return Err(Rejection::new(
                RejectReason::ImageBudget,
                format!(
                    "the next prompt already holds {} current and {} recalled views of {max} images",
                    h.views().latest().len(),
                    h.pending_recalls().len()
                ),
            ));
        }
        let meta = h.views().meta(&id);
        Ok(Recalled {
            asked_for: asked_for.to_string(),
            view: meta.map(|m| m.view.clone()).unwrap_or_default(),
            step: meta.map(|m| m.step).unwrap_or(0),
            observation_id: id,
        })
    }

    fn run(&self, h: &mut Harness, _args: &Value, r: Recalled) -> Result<Feedback, HarnessError> {
        let fb = Feedback::ok(ToolName::Recall.as_str())
            .with("observation_id", r.observation_id.as_str())
            .with("asked_for", r.asked_for.as_str())
            .with("view", r.view.as_str())
            .with("step", r.step)
            .with("shown_in", "the next prompt")
            .evidence(r.observation_id.clone());
        h.queue_recall(r);
        Ok(fb)
    }
}

/// The place's most recent observation that has a picture.
fn best_place_view(h: &Harness, place: &str) -> Result<String, Rejection> {
    let ids = h
        .graph()
        .place_by_id(place)
        .map(|p| p.observation_ids.clone())
        .unwrap_or_default();
    ids.iter()
        .filter(|id| h.has_picture(id))
        .max_by_key(|id| h.views().meta(id).map(|m| m.step))
        .cloned()
        .ok_or_else(|| {
            Rejection::new(
                RejectReason::NoPicture,
                format!("no view of place `{place}` has a picture to show"),
            )
        })
}

/// Of the views the entity was seen in, the one whose camera stood closest to it (the
/// most recent of equally close ones).
fn best_entity_view(h: &Harness, entity: &str) -> Result<String, Rejection> {
    let Some(e) = h.graph().entity_by_id(entity) else {
        return Err(Rejection::new(
            RejectReason::UnknownEntity,
            format!("no entity `{entity}` in the graph"),
        ));
    };
    let mut best: Option<(f64, u32, &String)> = None;
    for id in e.supporting_views.iter().filter(|id| h.has_picture(id)) {
        let Some(m) = h.views().meta(id) else {
            continue;
        };
        let d = m.camera_pose.dist_to(e.position);
        let better =
            best.is_none_or(|(bd, bs, _)| d < bd - 1e-9 || (d <= bd + 1e-9 && m.step > bs));
        if better {
            best = Some((d, m.step, id));
        }
    }
    best.map(|(_, _, id)| id.clone()).ok_or_else(|| {
        Rejection::new(
            RejectReason::NoPicture,
            format!("no view of entity `{entity}` has a picture to show"),
        )
    })
}
