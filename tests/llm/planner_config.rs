//! `--planner-config FILE.yaml` through the real binary: per-role models and request
//! options reach the wire and the run's provenance; bad values are refused at load with
//! `file:line:col: field`, by `run` and by `eval` before any episode starts; the example in
//! docs/mllm.md loads as written.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use serde_json::Value;

use crate::common::episode::{
    PROJECT, RoleScript, assert_ok, harnessvln, llm_planner, role_of, run, scenario_with,
};
use crate::common::fake_openai::{FakeOpenAi, temp_dir};

const SMOKE: &str = "scenarios/smoke/objectnav-in-view.yaml";

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write file");
    path
}

fn read_json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).expect("JSON")
}

#[test]
fn a_planner_config_file_gives_roles_their_model_and_options_and_is_recorded() {
    let dir = temp_dir("planner-config");
    let script = Arc::new(RoleScript::objectnav());
    let s = script.clone();
    let server = FakeOpenAi::start_responder(move |req| s.respond(req));
    let scenario = scenario_with(SMOKE, &dir, llm_planner(&server.base_url(), 2.0, 1), 200);
    let config = write(
        &dir,
        "qwen.yaml",
        "# every role: a JSON object reply, low reasoning effort\n\
         response_format: json_object\n\
         reasoning_effort: low\n\
         roles:\n\
         \x20 plan:\n\
         \x20   model: plan-model\n\
         \x20   temperature: 0.2\n\
         \x20   max_tokens: 3000\n\
         \x20   max_tokens_field: max_completion_tokens\n\
         \x20   response_format: json_schema\n",
    );
    let out = dir.join("run");
    let config_arg = config.to_str().expect("path");
    assert_ok(&run(&scenario, &out, &["--planner-config", config_arg]));

    let reqs = server.requests();
    let plans: Vec<Value> = reqs
        .iter()
        .filter(|r| role_of(r) == "plan")
        .map(|r| r.json())
        .collect();
    let inits: Vec<Value> = reqs
        .iter()
        .filter(|r| role_of(r) == "init")
        .map(|r| r.json())
        .collect();
    assert!(!plans.is_empty() && !inits.is_empty());
    for b in &plans {
        assert_eq!(b["model"], "plan-model");
        assert_eq!(b["temperature"], 0.2);
        assert_eq!(b["max_completion_tokens"], 3000);
        assert!(b.get("max_tokens").is_none());
        assert_eq!(b["response_format"]["type"], "json_schema");
        assert_eq!(b["response_format"]["json_schema"]["name"], "plan_reply");
        assert_eq!(b["reasoning_effort"], "low");
    }
    for b in &inits {
        assert_eq!(b["model"], "fake-model", "the scenario's model");
        assert_eq!(b["max_tokens"], 4096);
        assert_eq!(b["response_format"]["type"], "json_object");
        assert_eq!(b["reasoning_effort"], "low");
    }

    let run_json = read_json(&out.join("run.json"));
    let p = &run_json["planner"];
    assert_eq!(p["roles"]["plan"]["model"], "plan-model");
    assert_eq!(p["roles"]["plan"]["temperature"], 0.2);
    assert_eq!(
        p["roles"]["plan"]["options"]["response_format"],
        "json_schema"
    );
    assert_eq!(
        p["roles"]["plan"]["options"]["max_tokens_field"],
        "max_completion_tokens"
    );
    assert_eq!(p["roles"]["init"]["model"], "fake-model");
    assert_eq!(
        p["roles"]["ground"]["options"]["bbox_scale"],
        "normalized_1000"
    );
    assert_eq!(p["planner_config"]["path"], config_arg);
    let bytes = std::fs::read(&config).expect("config");
    assert_eq!(
        p["planner_config"]["sha256"],
        harnessvln::record::sha256_hex(&bytes)
    );
    assert_eq!(
        std::fs::read(out.join("planner_config.yaml")).expect("kept in the run folder"),
        bytes
    );
    assert!(
        p["user_agent"]
            .as_str()
            .unwrap_or("")
            .starts_with("harnessvln/")
    );
    // Usage is counted by the model each role used.
    let m = read_json(&out.join("metrics.json"));
    assert!(m["usage"]["by_model"]["plan-model"]["calls"].as_u64() > Some(0));
    assert!(m["usage"]["by_model"]["fake-model"]["calls"].as_u64() > Some(0));
}

#[test]
fn bad_planner_config_values_are_refused_at_load_with_file_line_col_and_field() {
    let dir = temp_dir("planner-config-bad");
    let scenario = scenario_with(SMOKE, &dir, serde_json::json!({"kind": "heuristic"}), 50);
    let cases = [
        (
            "enum.yaml",
            "model: m\nresponse_format: xml\n",
            ":2:18: response_format: unknown variant `xml`",
        ),
        (
            "scale.yaml",
            "roles:\n  ground:\n    bbox_scale: inches\n",
            ":3:17: roles.ground.bbox_scale: unknown variant `inches`",
        ),
        (
            "role.yaml",
            "roles:\n  navigate: {temperature: 0.1}\n",
            ":2:3: roles.navigate: unknown field `navigate`",
        ),
        (
            "bounds.yaml",
            "roles:\n  plan:\n    temperature: 3.5\n    max_tokens: 0\n",
            ":3:18: roles.plan.temperature: must lie in",
        ),
        (
            "call.yaml",
            "timeout_s: 10\ncall_timeout_s: -5\n",
            ":2:17: call_timeout_s: must lie in (0, 3600] s, got -5",
        ),
        (
            "typo.yaml",
            "reasoning_efort: low\n",
            ":1:1: reasoning_efort: unknown field",
        ),
    ];
    for (name, text, want) in cases {
        let config = write(&dir, name, text);
        let out = dir.join(format!("run-{name}"));
        let output = run(
            &scenario,
            &out,
            &["--planner-config", config.to_str().expect("path")],
        );
        assert!(!output.status.success(), "{name} was accepted");
        let err = String::from_utf8_lossy(&output.stderr);
        let want = format!("{}{want}", config.display());
        assert!(err.contains(&want), "{name}: want `{want}` in\n{err}");
        assert!(!out.exists(), "{name}: a run folder was made");
    }
    // Both bounds of bounds.yaml are named.
    let output = run(
        &scenario,
        &dir.join("run-bounds-2"),
        &[
            "--planner-config",
            dir.join("bounds.yaml").to_str().expect("path"),
        ],
    );
    let err = String::from_utf8_lossy(&output.stderr);
    assert!(
        err.contains(":4:17: roles.plan.max_tokens: must lie in"),
        "{err}"
    );

    // eval refuses it before any episode runs.
    let suite = dir.join("suite");
    std::fs::create_dir_all(&suite).expect("suite");
    std::fs::copy(&scenario, suite.join("one.yaml")).expect("copy");
    let out = dir.join("eval");
    let mut c = harnessvln();
    c.arg("eval")
        .arg(&suite)
        .arg("--out")
        .arg(&out)
        .args(["--quiet", "--planner-config"])
        .arg(dir.join("enum.yaml"));
    let output = c.output().expect("spawn eval");
    assert_eq!(output.status.code(), Some(2), "{output:?}");
    let err = String::from_utf8_lossy(&output.stderr);
    assert!(
        err.contains("--planner-config") && err.contains("response_format: unknown variant"),
        "{err}"
    );
    assert!(!out.join("episodes").join("one").exists());
}

/// The example after the `planner-config-example` marker in docs/mllm.md loads as written.
#[test]
fn the_documented_planner_config_example_loads() {
    let page =
        std::fs::read_to_string(Path::new(PROJECT).join("docs/mllm.md")).expect("docs/mllm.md");
    let start = page
        .find("<!-- planner-config-example -->")
        .expect("docs/mllm.md marks its planner config example");
    let block = &page[start..];
    let body = block
        .split("```yaml\n")
        .nth(1)
        .and_then(|b| b.split("\n```").next())
        .expect("a yaml block after the marker");
    let dir = temp_dir("docs-planner-config");
    let path = write(&dir, "example.yaml", body);
    let file = harnessvln::scenario::load_planner_file(&path)
        .unwrap_or_else(|e| panic!("docs/mllm.md example: {e}"));
    assert!(
        !file.spec.roles.is_empty(),
        "the example shows per-role settings"
    );
}

/// `--planner-config FIFO` blocked the worker until `--timeout`: a file that is not a regular
/// file is refused before it is opened.
#[test]
fn a_planner_config_that_is_a_fifo_is_refused_without_blocking() {
    let dir = temp_dir("planner-config-fifo");
    let fifo = dir.join("planner.yaml");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .expect("mkfifo");
    assert!(made.success());
    let (tx, rx) = std::sync::mpsc::channel();
    let path = fifo.clone();
    std::thread::spawn(move || {
        let _ = tx.send(harnessvln::scenario::load_planner_file(&path).map(|_| ()));
    });
    let result = rx
        .recv_timeout(std::time::Duration::from_secs(10))
        .expect("load_planner_file blocked on a FIFO");
    let err = result.expect_err("a FIFO was accepted");
    assert!(
        err.to_string().contains("not a regular file") && err.to_string().contains("planner.yaml"),
        "{err}"
    );
    // A directory too.
    let err = harnessvln::scenario::load_planner_file(&dir).expect_err("a directory");
    assert!(err.to_string().contains("not a regular file"), "{err}");
}
