//! Per-role reply schemas: a hand-rolled check of the few fields each role must return.
//! Extra fields are allowed (models add commentary); missing or mistyped required ones
//! are not. The error names the field path so the re-ask message can say what to fix.

use super::roles::Role;
use serde_json::{Map, Value};

/// What is wrong with a reply, at which field.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("field `{path}`: {problem}")]
pub struct SchemaError {
    pub path: String,
    pub problem: String,
}

fn err(path: &str, problem: impl Into<String>) -> SchemaError {
    SchemaError {
        path: path.to_string(),
        problem: problem.into(),
    }
}

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "boolean",
        Value::Number(_) => "number",
        Value::String(_) => "string",
        Value::Array(_) => "array",
        Value::Object(_) => "object",
    }
}

fn required<'a>(
    obj: &'a Map<String, Value>,
    path: &str,
    key: &str,
) -> Result<&'a Value, SchemaError> {
    obj.get(key)
        .ok_or_else(|| err(&join(path, key), "is required but missing"))
}

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

fn expect_string<'a>(v: &'a Value, path: &str) -> Result<&'a str, SchemaError> {
    v.as_str()
        .ok_or_else(|| err(path, format!("expected string, found {}", kind(v))))
}

fn expect_object<'a>(v: &'a Value, path: &str) -> Result<&'a Map<String, Value>, SchemaError> {
    v.as_object()
        .ok_or_else(|| err(path, format!("expected object, found {}", kind(v))))
}

fn expect_array<'a>(v: &'a Value, path: &str) -> Result<&'a Vec<Value>, SchemaError> {
    v.as_array()
        .ok_or_else(|| err(path, format!("expected array, found {}", kind(v))))
}

fn optional_string_or_null(
    obj: &Map<String, Value>,
    path: &str,
    key: &str,
) -> Result<(), SchemaError> {
    match obj.get(key) {
        None | Some(Value::Null) | Some(Value::String(_)) => Ok(()),
        Some(v) => Err(err(
            &join(path, key),
            format!("expected string or null, found {}", kind(v)),
        )),
    }
}

/// An action is a name (`"observe"`, `"navigate to left"`) or a tool call object
/// (`{"tool": ..., "args": ...}`); its meaning is checked later by the validator.
fn check_action(v: &Value, path: &str) -> Result<(), SchemaError> {
    match v {
        Value::String(s) if s.trim().is_empty() => Err(err(path, "must not be empty")),
        Value::String(_) | Value::Object(_) => Ok(()),
        other => Err(err(
            path,
            format!("expected string or object, found {}", kind(other)),
        )),
    }
}

/// `bbox_2d` is `[]` (no box) or `[x1, y1, x2, y2]` on the 0..1000 scale with x1<=x2, y1<=y2.
fn check_bbox(v: &Value, path: &str) -> Result<(), SchemaError> {
    let items = expect_array(v, path)?;
    if items.is_empty() {
        return Ok(());
    }
    if items.len() != 4 {
        return Err(err(
            path,
            format!(
                "expected [] or 4 numbers [x1, y1, x2, y2], found {} items",
                items.len()
            ),
        ));
    }
    let mut xs = [0.0f64; 4];
    for (i, item) in items.iter().enumerate() {
        let n = item.as_f64().ok_or_else(|| {
            err(
                &format!("{path}[{i}]"),
                format!("expected number, found {}", kind(item)),
            )
        })?;
        if !(0.0..=1000.0).contains(&n) {
            return Err(err(
                &format!("{path}[{i}]"),
                format!("{n} is outside the normalised range 0..1000"),
            ));
        }
        xs[i] = n;
    }
    if xs[0] > xs[2] || xs[1] > xs[3] {
        return Err(err(path, "expected x1 <= x2 and y1 <= y2"));
    }
    Ok(())
}

fn check_view_and_box(obj: &Map<String, Value>) -> Result<(), SchemaError> {
    match required(obj, "", "target_view")? {
        Value::Null | Value::String(_) => {}
        v => {
            return Err(err(
                "target_view",
                format!("expected string or null, found {}", kind(v)),
            ));
        }
    }
    check_bbox(required(obj, "", "bbox_2d")?, "bbox_2d")
}

/// TODO ops besides status updates; their fields are checked by the progress memory,
/// whose rejections reach the next prompt.
pub const TODO_OPS: [&str; 4] = ["update", "add", "remove", "rewrite"];

fn check_todo_update(v: &Value, path: &str) -> Result<(), SchemaError> {
    let obj = expect_object(v, path)?;
    match obj.get("op") {
        None | Some(Value::Null) => {}
        Some(Value::String(op)) if op.trim().eq_ignore_ascii_case("update") => {}
        Some(Value::String(_)) => return Ok(()),
        Some(other) => {
            return Err(err(
                &join(path, "op"),
                format!(
                    "expected one of {}, found {}",
                    TODO_OPS.join(", "),
                    kind(other)
                ),
            ));
        }
    }
    expect_string(required(obj, path, "todo_id")?, &join(path, "todo_id"))?;
    let status_path = join(path, "status");
    let status = expect_string(required(obj, path, "status")?, &status_path)?;
    if crate::memory::TodoStatus::parse(status).is_none() {
        return Err(err(
            &status_path,
            format!(
                "`{status}` is not one of {}",
                crate::memory::STATUS_SPELLINGS
            ),
        ));
    }
    optional_string_or_null(obj, path, "result")?;
    optional_string_or_null(obj, path, "reason")?;
    match obj.get("evidence_ids") {
        None | Some(Value::Null) => {}
        Some(v) => {
            let ids_path = join(path, "evidence_ids");
            for (i, id) in expect_array(v, &ids_path)?.iter().enumerate() {
                expect_string(id, &format!("{ids_path}[{i}]"))?;
            }
        }
    }
    Ok(())
}

/// Free-text fields of a plan reply: recorded in the decision line; `place_summary` also
/// annotates the current ST-graph place.
pub const PLAN_NOTES: [&str; 4] = [
    "progress_analysis",
    "reasoning_todo",
    "reasoning_action",
    "place_summary",
];

/// The reply shape in one line, for prompts and re-ask messages.
pub fn shape_hint(role: Role) -> &'static str {
    match role {
        Role::Init => r#"{"todos": [{"text": string, "kind": string (optional)}]}"#,
        Role::Plan => {
            r#"{"progress_analysis": string, "todo_updates": [{"todo_id": string, "status": "pending"|"active"|"completed"|"blocked", "result": string (optional), "evidence_ids": [string] (optional), "reason": string (optional)} or {"op": "add", "after": todo_id (optional), "text": string} or {"op": "remove", "todo_id": string, "reason": string} or {"op": "rewrite", "todo_id": string, "text": string}], "reasoning_todo": string, "reasoning_action": string, "place_summary": string (optional), "action": string or object, "stop": boolean}"#
        }
        Role::Ground => {
            r#"{"target_view": string or null, "bbox_2d": [x1, y1, x2, y2] on 0..1000 or []}"#
        }
        Role::Verify => {
            r#"{"analysis": string, "decision": "STOP"|"CONTINUE", "target_view": string or null, "bbox_2d": [x1, y1, x2, y2] on 0..1000 or []}"#
        }
        Role::Recover => r#"{"reason": string, "action": string or object}"#,
    }
}

/// The reply schema of `role` for `response_format: json_schema` (OpenAI strict mode:
/// every object lists all its properties as required and allows no others, so an optional
/// field is nullable). It says the same as `check` in the subset strict mode accepts:
/// `action` is one of `action_ids` (the offered ids; any string without them), statuses and
/// TODO ops are checked by the memory.
///
/// Properties are listed in the order the model should write them, which `required`
/// keeps and the wire body follows (`wire::body_bytes`): reasoning and progress before the
/// action, the decision before its box.
pub fn strict_json_schema(role: Role, action_ids: Option<&[String]>) -> Value {
    use serde_json::json;
    let s = || json!({"type": "string"});
    let action = || match action_ids {
        Some(ids) if !ids.is_empty() => json!({"type": "string", "enum": ids}),
        _ => s(),
    };
    let s_or_null = || json!({"type": ["string", "null"]});
    let bbox = || json!({"type": "array", "items": {"type": "number"}});
    let object = |props: Vec<(&str, Value)>| {
        let required: Vec<&str> = props.iter().map(|(k, _)| *k).collect();
        let properties: Map<String, Value> =
            props.into_iter().map(|(k, v)| (k.to_string(), v)).collect();
        json!({"type": "object", "properties": properties, "required": required,
               "additionalProperties": false})
    };
    match role {
        Role::Init => object(vec![(
            "todos",
            json!({"type": "array", "items": object(vec![("text", s()), ("kind", s_or_null())])}),
        )]),
        Role::Plan => {
            let update = object(vec![
                (
                    "op",
                    json!({"type": ["string", "null"], "enum": ["update", "add", "remove", "rewrite", null]}),
                ),
                ("todo_id", s_or_null()),
                ("status", s_or_null()),
                ("result", s_or_null()),
                (
                    "evidence_ids",
                    json!({"type": ["array", "null"], "items": {"type": "string"}}),
                ),
                ("reason", s_or_null()),
                ("after", s_or_null()),
                ("text", s_or_null()),
            ]);
            object(vec![
                ("progress_analysis", s_or_null()),
                ("todo_updates", json!({"type": "array", "items": update})),
                ("reasoning_todo", s_or_null()),
                ("place_summary", s_or_null()),
                ("reasoning_action", s_or_null()),
                ("action", action()),
                ("stop", json!({"type": "boolean"})),
            ])
        }
        Role::Ground => object(vec![("target_view", s_or_null()), ("bbox_2d", bbox())]),
        Role::Verify => object(vec![
            ("analysis", s()),
            (
                "decision",
                json!({"type": "string", "enum": ["STOP", "CONTINUE"]}),
            ),
            ("target_view", s_or_null()),
            ("bbox_2d", bbox()),
        ]),
        Role::Recover => object(vec![("reason", s()), ("action", action())]),
    }
}

/// Checks a parsed reply against `role`'s schema.
pub fn check(role: Role, reply: &Value) -> Result<(), SchemaError> {
    let obj = expect_object(reply, "(reply)")?;
    match role {
        Role::Plan => {
            let updates = required(obj, "", "todo_updates")?;
            for (i, u) in expect_array(updates, "todo_updates")?.iter().enumerate() {
                check_todo_update(u, &format!("todo_updates[{i}]"))?;
            }
            for key in PLAN_NOTES {
                optional_string_or_null(obj, "", key)?;
            }
            check_action(required(obj, "", "action")?, "action")?;
            match required(obj, "", "stop")? {
                Value::Bool(_) => Ok(()),
                v => Err(err("stop", format!("expected boolean, found {}", kind(v)))),
            }
        }
        Role::Verify => {
            expect_string(required(obj, "", "analysis")?, "analysis")?;
            let decision = expect_string(required(obj, "", "decision")?, "decision")?;
            if decision != "STOP" && decision != "CONTINUE" {
                return Err(err(
                    "decision",
                    format!("`{decision}` is not STOP or CONTINUE"),
                ));
            }
            check_view_and_box(obj)
        }
        Role::Ground => check_view_and_box(obj),
        Role::Init => {
            let todos = required(obj, "", "todos")?;
            for (i, t) in expect_array(todos, "todos")?.iter().enumerate() {
                let path = format!("todos[{i}]");
                let todo = expect_object(t, &path)?;
                let text = expect_string(required(todo, &path, "text")?, &join(&path, "text"))?;
                if text.trim().is_empty() {
                    return Err(err(&join(&path, "text"), "must not be empty"));
                }
                optional_string_or_null(todo, &path, "kind")?;
            }
            Ok(())
        }
        Role::Recover => {
            check_action(required(obj, "", "action")?, "action")?;
            expect_string(required(obj, "", "reason")?, "reason")?;
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn paper_plan_example_is_valid() {
        let v = json!({
            "todo_updates": [{"todo_id": "todo-1", "status": "completed",
                              "result": "saw the door", "evidence_ids": ["ob-000001"]}],
            "action": "navigate to left", "stop": false
        });
        check(Role::Plan, &v).expect("valid");
    }

    #[test]
    fn plan_errors_name_the_field() {
        let v = json!({"todo_updates": [{"todo_id": "todo-1", "status": "done"}, {"op": "add", "text": "x"}], "action": "x", "stop": false});
        check(Role::Plan, &v).expect("an alias and an add op pass");
        let v = json!({"todo_updates": [{"todo_id": "todo-1", "status": "kinda"}], "action": "x", "stop": false});
        let e = check(Role::Plan, &v).expect_err("bad status");
        assert_eq!(e.path, "todo_updates[0].status");
        let v = json!({"todo_updates": [], "action": "x", "stop": "no"});
        assert_eq!(check(Role::Plan, &v).expect_err("bad stop").path, "stop");
        let v = json!({"todo_updates": [], "stop": true});
        let e = check(Role::Plan, &v).expect_err("missing action");
        assert_eq!(e.to_string(), "field `action`: is required but missing");
    }

    #[test]
    fn verify_paper_example_and_bad_boxes() {
        let ok = json!({"analysis": "a chair", "decision": "STOP", "target_view": "forward",
                        "bbox_2d": [350, 200, 600, 800]});
        check(Role::Verify, &ok).expect("valid");
        let none =
            json!({"analysis": "-", "decision": "CONTINUE", "target_view": null, "bbox_2d": []});
        check(Role::Verify, &none).expect("valid");
        for (bbox, path) in [
            (json!([1, 2, 3]), "bbox_2d"),
            (json!([0, 0, 1001, 5]), "bbox_2d[2]"),
            (json!([0, "a", 3, 4]), "bbox_2d[1]"),
            (json!([600, 0, 500, 5]), "bbox_2d"),
        ] {
            let v =
                json!({"analysis": "", "decision": "STOP", "target_view": "left", "bbox_2d": bbox});
            assert_eq!(check(Role::Verify, &v).expect_err("bad box").path, path);
        }
        let v = json!({"analysis": "", "decision": "stop", "target_view": null, "bbox_2d": []});
        assert_eq!(
            check(Role::Verify, &v).expect_err("bad decision").path,
            "decision"
        );
    }

    #[test]
    fn init_ground_recover() {
        check(
            Role::Init,
            &json!({"todos": [{"text": "go to the kitchen", "kind": "room"}, {"text": "stop"}]}),
        )
        .expect("valid");
        assert_eq!(
            check(Role::Init, &json!({"todos": [{"kind": "x"}]}))
                .expect_err("no text")
                .path,
            "todos[0].text"
        );
        check(
            Role::Ground,
            &json!({"target_view": "right", "bbox_2d": [0, 0, 10, 10]}),
        )
        .expect("valid");
        assert_eq!(
            check(Role::Ground, &json!({"bbox_2d": []}))
                .expect_err("no view")
                .path,
            "target_view"
        );
        check(
            Role::Recover,
            &json!({"action": "backtrack", "reason": "blocked"}),
        )
        .expect("valid");
        assert_eq!(
            check(Role::Recover, &json!([1]))
                .expect_err("not object")
                .path,
            "(reply)"
        );
    }

    /// Reasoning first, the action last; `decision` before `bbox_2d`; the action is an
    /// offered id when the prompt offers ids.
    #[test]
    fn strict_schemas_put_reasoning_before_the_action() {
        let order = |role: Role, ids: Option<&[String]>| -> Vec<String> {
            let schema = strict_json_schema(role, ids);
            schema["required"]
                .as_array()
                .expect("required")
                .iter()
                .filter_map(|k| k.as_str().map(str::to_string))
                .collect()
        };
        assert_eq!(
            order(Role::Plan, None),
            [
                "progress_analysis",
                "todo_updates",
                "reasoning_todo",
                "place_summary",
                "reasoning_action",
                "action",
                "stop"
            ]
        );
        assert_eq!(
            order(Role::Verify, None),
            ["analysis", "decision", "target_view", "bbox_2d"]
        );
        assert_eq!(order(Role::Recover, None), ["reason", "action"]);
        let ids = vec!["observe".to_string(), "navigate to left".to_string()];
        for role in [Role::Plan, Role::Recover] {
            let schema = strict_json_schema(role, Some(&ids));
            assert_eq!(
                schema["properties"]["action"],
                serde_json::json!({"type": "string", "enum": ["observe", "navigate to left"]})
            );
            // No ids offered: any string (an empty enum is not a schema).
            let schema = strict_json_schema(role, Some(&[]));
            assert_eq!(
                schema["properties"]["action"],
                serde_json::json!({"type": "string"})
            );
        }
    }

    /// Strict mode's rules hold at every level, and the role's fallback reply uses only
    /// properties the schema declares.
    #[test]
    fn strict_schemas_follow_strict_mode() {
        fn walk(v: &Value, path: &str) {
            if v["type"] == "object" {
                let props = v["properties"].as_object().expect("properties");
                let required: Vec<&str> = v["required"]
                    .as_array()
                    .expect("required")
                    .iter()
                    .filter_map(Value::as_str)
                    .collect();
                assert_eq!(required.len(), props.len(), "{path}");
                assert!(
                    props.keys().all(|k| required.contains(&k.as_str())),
                    "{path}"
                );
                assert_eq!(v["additionalProperties"], false, "{path}");
                for (k, p) in props {
                    walk(p, &format!("{path}.{k}"));
                }
            }
            if let Some(items) = v.get("items") {
                walk(items, &format!("{path}[]"));
            }
        }
        for role in Role::ALL {
            let schema = strict_json_schema(role, None);
            walk(&schema, role.as_str());
            let fallback = crate::planner::roles::fallback_for(role);
            for key in fallback.as_object().expect("object").keys() {
                assert!(schema["properties"].get(key).is_some(), "{role}: {key}");
            }
        }
    }
}
