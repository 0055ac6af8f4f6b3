//! Acceptance tests of issue 3 for the event memory.

use std::collections::HashSet;

use serde_json::json;

use super::*;
use crate::state::{IdGen, MemoryConfig, Pose2};

fn evidence(ids: &[&str]) -> HashSet<String> {
    ids.iter().map(|s| s.to_string()).collect()
}

fn upd(todo_id: &str, status: TodoStatus) -> TodoUpdate {
    TodoUpdate {
        todo_id: todo_id.into(),
        status,
        result: None,
        evidence_ids: vec![],
        reason: None,
    }
}

fn three_todos() -> ProgressMemory {
    let mut p = ProgressMemory::new();
    p.add("leave the bedroom", "route");
    p.add("walk down the hallway", "route");
    p.add("find the chair", "object");
    p
}

#[test]
fn ids_are_sequential_and_stable() {
    let p = three_todos();
    let ids: Vec<_> = p.items().iter().map(|i| i.todo_id.as_str()).collect();
    assert_eq!(ids, ["todo-1", "todo-2", "todo-3"]);
}

#[test]
fn two_active_todos_are_impossible() {
    let mut p = three_todos();
    let ev = evidence(&[]);
    p.apply_update(&upd("todo-1", TodoStatus::Active), &ev)
        .expect("first activation");
    let err = p
        .apply_update(&upd("todo-2", TodoStatus::Active), &ev)
        .expect_err("second activation");
    assert_eq!(err.code, RejectCode::TwoActive);
    assert!(err.reason.contains("todo-1"), "{}", err.reason);
    assert_eq!(p.get("todo-2").map(|i| i.status), Some(TodoStatus::Pending));
    assert_eq!(
        p.items()
            .iter()
            .filter(|i| i.status == TodoStatus::Active)
            .count(),
        1
    );
}

#[test]
fn completing_then_activating_in_one_list_is_accepted_in_order() {
    let mut p = three_todos();
    let ev = evidence(&["ob-000003"]);
    p.apply_update(&upd("todo-1", TodoStatus::Active), &ev)
        .expect("activate");
    let done = TodoUpdate {
        result: Some("out of the bedroom".into()),
        evidence_ids: vec!["ob-000003".into()],
        ..upd("todo-1", TodoStatus::Completed)
    };
    // Wrong order first: activating todo-2 while todo-1 is still active is rejected,
    // then the completion and a second activation go through.
    let out = p.apply_updates(
        &[
            upd("todo-2", TodoStatus::Active),
            done,
            upd("todo-2", TodoStatus::Active),
        ],
        &ev,
    );
    assert_eq!(
        out[0].as_ref().map_err(|r| r.code).err(),
        Some(RejectCode::TwoActive)
    );
    assert!(out[1].is_ok() && out[2].is_ok(), "{out:?}");
    assert_eq!(p.active().map(|i| i.todo_id.as_str()), Some("todo-2"));
}

#[test]
fn completion_without_existing_evidence_is_rejected_with_reason() {
    let mut p = three_todos();
    let ev = evidence(&["ob-000001"]);
    let base = TodoUpdate {
        result: Some("I see the door".into()),
        ..upd("todo-1", TodoStatus::Completed)
    };
    let none = p.apply_update(&base, &ev).expect_err("no evidence");
    assert_eq!(none.code, RejectCode::MissingEvidence);
    let fake = TodoUpdate {
        evidence_ids: vec!["ob-999999".into()],
        ..base.clone()
    };
    let fake = p.apply_update(&fake, &ev).expect_err("made-up evidence");
    assert_eq!(fake.code, RejectCode::UnknownEvidence);
    assert!(fake.reason.contains("ob-999999"));
    let no_result = TodoUpdate {
        result: Some("  ".into()),
        evidence_ids: vec!["ob-000001".into()],
        ..base.clone()
    };
    assert_eq!(
        p.apply_update(&no_result, &ev).map_err(|r| r.code).err(),
        Some(RejectCode::MissingResult)
    );
    assert_eq!(p.get("todo-1").map(|i| i.status), Some(TodoStatus::Pending));

    // A real id alongside a made-up one completes, and only the real one is stored.
    let mixed = TodoUpdate {
        evidence_ids: vec!["ob-999999".into(), "ob-000001".into()],
        ..base
    };
    let applied = p.apply_update(&mixed, &ev).expect("one real id");
    assert_eq!(applied.dropped_evidence_ids, ["ob-999999"]);
    assert_eq!(
        p.get("todo-1").map(|i| i.evidence_ids.clone()),
        Some(vec!["ob-000001".to_string()])
    );
}

#[test]
fn evidence_lookup_accepts_closures() {
    let mut p = three_todos();
    let lookup = |id: &str| id.starts_with("tr-");
    let u = TodoUpdate {
        result: Some("depth 0.8 m".into()),
        evidence_ids: vec!["tr-7".into()],
        ..upd("todo-3", TodoStatus::Completed)
    };
    assert!(p.apply_update(&u, &lookup).is_ok());
}

#[test]
fn blocked_needs_a_reason() {
    let mut p = three_todos();
    let ev = evidence(&[]);
    assert_eq!(
        p.apply_update(&upd("todo-2", TodoStatus::Blocked), &ev)
            .map_err(|r| r.code)
            .err(),
        Some(RejectCode::MissingReason)
    );
    let u = TodoUpdate {
        reason: Some("door is closed".into()),
        ..upd("todo-2", TodoStatus::Blocked)
    };
    p.apply_update(&u, &ev).expect("with reason");
    assert_eq!(
        p.get("todo-2").and_then(|i| i.reason.clone()).as_deref(),
        Some("door is closed")
    );
}

#[test]
fn ids_stay_stable_after_reordering() {
    let mut p = three_todos();
    p.reorder(&["todo-3", "todo-1", "todo-2"])
        .expect("valid order");
    let texts: Vec<_> = p
        .items()
        .iter()
        .map(|i| (i.todo_id.as_str(), i.text.as_str()))
        .collect();
    assert_eq!(texts[0], ("todo-3", "find the chair"));
    assert_eq!(
        p.active_or_next().map(|i| i.todo_id.as_str()),
        Some("todo-3")
    );
    // An update addresses the id, not the position.
    p.apply_update(&upd("todo-2", TodoStatus::Active), &evidence(&[]))
        .expect("activate");
    assert_eq!(p.items()[2].status, TodoStatus::Active);
    assert_eq!(p.items()[2].text, "walk down the hallway");
    // A new item continues the counter.
    assert_eq!(p.add("stop", "route"), "todo-4");
    assert!(
        p.reorder(&["todo-1", "todo-1", "todo-2", "todo-3"])
            .is_err()
    );
    assert!(p.reorder(&["todo-1", "todo-2"]).is_err());
}

#[test]
fn completed_items_can_be_revisited() {
    let mut p = three_todos();
    let ev = evidence(&["ob-000002"]);
    let done = TodoUpdate {
        result: Some("done".into()),
        evidence_ids: vec!["ob-000002".into()],
        ..upd("todo-1", TodoStatus::Completed)
    };
    p.apply_update(&done, &ev).expect("complete");
    p.apply_update(&upd("todo-1", TodoStatus::Active), &ev)
        .expect("revisit");
    let item = p.get("todo-1").cloned().expect("exists");
    assert_eq!(item.status, TodoStatus::Active);
    assert!(item.result.is_none() && item.evidence_ids.is_empty());
}

#[test]
fn active_or_next_falls_back_to_first_pending() {
    let mut p = three_todos();
    assert_eq!(
        p.active_or_next().map(|i| i.todo_id.as_str()),
        Some("todo-1")
    );
    let u = TodoUpdate {
        reason: Some("no door".into()),
        ..upd("todo-1", TodoStatus::Blocked)
    };
    p.apply_update(&u, &evidence(&[])).expect("block");
    assert!(p.active().is_none());
    assert_eq!(
        p.active_or_next().map(|i| i.todo_id.as_str()),
        Some("todo-2")
    );
}

#[test]
fn bad_planner_updates_are_rejected_with_reasons_never_panics() {
    let mut p = three_todos();
    let ev = evidence(&["ob-000001"]);
    let reply = json!({"todo_updates": [
        {"todo_id": "todo-9", "status": "active"},
        {"todo_id": "todo-1", "status": "half-finished"},
        {"todo_id": "todo-1", "status": "completed", "result": "x", "evidence_ids": ["ob-424242"]},
        {"status": "active"},
        "todo-2 active",
        {"todo_id": 3, "status": "active"},
        {"todo_id": "todo-2", "status": "active", "evidence_ids": {"a": 1}},
        {"todo_id": "todo-3", "status": "active"}
    ]});
    let out = p.apply_parsed(parse_updates(&reply), &ev);
    let codes: Vec<_> = out
        .iter()
        .map(|r| r.as_ref().err().map(|e| e.code))
        .collect();
    assert_eq!(
        codes,
        [
            Some(RejectCode::UnknownTodo),
            Some(RejectCode::UnknownStatus),
            Some(RejectCode::UnknownEvidence),
            Some(RejectCode::MalformedUpdate),
            Some(RejectCode::MalformedUpdate),
            Some(RejectCode::MalformedUpdate),
            Some(RejectCode::MalformedUpdate),
            None,
        ]
    );
    for r in out.iter().filter_map(|r| r.as_ref().err()) {
        assert!(!r.reason.is_empty());
    }
    assert_eq!(out[1].as_ref().err().and_then(|r| r.index), Some(1));

    let not_json = parse_updates_text("Sure! I will now activate todo-2.");
    assert_eq!(not_json.len(), 1);
    assert_eq!(
        not_json[0].as_ref().err().map(|r| r.code),
        Some(RejectCode::MalformedJson)
    );
    let wrong_shape = parse_updates(&json!({"todo_updates": "todo-2"}));
    assert_eq!(
        wrong_shape[0].as_ref().err().map(|r| r.code),
        Some(RejectCode::MalformedUpdate)
    );
    assert!(parse_updates(&json!({"tool": "observe"})).is_empty());
    assert_eq!(
        parse_updates(&json!(42))[0].as_ref().err().map(|r| r.code),
        Some(RejectCode::MalformedUpdate)
    );
}

#[test]
fn rejections_go_to_reflection_memory() {
    let mut p = three_todos();
    let mut refl = ReflectionMemory::new();
    let mut ids = IdGen::default();
    let pose = Pose2::new(1.0, 2.0, 0.0);
    for r in p.apply_parsed(parse_updates_text("{not json"), &evidence(&[])) {
        if let Err(rej) = r {
            refl.record(
                &mut ids,
                NewFailure::update_rejected(&rej, None, pose, 12, 3.5).unwrap(),
            );
        }
    }
    let ev = refl
        .by_kind(FailureKind::UpdateRejected)
        .next()
        .expect("recorded");
    assert_eq!(ev.event_id, "ev-000001");
    assert_eq!(ev.failure.feedback["code"], "malformed_json");
    assert!(ev.failure.detail.starts_with("malformed_json: "));
}

#[test]
fn reflection_queries_by_kind_subgoal_and_recency() {
    let mut refl = ReflectionMemory::new();
    let mut ids = IdGen::default();
    let sg = |id: &str| {
        Some(SubgoalRef {
            todo_id: id.into(),
            text: format!("goal {id}"),
        })
    };
    let kinds = [
        (FailureKind::Collision, "todo-1"),
        (FailureKind::UnreachableTarget, "todo-2"),
        (FailureKind::Collision, "todo-2"),
        (FailureKind::StopRejected, "todo-3"),
    ];
    for (i, (kind, todo)) in kinds.iter().enumerate() {
        refl.record(
            &mut ids,
            NewFailure {
                kind: *kind,
                subgoal: sg(todo),
                location: Pose2::new(i as f64, 0.0, 0.0),
                step: i as u32 * 10,
                t_s: i as f64,
                feedback: json!({"status": "failed"}),
                observation_id: Some(format!("ob-{:06}", i + 1)),
                detail: String::new(),
            },
        );
    }
    assert_eq!(refl.by_kind(FailureKind::Collision).count(), 2);
    assert_eq!(refl.by_subgoal("todo-2").count(), 2);
    let recent: Vec<_> = refl.recent(2).iter().map(|e| e.event_id.as_str()).collect();
    assert_eq!(recent, ["ev-000003", "ev-000004"]);
    assert_eq!(refl.recent(10).len(), 4);
    assert_eq!(
        refl.get("ev-000002").map(|e| e.failure.kind),
        Some(FailureKind::UnreachableTarget)
    );
    let line = serde_json::to_value(&refl.all()[0]).expect("serialize");
    assert_eq!(line["kind"], "collision");
    assert_eq!(line["subgoal"]["todo_id"], "todo-1");
    assert_eq!(
        FailureKind::parse("no_progress"),
        Some(FailureKind::NoProgress)
    );
    assert_eq!(FailureKind::parse("nope"), None);
}

#[test]
fn working_memory_is_bounded_by_config() {
    let cfg = MemoryConfig {
        panorama_history: 2,
        feedback_history: 3,
    };
    let mut w = WorkingMemory::new(&cfg);
    for i in 0..10u32 {
        w.push_panorama(PanoramaRecord {
            observation_ids: vec![format!("ob-{i}")],
            pose: Pose2::default(),
            step: i,
        });
        w.push_feedback("observe", i, json!({"status": "ok", "i": i}));
    }
    assert_eq!(w.panoramas().map(|p| p.step).collect::<Vec<_>>(), [8, 9]);
    assert_eq!(w.feedback().map(|f| f.step).collect::<Vec<_>>(), [7, 8, 9]);
    assert_eq!(
        w.last_feedback().map(|f| f.feedback["i"].clone()),
        Some(json!(9))
    );
    w.set_current_observation("ob-000010");
    w.set_target(TargetHypothesis {
        entity_id: "en-0001".into(),
        category: "chair".into(),
        position: [1.0, 2.0],
        confidence: 0.8,
        observation_id: Some("ob-000010".into()),
        step: 9,
    });
    let snap = w.snapshot().unwrap();
    assert_eq!(snap["current_observation_id"], "ob-000010");
    assert_eq!(snap["target"]["category"], "chair");
    assert_eq!(snap["feedback"].as_array().map(|a| a.len()), Some(3));
    w.clear_target();
    assert!(w.target().is_none());
}

#[test]
fn snapshot_has_the_events_jsonl_shape() {
    let p = three_todos();
    let snap = p.snapshot().unwrap();
    let first = &snap[0];
    for key in ["todo_id", "text", "status", "result", "evidence_ids"] {
        assert!(first.get(key).is_some(), "missing {key}");
    }
    assert_eq!(first["status"], "pending");
}

fn ops(reply: serde_json::Value) -> Vec<Result<TodoOp, Rejection>> {
    parse_ops(&reply)
}

#[test]
fn add_after_inserts_with_a_fresh_id_then_activates_it() {
    let mut p = three_todos();
    let ev = evidence(&[]);
    let out = p.apply_ops(
        ops(json!({"todo_updates": [
            {"op": "add", "after": "todo-1", "text": "  go through the door ", "kind": "route"},
            {"todo_id": "todo-4", "status": "in_progress"}
        ]})),
        &ev,
    );
    assert!(out.iter().all(Result::is_ok), "{out:?}");
    let ids: Vec<_> = p.items().iter().map(|i| i.todo_id.as_str()).collect();
    assert_eq!(ids, ["todo-1", "todo-4", "todo-2", "todo-3"]);
    assert_eq!(
        p.get("todo-4").map(|i| i.text.as_str()),
        Some("go through the door")
    );
    assert_eq!(p.active().map(|i| i.todo_id.as_str()), Some("todo-4"));
    // No anchor: appended at the end.
    let id = p
        .add_after(None, "stop at the chair", "object")
        .expect("add");
    assert_eq!(id, "todo-5");
    assert_eq!(p.items().last().map(|i| i.todo_id.as_str()), Some("todo-5"));
}

#[test]
fn removed_ids_are_tombstones_never_reused() {
    let mut p = three_todos();
    let ev = evidence(&[]);
    let out = p.apply_ops(
        ops(json!([{"op": "remove", "todo_id": "todo-2", "reason": "the hallway is the bedroom"}])),
        &ev,
    );
    assert!(out[0].is_ok(), "{out:?}");
    assert!(p.get("todo-2").is_none());
    assert_eq!(p.removed().len(), 1);
    let again = p.apply_ops(
        ops(json!([{"todo_id": "todo-2", "status": "active"},
                   {"op": "add", "after": "todo-2", "text": "x"}])),
        &ev,
    );
    for r in &again {
        let e = r.as_ref().expect_err("removed item");
        assert_eq!(e.code, RejectCode::RemovedTodo);
        assert!(e.reason.contains("todo-2 was removed"), "{}", e.reason);
    }
    assert_eq!(
        p.add("new", "route"),
        "todo-4",
        "the counter never goes back"
    );
}

#[test]
fn completed_items_are_neither_removed_nor_rewritten() {
    let mut p = three_todos();
    let ev = evidence(&["ob-000001"]);
    let done = TodoUpdate {
        result: Some("left the bedroom".into()),
        evidence_ids: vec!["ob-000001".into()],
        ..upd("todo-1", TodoStatus::Completed)
    };
    p.apply_update(&done, &ev).expect("complete");
    let out = p.apply_ops(
        ops(json!([{"op": "remove", "todo_id": "todo-1"},
                   {"op": "rewrite", "todo_id": "todo-1", "text": "something else"}])),
        &ev,
    );
    for r in &out {
        assert_eq!(
            r.as_ref().expect_err("completed").code,
            RejectCode::CompletedKept
        );
    }
    assert_eq!(
        p.get("todo-1").map(|i| i.text.as_str()),
        Some("leave the bedroom")
    );
    // A pending item is rewritten in place: same id, same status.
    let out = p.apply_ops(
        ops(json!([{"op": "rewrite", "todo_id": "todo-3", "content": "find the red chair"}])),
        &ev,
    );
    assert!(out[0].is_ok());
    let item = p.get("todo-3").expect("todo-3");
    assert_eq!(
        (item.text.as_str(), item.status),
        ("find the red chair", TodoStatus::Pending)
    );
}

#[test]
fn bad_ops_are_rejected_with_their_reason() {
    let mut p = three_todos();
    let ev = evidence(&[]);
    let out = p.apply_ops(
        ops(json!([
            {"op": "add", "text": "   "},
            {"op": "add", "after": "todo-9", "text": "x"},
            {"op": "rewrite", "todo_id": "todo-1"},
            {"op": "merge", "todo_id": "todo-1"},
            {"op": "remove"},
            {"todo_id": "todo-1", "status": "sort of done"}
        ])),
        &ev,
    );
    let codes: Vec<_> = out
        .iter()
        .map(|r| r.as_ref().expect_err("bad").code)
        .collect();
    assert_eq!(
        codes,
        [
            RejectCode::EmptyText,
            RejectCode::UnknownTodo,
            RejectCode::EmptyText,
            RejectCode::UnknownOp,
            RejectCode::MalformedUpdate,
            RejectCode::UnknownStatus
        ]
    );
    let status = out[5].as_ref().expect_err("status");
    assert!(
        status.reason.contains("in_progress"),
        "lists the spellings: {}",
        status.reason
    );
    assert_eq!(status.index, Some(5));
    assert_eq!(p.items().len(), 3, "nothing was added");
    // A full list refuses more.
    let mut full = ProgressMemory::new();
    for i in 0..MAX_TODOS {
        full.add(&format!("item {i}"), "route");
    }
    let e = full.add_after(None, "one more", "route").expect_err("full");
    assert_eq!(e.code, RejectCode::TooManyTodos);
}

#[test]
fn status_aliases_map_to_the_four_states() {
    for (spelling, status) in [
        ("done", TodoStatus::Completed),
        ("Complete", TodoStatus::Completed),
        ("in_progress", TodoStatus::Active),
        ("In Progress", TodoStatus::Active),
        ("in-progress", TodoStatus::Active),
        ("todo", TodoStatus::Pending),
        ("unreachable", TodoStatus::Blocked),
    ] {
        assert_eq!(TodoStatus::parse(spelling), Some(status), "{spelling}");
    }
    assert_eq!(TodoStatus::parse("skipped"), None);
}
