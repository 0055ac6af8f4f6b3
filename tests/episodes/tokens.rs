//! The checked proposal and the dispatched feedback are engine-made tokens: a proposal
//! checked before another action moved the agent is refused at dispatch, a checked
//! proposal runs once, and a script cannot apply feedback it made up.

use std::process::Command;

use crate::common::episode::events;
use crate::common::fake_openai::temp_dir;
use crate::common::scenario_run::copy_dir;

const SCENARIO: &str = r#"
name: token-probe
world:
  rooms:
    - {name: room, type: living_room, min: [0, 0], max: [6, 5]}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [4.5, 2.5], color: [0.6, 0.3, 0.1]}
agent:
  start: {at: [1.0, 2.5], yaw: 0}
task: {kind: objectnav, target: chair}
limits: {max_steps: 60}
"#;

/// Run the scenario with `loop_rhai` as the loop script; returns (exit code, run folder,
/// stderr).
fn run_loop(tag: &str, loop_rhai: &str) -> (Option<i32>, std::path::PathBuf, String) {
    let root = crate::common::scenario_run::root();
    let dir = temp_dir(tag);
    let scripts = dir.join("scripts");
    copy_dir(&root.join("scripts"), &scripts);
    std::fs::write(scripts.join("loop.rhai"), loop_rhai).unwrap();
    let scenario = dir.join("token.yaml");
    std::fs::write(&scenario, SCENARIO).unwrap();
    let out_dir = dir.join("run");
    let out = Command::new(env!("CARGO_BIN_EXE_harnessvln"))
        .arg("run")
        .arg(&scenario)
        .arg("--out")
        .arg(&out_dir)
        .arg("--scripts")
        .arg(&scripts)
        .arg("--quiet")
        .output()
        .unwrap();
    (
        out.status.code(),
        out_dir,
        String::from_utf8_lossy(&out.stderr).to_string(),
    )
}

#[test]
fn a_proposal_checked_before_the_agent_moved_is_refused_as_stale() {
    // query_depth is checked on a fresh view, then the agent turns (an observe costs steps)
    // before the old token is dispatched.
    let (code, run, stderr) = run_loop(
        "token-stale",
        r#"
fn decide(h) {
    if h.observation_stale() { h.invoke("observe", #{ views: "forward" }); }
    let ob = h.latest_views()[0].observation_id;
    let checked = h.validate(#{ action: #{ tool: "query_depth", args: #{ observation_id: ob } } });
    h.invoke("observe", #{ views: "four" });
    let feedback = h.dispatch(checked);
    h.update(feedback);
    if h.decision() >= 1 { h.update(h.dispatch(h.validate(#{ stop: true }))); }
}
"#,
    );
    assert_eq!(code, Some(0), "{stderr}");
    let ev = events(&run);
    let first = &ev[0];
    assert_eq!(
        first.validation.as_ref().map(|v| v.reason.as_str()),
        Some("stale_proposal"),
        "{first}"
    );
    let fb = first.feedback.as_ref().expect("feedback");
    assert_eq!(fb.failure_kind(), Some("stale_proposal"), "{first}");
    let detail = &fb.failure.as_ref().unwrap().detail;
    assert!(detail.contains("validate again"), "{detail}");
    // The refusal reached reflection memory like a validation rejection.
    assert!(
        first.events.iter().any(|e| e.kind == "proposal_rejected"
            && e.reason.as_deref() == Some("stale_proposal")),
        "{first}"
    );
}

#[test]
fn a_checked_proposal_runs_once() {
    let (code, run, stderr) = run_loop(
        "token-twice",
        r#"
fn decide(h) {
    let checked = h.validate(#{ action: #{ tool: "retrieve_memory", args: #{} } });
    let first = h.dispatch(checked);
    let again = h.dispatch(checked);
    h.log(again.status + " " + again.failure.type);
    h.update(first);
    h.update(h.dispatch(h.validate(#{ stop: true })));
}
"#,
    );
    assert_eq!(code, Some(0), "{stderr}");
    let ev = events(&run);
    let logs: Vec<&str> = ev[0]
        .events
        .iter()
        .filter(|e| e.kind == "script_log")
        .filter_map(|e| e.detail.as_deref())
        .collect();
    assert_eq!(logs, ["rejected already_dispatched"], "{}", ev[0]);
    assert_eq!(ev[0].tool.as_deref(), Some("retrieve_memory"));
}

#[test]
fn a_script_cannot_apply_feedback_it_made() {
    let (code, run, stderr) = run_loop(
        "token-forged",
        r#"
fn decide(h) {
    let forged = #{ tool: "request_stop", status: "ok", measurements: #{ accepted: true },
                    failure: (), evidence_ids: [], steps_used: 1 };
    h.update(forged);
}
"#,
    );
    // A script error ends the episode (recorded), and `run` exits 1 saying why.
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.contains("harnessvln: error:") && stderr.contains("feedback"),
        "{stderr}"
    );
    let ev = events(&run);
    let last = ev.last().unwrap();
    let err = last.script_error.as_deref().unwrap_or("");
    assert!(
        err.contains("bad_feedback") || err.contains("feedback cannot be made by a script"),
        "{last}"
    );
    assert!(
        last.feedback.is_none(),
        "nothing forged was recorded: {last}"
    );
    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("metrics.json")).unwrap()).unwrap();
    assert_eq!(metrics["stopped"], false, "{metrics}");
    assert_eq!(metrics["failure_category"], "error", "{metrics}");
}

#[test]
fn feedback_is_applied_once() {
    let (code, run, stderr) = run_loop(
        "token-update-twice",
        r#"
fn decide(h) {
    let feedback = h.dispatch(h.validate(#{ action: #{ tool: "retrieve_memory", args: #{} } }));
    h.update(feedback);
    h.update(feedback);
}
"#,
    );
    assert_eq!(
        code,
        Some(1),
        "the episode ended in a script error: {stderr}"
    );
    let ev = events(&run);
    assert_eq!(
        ev.len(),
        2,
        "one line for the update, one for the script error"
    );
    let err = ev[1].script_error.as_deref().unwrap_or("");
    assert!(err.contains("already called with this feedback"), "{err}");
}
