//! Strict reply schemas as the server receives them: in an episode in the real pybullet
//! world with `response_format: json_schema`, the serialized bodies list each schema's
//! properties in the order the model should write them (reasoning and progress before the
//! action, `decision` before `bbox_2d`), `required` in the same order, and the plan's
//! `action` is an enum of exactly the ids its prompt offers.

use crate::common::episode::{
    RoleScript, assert_ok, events, llm_planner, message_text, metrics, planner, role_of, run,
    scenario_with,
};
use crate::common::fake_openai::{Captured, FakeOpenAi, temp_dir};
use crate::ordered_json::Ordered;

const SMOKE: &str = "scenarios/smoke/objectnav-in-view.yaml";
const SCHEMA: [&str; 3] = ["response_format", "json_schema", "schema"];

/// The ids of the prompt's "Available actions:" list (`- "id": description`).
pub fn offered_ids(req: &Captured) -> Vec<String> {
    let text = message_text(&req.json()["messages"][1]);
    text.lines()
        .skip_while(|l| !l.starts_with("Available actions:"))
        .skip(1)
        .take_while(|l| l.starts_with("- \""))
        .filter_map(|l| {
            l.strip_prefix("- \"")?
                .split_once("\":")
                .map(|(id, _)| id.to_string())
        })
        .collect()
}

/// The episode's requests with every role's reply schema sent strict.
pub fn strict_schema_episode(tag: &str) -> Vec<Captured> {
    let script = RoleScript::objectnav();
    let server = FakeOpenAi::start_responder(move |req| script.respond(req));
    let dir = temp_dir(tag);
    let mut planner_block = llm_planner(&server.base_url(), 5.0, 1);
    planner_block["response_format"] = "json_schema".into();
    let scenario = scenario_with(SMOKE, &dir, planner_block, 200);
    let out = dir.join("run");
    assert_ok(&run(&scenario, &out, &[]));
    assert_eq!(metrics(&out)["success"], 1, "metrics: {}", metrics(&out));
    for e in events(&out) {
        assert_eq!(planner(&e)["fallback_used"], false, "{}", planner(&e));
    }
    server.requests()
}

#[test]
fn strict_schemas_go_out_reasoning_first_with_offered_ids_as_the_action_enum() {
    let requests = strict_schema_episode("schema-order");
    let by_role =
        |role: &str| -> Vec<&Captured> { requests.iter().filter(|r| role_of(r) == role).collect() };
    let plans = by_role("plan");
    let verifies = by_role("verify");
    assert!(plans.len() >= 3 && !verifies.is_empty() && !by_role("init").is_empty());

    let plan_order = [
        "progress_analysis",
        "todo_updates",
        "reasoning_todo",
        "place_summary",
        "reasoning_action",
        "action",
        "stop",
    ];
    let mut enums = Vec::new();
    for r in &plans {
        let body = Ordered::parse(&r.body);
        let props: Vec<&str> = SCHEMA.iter().copied().chain(["properties"]).collect();
        let required: Vec<&str> = SCHEMA.iter().copied().chain(["required"]).collect();
        assert_eq!(body.keys_at(&props), plan_order);
        assert_eq!(body.strings_at(&required), plan_order);
        // A TODO update names its item before saying what happened to it.
        let update: Vec<&str> = props
            .iter()
            .copied()
            .chain(["todo_updates", "items", "properties"])
            .collect();
        let keys = body.keys_at(&update);
        assert_eq!(keys[..3], ["op", "todo_id", "status"], "{keys:?}");
        // The action is one of the ids this prompt lists, all of them, in their order.
        let ids = offered_ids(r);
        assert!(ids.len() >= 3, "{ids:?}");
        let action =
            r.json()["response_format"]["json_schema"]["schema"]["properties"]["action"].clone();
        assert_eq!(action["type"], "string");
        let listed: Vec<String> = action["enum"]
            .as_array()
            .expect("an enum")
            .iter()
            .filter_map(|v| v.as_str().map(str::to_string))
            .collect();
        assert_eq!(listed, ids);
        enums.push(listed);
    }
    // The enum follows the decision: what is offered changes as the episode goes on.
    assert!(
        enums.windows(2).any(|w| w[0] != w[1]),
        "every plan offered the same ids: {enums:?}"
    );
    assert!(
        enums
            .iter()
            .any(|e| e.contains(&"approach target".to_string()))
    );

    for r in &verifies {
        let body = Ordered::parse(&r.body);
        let props: Vec<&str> = SCHEMA.iter().copied().chain(["properties"]).collect();
        let order = ["analysis", "decision", "target_view", "bbox_2d"];
        assert_eq!(body.keys_at(&props), order);
        let required: Vec<&str> = SCHEMA.iter().copied().chain(["required"]).collect();
        assert_eq!(body.strings_at(&required), order);
    }
}
