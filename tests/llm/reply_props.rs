//! Robustness of the reply parser: arbitrary text and arbitrary JSON never panic, for
//! every role, and a valid reply survives any surrounding prose and fences.

use harnessvln::planner::{Role, parse_reply};
use proptest::prelude::*;
use serde_json::{Value, json};

fn arb_json() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        any::<i64>().prop_map(|n| json!(n)),
        (-2000.0f64..2000.0).prop_map(|f| json!(f)),
        ".{0,12}".prop_map(Value::String),
        prop_oneof![
            Just("todo_updates"),
            Just("action"),
            Just("stop"),
            Just("STOP"),
            Just("CONTINUE"),
            Just("bbox_2d"),
            Just("forward"),
            Just("completed"),
            Just("todo-1")
        ]
        .prop_map(|s| Value::String(s.to_string())),
    ];
    leaf.prop_recursive(4, 48, 6, |inner| {
        let keys = prop_oneof![
            Just("todo_updates".to_string()),
            Just("action".to_string()),
            Just("stop".to_string()),
            Just("analysis".to_string()),
            Just("decision".to_string()),
            Just("target_view".to_string()),
            Just("bbox_2d".to_string()),
            Just("todos".to_string()),
            Just("text".to_string()),
            Just("reason".to_string()),
            Just("todo_id".to_string()),
            Just("status".to_string()),
            Just("evidence_ids".to_string()),
            "[a-z_]{1,8}",
        ];
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(Value::Array),
            prop::collection::btree_map(keys, inner, 0..6)
                .prop_map(|m| Value::Object(m.into_iter().collect())),
        ]
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_text_never_panics(text in ".{0,400}") {
        for role in Role::ALL {
            let _ = parse_reply(&text, role);
        }
    }

    #[test]
    fn brace_heavy_text_never_panics(text in r#"[{}\[\]":,a-z0-9\\ `\n]{0,300}"#) {
        for role in Role::ALL {
            let _ = parse_reply(&text, role);
        }
    }

    #[test]
    fn arbitrary_json_never_panics(v in arb_json(), prose in "[^{}]{0,40}") {
        let s = v.to_string();
        // A reply cut off mid-way (max_tokens reached), on a char boundary.
        let half: String = s.chars().take(s.chars().count() / 2).collect();
        for text in [s.clone(), format!("```json\n{s}\n```"), format!("{prose} {s} {prose}"), half] {
            for role in Role::ALL {
                let _ = parse_reply(&text, role);
            }
        }
    }

    #[test]
    fn valid_plan_survives_prose_and_fences(
        before in "[^{}`]{0,60}",
        after in "[^{}`]{0,60}",
        action in "[a-z ]{1,20}",
        stop in any::<bool>(),
        fenced in any::<bool>(),
    ) {
        prop_assume!(!action.trim().is_empty());
        let v = json!({"todo_updates": [{"todo_id": "todo-1", "status": "completed", "result": "seen",
                       "evidence_ids": ["ob-000001"]}], "action": action, "stop": stop});
        let body = if fenced { format!("```json\n{v}\n```") } else { v.to_string() };
        let text = format!("{before}{body}{after}");
        prop_assert_eq!(parse_reply(&text, Role::Plan), Ok(v));
    }

    #[test]
    fn verify_boxes_out_of_range_are_rejected(x in 1000.5f64..1e6) {
        let v = json!({"analysis": "", "decision": "STOP", "target_view": "forward", "bbox_2d": [0, 0, x, 10]});
        prop_assert!(parse_reply(&v.to_string(), Role::Verify).is_err());
    }
}
