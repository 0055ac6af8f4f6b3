//! `harnessvln prompt`: re-renders a recorded decision's request with the current prompt
//! flow, and with --send asks a server and shows the reply beside the recorded one.

use crate::common::episode::{
    RoleScript, assert_ok, events, harnessvln, llm_planner, plan_reply, run, scenario_with,
};
use crate::common::fake_openai::{FakeOpenAi, Scripted, temp_dir};
use serde_json::Value;
use std::path::Path;

const SMOKE: &str = "scenarios/smoke/objectnav-in-view.yaml";

fn prompt(args: &[&str]) -> std::process::Output {
    harnessvln()
        .arg("prompt")
        .args(args)
        .output()
        .expect("spawn harnessvln prompt")
}

fn prompt_json(args: &[&str]) -> Value {
    let out = prompt(&[args, &["--json"]].concat());
    assert_ok(&out);
    serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("not JSON ({e}): {}", String::from_utf8_lossy(&out.stdout)))
}

fn user_text(d: &Value) -> String {
    d["messages"]
        .as_array()
        .into_iter()
        .flatten()
        .filter(|m| m["role"] == "user")
        .filter_map(|m| m["text"].as_str())
        .next()
        .unwrap_or("")
        .to_string()
}

fn heuristic_run() -> std::path::PathBuf {
    let dir = temp_dir("prompt-heuristic");
    let out = dir.join("run");
    assert_ok(&run(
        &Path::new(crate::common::episode::PROJECT).join(SMOKE),
        &out,
        &[],
    ));
    out
}

#[test]
fn renders_the_recorded_decision_of_a_heuristic_run() {
    let out = heuristic_run();
    let ev = events(&out);
    let run = out.to_str().expect("utf-8");
    let d = prompt_json(&["--run", run, "--step", "2", "--role", "plan"]);
    assert_eq!(d["decision"], 2);
    // Decision 2 is planned at the step decision 1 ended on.
    assert_eq!(d["step"], ev[0].step, "rendered at the recorded state");
    let text = user_text(&d);
    // Same scripts, same state: the same prompt text as recorded.
    assert_eq!(
        Some(text.as_str()),
        ev[1].planner.as_ref().unwrap()["prompt"].as_str()
    );
    let images = d["images"].as_array().expect("images");
    assert!(
        images.iter().filter(|i| i["slot"] == "current").count() == 4,
        "images: {images:?}"
    );
    assert!(
        images
            .iter()
            .all(|i| i["bytes"].as_u64().is_some_and(|b| b > 100))
    );
    // Plain text form lists the images.
    let plain = prompt(&["--run", run, "--step", "2"]);
    assert_ok(&plain);
    // The re-run stopping at the captured request is the normal end: nothing on stderr.
    assert!(
        plain.stderr.is_empty(),
        "stderr: {}",
        String::from_utf8_lossy(&plain.stderr)
    );
    let s = String::from_utf8_lossy(&plain.stdout);
    assert!(
        s.contains("prompt of decision 2")
            && s.contains("--- images (")
            && s.contains("Available actions:"),
        "{s}"
    );
}

#[test]
fn renders_with_the_current_prompt_flow_not_the_recorded_one() {
    let out = heuristic_run();
    let dir = temp_dir("prompt-scripts");
    let scripts = dir.join("scripts");
    let status = std::process::Command::new("cp")
        .arg("-r")
        .arg(Path::new(crate::common::episode::PROJECT).join("scripts"))
        .arg(&scripts)
        .status()
        .expect("cp");
    assert!(status.success());
    let plan = scripts.join("prompts/plan.rhai");
    let text = std::fs::read_to_string(&plan).expect("plan.rhai");
    std::fs::write(&plan, text.replace("\"Task: \"", "\"EDITED TASK: \""))
        .expect("write plan.rhai");
    let d = prompt_json(&[
        "--run",
        out.to_str().expect("utf-8"),
        "--step",
        "1",
        "--scripts",
        scripts.to_str().expect("utf-8"),
    ]);
    assert!(
        user_text(&d).starts_with("EDITED TASK: Find a chair."),
        "{}",
        user_text(&d)
    );
}

#[test]
fn send_shows_the_new_reply_beside_the_recorded_one() {
    let script = RoleScript::objectnav();
    let server = FakeOpenAi::start_responder(move |req| script.respond(req));
    let dir = temp_dir("prompt-llm");
    let scenario = scenario_with(SMOKE, &dir, llm_planner(&server.base_url(), 2.0, 1), 200);
    let out = dir.join("run");
    assert_ok(&run(&scenario, &out, &[]));
    drop(server);
    let ev = events(&out);
    let replier = FakeOpenAi::start(vec![Scripted::ok(&plan_reply("observe_panorama", false))]);
    let url = replier.base_url();
    let run_dir = out.to_str().expect("utf-8");
    let d = prompt_json(&[
        "--run",
        run_dir,
        "--step",
        "2",
        "--send",
        "--base-url",
        &url,
    ]);
    assert_eq!(
        Some(user_text(&d).as_str()),
        ev[1].planner.as_ref().unwrap()["prompt"].as_str()
    );
    assert_eq!(d["sent"]["parsed"]["action"], "observe_panorama");
    assert_eq!(d["sent"]["outcomes"], serde_json::json!(["ok"]));
    assert_eq!(
        d["recorded"]["reply"],
        ev[1].planner.as_ref().unwrap()["reply"]
    );
    assert_eq!(d["recorded"]["tool"], "navigate_to");
    // The server got exactly the rendered request: same image count.
    let got = replier.requests();
    assert_eq!(got.len(), 1);
    assert_eq!(
        got[0].image_count(),
        d["images"].as_array().map(Vec::len).unwrap_or(0)
    );
}

#[test]
fn bad_requests_are_clear_errors() {
    let out = heuristic_run();
    let run_dir = out.to_str().expect("utf-8");
    let cases: [(&[&str], &str); 4] = [
        (
            &["--run", run_dir, "--step", "99"],
            "has no decision 99: its events.jsonl holds ",
        ),
        (
            &["--run", run_dir, "--step", "1", "--role", "dance"],
            "unknown role `dance`",
        ),
        (
            &[
                "--run",
                run_dir,
                "--episode",
                "other-episode",
                "--step",
                "1",
            ],
            "not `other-episode`",
        ),
        (
            &["--run", "/nonexistent/run", "--step", "1"],
            "not a run folder",
        ),
    ];
    for (args, expected) in cases {
        let o = prompt(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(expected), "{args:?}: stderr was {err}");
        assert!(!err.contains("panicked"));
    }
    // A run whose event log is empty re-ran and rendered decision 3 as if it were recorded.
    let empty = temp_dir("prompt-empty-log");
    let status = std::process::Command::new("cp")
        .arg("-r")
        .arg(&out)
        .arg(empty.join("run"))
        .status()
        .expect("cp");
    assert!(status.success());
    std::fs::write(empty.join("run/events.jsonl"), "").expect("empty the log");
    let empty_run = empty.join("run");
    for step in ["3", "0"] {
        let o = prompt(&["--run", empty_run.to_str().unwrap(), "--step", step]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "--step {step}: {err}");
        assert!(
            err.contains(&format!(
                "has no decision {step}: its events.jsonl holds no decisions"
            )),
            "--step {step}: {err}"
        );
        assert!(o.stdout.is_empty(), "no prompt is rendered");
    }
    let decisions = events(&out).len();
    let o = prompt(&["--run", run_dir, "--step", &(decisions + 1).to_string()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains(&format!("holds {decisions} decisions")),
        "{err}"
    );
    // An evaluation folder: one episode is picked without --episode, two need it.
    let eval = temp_dir("prompt-eval");
    let copy = |name: &str| {
        let status = std::process::Command::new("cp")
            .arg("-r")
            .arg(&out)
            .arg(eval.join("episodes").join(name))
            .status()
            .expect("cp");
        assert!(status.success());
    };
    std::fs::create_dir_all(eval.join("episodes")).expect("mkdir");
    copy("ep-a");
    let eval_dir = eval.to_str().expect("utf-8");
    assert_eq!(
        prompt_json(&["--run", eval_dir, "--step", "1"])["decision"],
        1
    );
    copy("ep-b");
    let o = prompt(&["--run", eval_dir, "--step", "1"]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("pick one with --episode (ep-a, ep-b)"));
    assert_eq!(
        prompt_json(&["--run", eval_dir, "--episode", "ep-b", "--step", "1"])["decision"],
        1
    );
}
