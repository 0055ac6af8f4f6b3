//! The tools and their registry: the eight built-ins of the paper's Table 1 and the two
//! picture tools `recall` and `show_map` (one file each, behind the one `Tool` interface), Python and Rhai user tools registered the same way,
//! the actions offered to the planner, and the validate -> dispatch -> update pipeline.

mod backtrack;
#[cfg(test)]
mod check_tests;
mod cross_floor;
#[cfg(test)]
mod cross_floor_tests;
mod depth;
mod drive;
mod ground_target;
mod nav_target;
mod navigate_to;
mod observe;
mod observe_panorama;
mod offered;
#[cfg(test)]
mod picture_tests;
mod pipeline;
mod pixel_target;
#[cfg(test)]
mod pixel_target_tests;
mod python_faults;
mod query_depth;
mod recall;
mod registry;
mod request_stop;
mod retrieve_memory;
mod show_map;
mod stairs_walk;
mod tool;
mod update;
mod user_load;
mod user_tool;
mod view_plan;
mod views;

use std::rc::Rc;

pub use depth::{anchor, to_normalized, to_pixels};
pub use offered::{OFFERED_FRONTIERS, offered_actions};
pub use pipeline::{Dispatched, dispatch, validate};
pub use registry::{RegisterError, RegisteredTool, ToolRegistry};
pub use tool::{Builtin, Tool};
pub use update::update;
pub use user_load::{ToolLoadError, ToolLoadProblem, load_user_tools, resolve_tool_path};
pub use views::{ViewSet, observe_views};

use crate::tool_api::{ToolOrigin, ToolSpec};

/// The built-in tools: the paper's Table 1 in its order, then the picture tools.
fn builtins() -> Vec<Rc<dyn Tool>> {
    vec![
        Rc::new(observe::Observe),
        Rc::new(observe_panorama::ObservePanorama),
        Rc::new(retrieve_memory::RetrieveMemory),
        Rc::new(ground_target::GroundTarget),
        Rc::new(query_depth::QueryDepth),
        Rc::new(navigate_to::NavigateTo),
        Rc::new(backtrack::Backtrack),
        Rc::new(request_stop::RequestStop),
        Rc::new(recall::Recall),
        Rc::new(show_map::ShowMap),
    ]
}

/// The built-ins' specs (names, descriptions, argument schemas).
pub fn builtin_tools() -> Vec<ToolSpec> {
    builtins().iter().map(|t| t.spec()).collect()
}

/// A registry holding the built-ins; user tools are added by `load_user_tools`.
pub fn builtin_registry() -> ToolRegistry {
    let mut registry = ToolRegistry::default();
    for tool in builtins() {
        if let Err(e) = registry.register(ToolOrigin::Rust, tool) {
            // The built-ins' schemas are constants; a bad one is caught by the test below.
            eprintln!("harnessvln: built-in tool not registered: {e}");
        }
    }
    registry
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tool_api::ToolName;
    use crate::validate::RejectReason;
    use serde_json::json;

    #[test]
    fn the_registry_exports_every_builtin_as_an_openai_function() {
        let tools = builtin_registry().openai_tools();
        let names: Vec<&str> = tools
            .as_array()
            .unwrap()
            .iter()
            .map(|t| t["function"]["name"].as_str().unwrap())
            .collect();
        let expected: Vec<&str> = ToolName::ALL.iter().map(|t| t.as_str()).collect();
        assert_eq!(names, expected);
        assert_eq!(names.len(), 10);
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
        assert_eq!(e.reason, RejectReason::InvalidArguments);
        let e = r.check_args("teleport", &json!({})).unwrap_err();
        assert_eq!(e.reason, RejectReason::UnknownTool);
        assert!(r.check_args("backtrack", &json!({})).is_err());
    }
}
