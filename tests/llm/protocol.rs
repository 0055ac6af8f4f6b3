//! The MLLM prompt protocol over loopback HTTP in the real pybullet world: TODO list ops
//! (add, remove, rewrite) and `place_summary` from the planner's replies, refused ops told
//! back in the next prompt, every image labelled with its observation id and sent once.

use std::collections::{HashSet, VecDeque};

use crate::common::episode::{
    RoleScript, assert_ok, events, init_reply, llm_planner, message_text, metrics, role_of, run,
    scenario_with, verify_stop,
};
use crate::common::fake_openai::{Captured, FakeOpenAi, temp_dir};
use serde_json::{Value, json};

const SMOKE: &str = "scenarios/smoke/objectnav-in-view.yaml";

fn plan(updates: Value, action: &str, summary: &str) -> String {
    json!({
        "progress_analysis": "the chair is in view",
        "todo_updates": updates,
        "reasoning_todo": "keep the list to what is left",
        "place_summary": summary,
        "reasoning_action": "the offered action that gets closer",
        "action": action,
        "stop": false
    })
    .to_string()
}

/// The user message's parts of a request: (label text before the image, image url).
fn labelled_images(req: &Captured) -> Vec<(String, String)> {
    let v = req.json();
    let mut out = Vec::new();
    let parts = v["messages"][1]["content"]
        .as_array()
        .cloned()
        .unwrap_or_default();
    for (i, p) in parts.iter().enumerate() {
        if p["type"] == "image_url" {
            let label = i
                .checked_sub(1)
                .and_then(|j| parts[j]["text"].as_str())
                .unwrap_or("")
                .to_string();
            let url = p["image_url"]["url"].as_str().unwrap_or("").to_string();
            out.push((label, url));
        }
    }
    out
}

#[test]
fn llm_edits_the_todo_list_and_annotates_places_with_labelled_images() {
    let plans: VecDeque<String> = [
        plan(
            json!([
                {"op": "add", "after": "todo-1", "text": "walk up to the chair", "kind": "object"},
                {"op": "add", "text": "scratch item", "kind": "object"},
                {"op": "remove", "todo_id": "todo-9", "reason": "no such item"}
            ]),
            "ground_target",
            "a grey room with a wooden chair",
        ),
        plan(
            json!([
                {"op": "rewrite", "todo_id": "todo-2", "text": "approach the chair"},
                {"op": "remove", "todo_id": "todo-3", "reason": "not needed"}
            ]),
            "approach target",
            "next to the chair",
        ),
        plan(json!([]), "ground_target", "next to the chair"),
    ]
    .into_iter()
    .collect();
    let script = RoleScript::new(
        vec![("plan", plans)],
        vec![
            ("init", init_reply()),
            (
                "plan",
                json!({"todo_updates": [], "action": "request_stop", "stop": true}).to_string(),
            ),
            ("verify", verify_stop()),
        ],
    );
    let server = FakeOpenAi::start_responder(move |req| script.respond(req));
    let dir = temp_dir("llm-protocol");
    let scenario = scenario_with(SMOKE, &dir, llm_planner(&server.base_url(), 5.0, 1), 200);
    let out = dir.join("run");
    assert_ok(&run(&scenario, &out, &[]));
    let ev = events(&out);
    assert_eq!(metrics(&out)["success"], 1, "metrics: {}", metrics(&out));

    // The ops as the progress memory applied them.
    let first = &ev[0];
    let ops: Vec<Value> = first.todo_updates.clone();
    assert_eq!(ops[0]["op"], "add");
    assert_eq!(ops[0]["todo_id"], "todo-2");
    assert_eq!(ops[0]["after"], "todo-1");
    assert_eq!(ops[1]["todo_id"], "todo-3");
    assert_eq!(ops[2]["rejected"]["code"], "unknown_todo", "{ops:?}");
    let texts: Vec<String> = ev[1]
        .todos
        .as_array()
        .expect("todos")
        .iter()
        .map(|t| {
            format!(
                "{} {}",
                t["todo_id"].as_str().unwrap_or(""),
                t["text"].as_str().unwrap_or("")
            )
        })
        .collect();
    assert_eq!(
        texts,
        ["todo-1 find a chair", "todo-2 approach the chair"],
        "{texts:?}"
    );
    assert_eq!(ev[1].todo_updates[0]["op"], "rewrite");
    assert_eq!(ev[1].todo_updates[1]["op"], "remove");

    // The reply notes are in the decision line, the summary on the current place.
    let notes = first.reasoning.as_ref().expect("reasoning recorded");
    assert_eq!(notes["progress_analysis"], "the chair is in view");
    assert_eq!(
        notes["reasoning_action"],
        "the offered action that gets closer"
    );
    assert_eq!(notes["place_summary"], "a grey room with a wooden chair");
    assert!(
        notes["place_id"]
            .as_str()
            .is_some_and(|p| p.starts_with("pl-")),
        "{notes}"
    );

    let requests: Vec<Captured> = server.requests();
    let plans: Vec<&Captured> = requests.iter().filter(|r| role_of(r) == "plan").collect();
    assert!(plans.len() >= 4, "{} plan requests", plans.len());
    // The refused remove reaches the planner in the next plan prompt, as text.
    let second = message_text(&plans[1].json()["messages"][1]);
    assert!(
        second.contains("refused") && second.contains("todo-9") && second.contains("unknown_todo"),
        "second plan prompt: {second}"
    );
    // Every image is labelled with its observation id, and sent once per request.
    let mut labelled = 0;
    for r in &requests {
        let images = labelled_images(r);
        let mut urls = HashSet::new();
        for (label, url) in &images {
            assert!(
                label.contains("[ob-")
                    && (label.contains("Current ") || label.contains("History step ")),
                "unlabelled image, label {label:?}"
            );
            assert!(urls.insert(url.clone()), "image sent twice under {label:?}");
            labelled += 1;
        }
    }
    assert!(labelled > 0, "no images were sent");
    // Stable first: the task opens the user text, the step counter comes later.
    let first_text = plans[0].json()["messages"][1]["content"][0]["text"]
        .as_str()
        .unwrap_or("")
        .to_string();
    assert!(
        first_text.starts_with("Task: ") && !first_text.contains("Step "),
        "{first_text}"
    );
    // Feedback numbers are rounded in what the planner reads.
    let later = message_text(&plans[2].json()["messages"][1]);
    let feedback = later
        .lines()
        .find(|l| l.starts_with("Last tool feedback: "))
        .expect("feedback line");
    assert!(
        !feedback
            .split(|c: char| !(c.is_ascii_digit() || c == '.'))
            .any(|n| n.split('.').nth(1).is_some_and(|d| d.len() > 2)),
        "unrounded number in {feedback}"
    );
}
