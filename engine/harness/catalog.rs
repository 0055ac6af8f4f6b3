use serde_json::json;

use crate::tools::{ToolOrigin, ToolRegistry, ToolSpec};

fn spec(name: &str, description: &str, parameters: serde_json::Value) -> ToolSpec {
    ToolSpec {
        name: name.into(),
        description: description.into(),
        parameters,
    }
}

/// The eight tools of the paper's Table 1, with their argument schemas.
pub fn builtin_tools() -> Vec<ToolSpec> {
    let evidence = json!({"type": "array", "items": {"type": "string"}});
    let bbox = json!({"type": "array", "items": {"type": "number", "minimum": 0, "maximum": 1000}, "minItems": 4, "maxItems": 4});
    vec![
        spec(
            "observe",
            "Capture the current RGB-D observation and agent pose (forward view, or four views at 0/90/180/270 degrees; each 30-degree turn costs one step).",
            json!({"type": "object", "properties": {"views": {"enum": ["forward", "four"]}}, "additionalProperties": false}),
        ),
        spec(
            "observe_panorama",
            "Capture a 12-view panorama at 30-degree headings (12 steps).",
            json!({"type": "object", "properties": {}, "additionalProperties": false}),
        ),
        spec(
            "retrieve_memory",
            "Retrieve task-relevant places, entities and failures from memory and the ST graph.",
            json!({"type": "object", "properties": {"query": {"type": "string", "maxLength": 500}}, "additionalProperties": false}),
        ),
        spec(
            "ground_target",
            "Ground a subgoal or target category to a candidate view and image region on the current views.",
            json!({"type": "object", "properties": {
                "query": {"type": "string", "minLength": 1, "maxLength": 200},
                "view": {"type": "string"}
            }, "additionalProperties": false}),
        ),
        spec(
            "query_depth",
            "Estimate the depth and its uncertainty (median and std of a 5x5 patch) at a grounded region.",
            json!({"type": "object", "properties": {
                "observation_id": {"type": "string", "pattern": "^ob-[0-9]{6}$"},
                "bbox_2d": bbox,
                "pixel": {"type": "array", "items": {"type": "integer", "minimum": 0}, "minItems": 2, "maxItems": 2}
            }, "additionalProperties": false}),
        ),
        spec(
            "navigate_to",
            "Invoke the Navigation Executor for a validated target: a world point, a grounded entity, a frontier, a map direction or a graph place.",
            json!({"type": "object", "properties": {
                "target": {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2},
                "entity_id": {"type": "string", "pattern": "^en-[0-9]+$"},
                "frontier": {"type": "integer", "minimum": 0},
                "direction": {"enum": ["forward", "left", "right", "behind"]},
                "place_id": {"type": "string", "pattern": "^pl-[0-9]+$"},
                "distance_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 20},
                "standoff_m": {"type": "number", "minimum": 0, "maximum": 3},
                "evidence_ids": evidence,
                "todo_id": {"type": "string"}
            }, "additionalProperties": false, "minProperties": 1}),
        ),
        spec(
            "backtrack",
            "Return to a previously visited graph place and verify arrival with a fresh observation.",
            json!({"type": "object", "properties": {"place_id": {"type": "string", "pattern": "^pl-[0-9]+$"}}, "required": ["place_id"], "additionalProperties": false}),
        ),
        spec(
            "request_stop",
            "Ask the harness to end the episode; it validates semantic, geometric and progress evidence before sending STOP.",
            json!({"type": "object", "properties": {
                "target_view": {"type": ["string", "null"]},
                "bbox_2d": {"type": "array", "items": {"type": "number"}},
                "analysis": {"type": "string"},
                "evidence_ids": evidence
            }, "additionalProperties": false}),
        ),
    ]
}

pub fn builtin_registry() -> ToolRegistry {
    let mut registry = ToolRegistry::default();
    for spec in builtin_tools() {
        registry
            .register(spec, ToolOrigin::Rust, None)
            .expect("built-in tool schemas are valid");
    }
    registry
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_registry_exports_all_eight_tools_as_openai_functions() {
        let tools = builtin_registry().openai_tools();
        let names: Vec<&str> = tools
            .as_array()
            .unwrap()
            .iter()
            .map(|t| t["function"]["name"].as_str().unwrap())
            .collect();
        assert_eq!(
            names,
            [
                "observe",
                "observe_panorama",
                "retrieve_memory",
                "ground_target",
                "query_depth",
                "navigate_to",
                "backtrack",
                "request_stop"
            ]
        );
        assert_eq!(tools[0]["type"], "function");
    }

    #[test]
    fn arguments_are_checked_against_the_schema_with_a_reason() {
        let r = builtin_registry();
        assert!(
            r.check_args("navigate_to", &json!({"target": [1.0, 2.0]}))
                .is_ok()
        );
        let e = r
            .check_args("navigate_to", &json!({"target": [1.0]}))
            .unwrap_err();
        assert_eq!(e.code, "invalid_arguments");
        let e = r.check_args("teleport", &json!({})).unwrap_err();
        assert_eq!(e.code, "unknown_tool");
        assert!(r.check_args("backtrack", &json!({})).is_err());
    }
}
