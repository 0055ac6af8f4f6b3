//! User tools (Python and Rhai files listed in a scenario's `tools:`) run through the same
//! registry, validation and dispatch as the built-ins, in the real pybullet world: a
//! scripted planner calls each one and the test reads events.jsonl.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use harnessvln::record::DecisionLine;
use harnessvln::tool_api::Feedback;
use serde_json::Value;

/// One 5 x 4 m room; the agent stands 1 m from the wall at x = 5 (its face is at 4.95, the
/// wall being 0.1 m thick and centred on the edge), facing it, and 2 m from the wall at
/// y = 4 (face at 3.95) on its left. The chair is behind it, out of the forward view.
const SCENARIO: &str = r#"
name: user-tools
world:
  rooms:
    - {name: room, type: living_room, min: [0, 0], max: [5, 4]}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [1.0, 2.0], color: [0.6, 0.3, 0.1]}
agent:
  start: {at: [3.95, 2.0], yaw: 0}
task: {kind: objectnav, target: chair}
limits: {max_steps: 36}
"#;

/// One call per decision; then observe until the step budget ends the episode.
const PLANNER: &str = r#"
fn plan(role, ctx) {
    if role == "init" { return #{ todos: [#{ text: "find a chair", kind: "object" }] }; }
    if role == "verify" { return #{ analysis: "none", decision: "CONTINUE", target_view: (), bbox_2d: [] }; }
    let s = ctx.state;
    let offered = [];
    for a in s.offered { offered.push(a.id); }
    let script = [
        #{ action: #{ tool: "free_space_ahead", args: #{ within_m: 0.8 } } },
        #{ action: #{ tool: "free_space_ahead", args: #{ within_m: 1.5 } } },
        #{ action: #{ tool: "free_space_ahead", args: #{ within_m: "far" } } },
        #{ action: #{ tool: "bearing_to", args: #{ target: [3.95, 4.0] } } },
        #{ action: #{ tool: "flaky_sensor", args: #{} } },
        #{ action: #{ tool: "sloppy_tool", args: #{} } },
        // By its offered id, as an MLLM reading the prompt's action list would.
        #{ action: if "free_space_ahead" in offered { "free_space_ahead" } else { "not offered" } },
        #{ action: #{ tool: "reentrant", args: #{} } },
    ];
    let d = s.decision;
    if d < script.len() { return script[d]; }
    #{ action: "observe" }
}
"#;

const FLAKY: &str = r#"
SPEC = {"name": "flaky_sensor", "description": "A sensor driver that always fails.",
        "parameters": {"type": "object", "properties": {}}}


def run(args, context):
    reading = context["step"]
    raise ValueError(f"sensor offline at step {reading}")
"#;

const SLOPPY: &str = r#"
SPEC = {"name": "sloppy_tool", "description": "Misspells its return key.",
        "parameters": {"type": "object", "properties": {}}}


def run(args, context):
    return {"measurments": {"x": 1}}
"#;

// A Rhai tool may read state but not call tools: `h` has no `invoke`.
const REENTRANT: &str = "fn spec() { #{ name: \"reentrant\", description: \"Tries to call a tool.\", parameters: #{ type: \"object\" } } }
fn run(h, args) {
    let fb = h.invoke(\"observe\", #{});
    #{ measurements: #{} }
}
";

fn example(rel: &str) -> String {
    crate::common::scenario_run::root()
        .join(rel)
        .display()
        .to_string()
}

/// Write the scenario (with `tools`) and planner into a fresh temp dir.
fn write_scenario(dir: &Path, tools: &[String]) -> PathBuf {
    let planner = dir.join("planner.rhai");
    std::fs::write(&planner, PLANNER).unwrap();
    let list = tools
        .iter()
        .map(|t| format!("  - {t}\n"))
        .collect::<String>();
    let text = format!(
        "{SCENARIO}planner: {{script: {}}}\ntools:\n{list}",
        planner.display()
    );
    let scenario = dir.join("scenario.yaml");
    std::fs::write(&scenario, text).unwrap();
    scenario
}

fn harnessvln(args: &[&std::ffi::OsStr]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_harnessvln"))
        .args(args)
        .current_dir(crate::common::scenario_run::root())
        .output()
        .expect("spawn harnessvln")
}

fn run(scenario: &Path, out_dir: &Path) -> Output {
    harnessvln(&[
        "run".as_ref(),
        scenario.as_os_str(),
        "--out".as_ref(),
        out_dir.as_os_str(),
        "--quiet".as_ref(),
    ])
}

fn feedback(line: &DecisionLine) -> &Feedback {
    line.feedback
        .as_ref()
        .unwrap_or_else(|| panic!("no feedback: {line}"))
}

fn status(line: &DecisionLine) -> &str {
    feedback(line).status.as_str()
}

fn measurement(line: &DecisionLine, key: &str) -> Value {
    feedback(line)
        .measurements
        .get(key)
        .cloned()
        .unwrap_or(Value::Null)
}

fn failure_detail(line: &DecisionLine) -> String {
    feedback(line)
        .failure
        .as_ref()
        .map(|f| f.detail.clone())
        .unwrap_or_default()
}

fn measured(line: &DecisionLine, key: &str) -> f64 {
    measurement(line, key)
        .as_f64()
        .unwrap_or_else(|| panic!("no number {key}: {line}"))
}

#[test]
fn python_and_rhai_tools_are_validated_dispatched_and_recorded_like_built_ins() {
    let dir = crate::common::scenario_run::temp_dir("user-tools");
    std::fs::write(dir.join("flaky.py"), FLAKY).unwrap();
    std::fs::write(dir.join("sloppy.py"), SLOPPY).unwrap();
    std::fs::write(dir.join("reentrant.rhai"), REENTRANT).unwrap();
    let scenario = write_scenario(
        &dir,
        &[
            example("python_tools/tools/free_space_ahead.py"),
            example("scripts/tools/bearing_to.rhai"),
            // Relative paths are resolved next to the scenario file.
            "flaky.py".into(),
            "sloppy.py".into(),
            "reentrant.rhai".into(),
        ],
    );
    let out_dir = dir.join("run");
    let out = run(&scenario, &out_dir);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let events = harnessvln::score::read_events(&out_dir.join("events.jsonl")).unwrap();
    assert!(events.len() >= 10, "{} decisions", events.len());

    // Facing the wall whose face is 1.00 m ahead: the median depth is 1 m, so the way is
    // clear for 0.8 m and not for 1.5 m.
    let first = &events[0];
    assert_eq!(first.tool.as_deref(), Some("free_space_ahead"), "{first}");
    assert!(first.validation.as_ref().unwrap().accepted, "{first}");
    assert_eq!(status(first), "ok", "{first}");
    let median = measured(first, "median_depth_m");
    assert!((median - 1.0).abs() < 0.03, "median {median}: {first}");
    assert_eq!(measurement(first, "clear"), true, "{first}");
    let ob = first.observation_ids[0].as_str();
    assert_eq!(measurement(first, "observation_id"), ob);
    let evidence = &feedback(first).evidence_ids;
    // The tool cited the frame it read; the harness added an event id for the result.
    assert_eq!(evidence[0], ob, "{first}");
    assert!(evidence[1].starts_with("ev-"), "{first}");
    let second = &events[1];
    assert_eq!(status(second), "ok", "{second}");
    assert_eq!(measurement(second, "clear"), false, "{second}");

    // A bad argument is refused by the JSON Schema the tool declared, before it runs.
    let bad = &events[2];
    let validation = bad.validation.as_ref().unwrap();
    assert_eq!(validation.reason, "invalid_arguments", "{bad}");
    assert_eq!(status(bad), "rejected", "{bad}");
    let detail = validation.detail.as_str();
    assert!(detail.contains("within_m"), "{detail}");

    // Rhai: the point 2 m straight to the left (+y while facing +x).
    let bearing = &events[3];
    assert_eq!(status(bearing), "ok", "{bearing}");
    assert!(
        (measured(bearing, "distance_m") - 2.0).abs() < 0.02,
        "{bearing}"
    );
    assert!(
        (measured(bearing, "bearing_deg") - 90.0).abs() < 1.0,
        "{bearing}"
    );
    assert_eq!(measurement(bearing, "side"), "left");

    // A raising tool: failed feedback with the real traceback, and a reflection record.
    let flaky = &events[4];
    assert_eq!(status(flaky), "failed", "{flaky}");
    assert_eq!(flaky.failure_type(), Some("python_exception"));
    let tb = measurement(flaky, "traceback");
    let tb = tb.as_str().unwrap();
    assert!(tb.contains("flaky.py"), "{tb}");
    assert!(
        tb.contains(r#"raise ValueError(f"sensor offline at step {reading}")"#),
        "{tb}"
    );
    // The loop's first look (four novel views, 9 turns) is all the steps so far.
    assert!(tb.contains("sensor offline at step 9"), "{tb}");
    assert!(
        flaky.events.iter().any(|e| e.kind == "tool_failed"),
        "{flaky}"
    );

    let sloppy = &events[5];
    assert_eq!(sloppy.failure_type(), Some("bad_tool_output"));
    let detail = failure_detail(sloppy);
    assert!(detail.contains("measurments"), "{detail}");

    // Offered by name in the planner's action list.
    let by_id = &events[6];
    assert_eq!(by_id.tool.as_deref(), Some("free_space_ahead"), "{by_id}");
    assert_eq!(status(by_id), "ok", "{by_id}");

    let reentrant = &events[7];
    assert_eq!(reentrant.failure_type(), Some("script_error"));
    let detail = failure_detail(reentrant);
    assert!(detail.contains("reentrant.rhai:3:"), "{detail}");
    assert!(detail.contains("invoke"), "{detail}");

    // The episode went on after the failures and ended on its step budget.
    let last = events.last().unwrap();
    assert_eq!(
        last.terminal_reason.as_deref(),
        Some("step_budget"),
        "{last}"
    );
    assert!(out_dir.join("metrics.json").is_file());
}

fn tools_of(scenario: &Path) -> Output {
    harnessvln(&["tools".as_ref(), scenario.as_os_str()])
}

#[test]
fn the_openai_export_lists_the_user_tools_after_the_built_ins() {
    let dir = crate::common::scenario_run::temp_dir("user-tools-export");
    let scenario = write_scenario(
        &dir,
        &[
            example("python_tools/tools/free_space_ahead.py"),
            example("scripts/tools/bearing_to.rhai"),
        ],
    );
    let out = tools_of(&scenario);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let tools: Value = serde_json::from_slice(&out.stdout).unwrap();
    let names: Vec<&str> = tools
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t["function"]["name"].as_str().unwrap())
        .collect();
    assert_eq!(names.len(), 12, "{names:?}");
    assert_eq!(names[10..], ["free_space_ahead", "bearing_to"]);
    let fsa = &tools[10];
    assert_eq!(fsa["type"], "function");
    assert_eq!(
        fsa["function"]["parameters"]["properties"]["within_m"]["type"],
        "number"
    );
    assert_eq!(tools[11]["function"]["parameters"]["required"][0], "target");
}

/// Each broken file is refused before the episode starts, with the file named.
#[test]
fn a_broken_or_clashing_tool_file_is_a_clear_error_naming_the_file() {
    let cases: [(&str, &str, &str); 8] = [
        (
            "syntax.py",
            "SPEC = {\ndef run(args, context):\n    return {}\n",
            "SyntaxError",
        ),
        (
            "nospec.py",
            "def run(args, context):\n    return {}\n",
            "no `SPEC`",
        ),
        (
            "norun.py",
            "SPEC = {'name': 'a', 'description': 'd', 'parameters': {'type': 'object'}}\n",
            "no `run(args, context)`",
        ),
        (
            "onearg.py",
            "SPEC = {'name': 'a', 'description': 'd', 'parameters': {'type': 'object'}}\ndef run(args):\n    return {}\n",
            "must take (args, context)",
        ),
        (
            "badschema.py",
            "SPEC = {'name': 'a', 'description': 'd', 'parameters': {'type': 'object', 'properties': {'x': {'type': 'nonsense'}}}}\ndef run(args, context):\n    return {}\n",
            "invalid argument schema",
        ),
        (
            "clash.py",
            "SPEC = {'name': 'observe', 'description': 'd', 'parameters': {'type': 'object'}}\ndef run(args, context):\n    return {}\n",
            "clashes with the built-in tool",
        ),
        (
            "norun.rhai",
            "fn spec() { #{ name: \"b\", description: \"d\", parameters: #{ type: \"object\" } } }\n",
            "no `fn run(h, args)`",
        ),
        (
            "broken.rhai",
            "fn spec() { #{ name: \"b\" \n",
            "broken.rhai:",
        ),
    ];
    let dir = crate::common::scenario_run::temp_dir("user-tools-broken");
    for (file, text, needle) in cases {
        let case_dir = dir.join(file.replace('.', "-"));
        std::fs::create_dir_all(&case_dir).unwrap();
        std::fs::write(case_dir.join(file), text).unwrap();
        let scenario = write_scenario(&case_dir, &[file.to_string()]);
        let out = tools_of(&scenario);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{file} loaded: {stderr}");
        let named = case_dir.join(file).display().to_string();
        assert!(stderr.contains(&named), "{file}: {stderr}");
        assert!(
            stderr.contains(needle),
            "{file}: want `{needle}` in {stderr}"
        );
    }
    // `run` refuses the same way, before it writes a run folder.
    let case_dir = dir.join("clash-py");
    let out_dir = case_dir.join("run");
    let out = run(&case_dir.join("scenario.yaml"), &out_dir);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{stderr}");
    assert!(stderr.contains("clash.py"), "{stderr}");
    assert!(!out_dir.exists(), "a run folder was written");

    // A file of unknown kind is a scenario error at its line.
    let case_dir = dir.join("txt");
    std::fs::create_dir_all(&case_dir).unwrap();
    let scenario = write_scenario(&case_dir, &["notes.txt".to_string()]);
    let out = tools_of(&scenario);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{stderr}");
    assert!(stderr.contains("scenario.yaml:"), "{stderr}");
    assert!(stderr.contains("tools[0]"), "{stderr}");
}

const FORKER: &str = r#"
import os
import time

SPEC = {"name": "forker", "description": "Leaves a sleeping child behind.",
        "parameters": {"type": "object", "properties": {}}}


def run(args, context):
    pid = os.fork()
    if pid == 0:
        time.sleep(120)
        os._exit(0)
    with open(os.environ["FORKER_PID_FILE"], "a") as f:
        f.write(f"{pid}\n")
    # A daemon's double fork: the middle process exits at once, orphaning the sleeper.
    r, w = os.pipe()
    middle = os.fork()
    if middle == 0:
        os.setsid()
        daemon = os.fork()
        if daemon == 0:
            time.sleep(60)
            os._exit(0)
        os.write(w, f"{daemon}\n".encode())
        os._exit(0)
    os.close(w)
    daemon = int(os.read(r, 64).decode())
    os.close(r)
    os.waitpid(middle, 0)
    with open(os.environ["FORKER_PID_FILE"], "a") as f:
        f.write(f"{daemon}\n")
    return {"measurements": {"child": pid, "daemon": daemon}}
"#;

const FORK_PLANNER: &str = r#"
fn plan(role, ctx) {
    if role == "init" { return #{ todos: [#{ text: "find a chair", kind: "object" }] }; }
    if role == "verify" { return #{ analysis: "none", decision: "CONTINUE", target_view: (), bbox_2d: [] }; }
    if ctx.state.decision < 2 { return #{ action: #{ tool: "forker", args: #{} } }; }
    #{ action: "observe" }
}
"#;

/// A user tool that calls `os.fork()` left its child running after the run: the processes
/// a call starts are killed when it returns, a double-forked daemon (orphaned at once)
/// included.
#[test]
fn a_child_a_python_tool_forks_is_gone_after_the_call() {
    let dir = std::env::temp_dir().join(format!("harnessvln-forker-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("forker.py"), FORKER).unwrap();
    std::fs::write(dir.join("planner.rhai"), FORK_PLANNER).unwrap();
    let scenario = dir.join("scenario.yaml");
    std::fs::write(
        &scenario,
        format!(
            "{}planner: {{script: {}}}\ntools:\n  - {}\n",
            SCENARIO.replace("max_steps: 36", "max_steps: 6"),
            dir.join("planner.rhai").display(),
            dir.join("forker.py").display()
        ),
    )
    .unwrap();
    let pids = dir.join("pids.txt");
    let out = Command::new(env!("CARGO_BIN_EXE_harnessvln"))
        .args(["run".as_ref(), scenario.as_os_str(), "--out".as_ref()])
        .arg(dir.join("run"))
        .arg("--quiet")
        .env("FORKER_PID_FILE", &pids)
        .current_dir(crate::common::scenario_run::root())
        .output()
        .expect("spawn harnessvln");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&pids).expect("the tool ran");
    let children: Vec<u32> = text.lines().map(|l| l.parse().unwrap()).collect();
    assert!(!children.is_empty());
    for pid in children {
        // Gone (or at most a zombie waiting for init to reap it).
        let alive = std::fs::read_to_string(format!("/proc/{pid}/stat"))
            .map(|s| !s[s.rfind(')').unwrap() + 2..].starts_with('Z'))
            .unwrap_or(false);
        assert!(!alive, "the tool's child {pid} still runs after the run");
    }
    std::fs::remove_dir_all(&dir).ok();
}
