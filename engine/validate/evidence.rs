//! Evidence provenance and recency: cited ids exist; a measured view is current.

use serde_json::Value;

use super::reason::{RejectReason, Rejection};
use crate::harness::Harness;
use crate::tool_api::ToolName;

pub fn check_provenance(h: &Harness, tool: &str, args: &Value) -> Result<(), Rejection> {
    if let Some(ids) = args.get("evidence_ids").and_then(Value::as_array) {
        for id in ids.iter().filter_map(Value::as_str) {
            if !h.is_evidence(id) {
                return Err(Rejection::new(
                    RejectReason::UnknownEvidence,
                    format!(
                        "evidence id `{id}` does not name an observation or successful tool result"
                    ),
                ));
            }
        }
    }
    let measures = ToolName::QueryDepth.is(tool);
    if let Some(ob) = args.get("observation_id").and_then(Value::as_str) {
        if !h.views().contains(ob) {
            return Err(Rejection::new(
                RejectReason::UnknownObservation,
                format!("no observation `{ob}`"),
            ));
        }
        if measures && !h.is_fresh(ob) {
            return Err(Rejection::new(
                RejectReason::StaleObservation,
                format!("`{ob}` was taken at another pose; observe again"),
            ));
        }
    }
    if let Some(entity) = args.get("entity_id").and_then(Value::as_str)
        && h.graph().entity_by_id(entity).is_none()
    {
        return Err(Rejection::new(
            RejectReason::UnknownEntity,
            format!("no entity `{entity}` in the graph"),
        ));
    }
    if let Some(place) = args.get("place_id").and_then(Value::as_str)
        && h.graph().place_by_id(place).is_none()
    {
        return Err(Rejection::new(
            RejectReason::UnknownPlace,
            format!("no place `{place}` in the graph"),
        ));
    }
    if measures && args.get("observation_id").is_none() && h.targets().grounding().is_none() {
        return Err(Rejection::new(
            RejectReason::MissingEvidence,
            "query_depth needs an observation_id or a prior grounding",
        ));
    }
    Ok(())
}
