//! Misbehaving user tools and the one-room episode that calls them, shared by the
//! supervision and output-bound tests: a scripted planner makes the listed tool calls, one per
//! decision, then observes until the step budget ends the episode.

use std::path::{Path, PathBuf};

/// One Python tool with a misbehaviour per `how`; `timeout_s` is filled in per test.
const HOSTILE_PY: &str = r#"
import ctypes
import os
import time

SPEC = {"name": "hostile", "description": "Misbehaves as asked.",
        "parameters": {"type": "object", "properties": {"how": {"type": "string"}}},
        "timeout_s": TIMEOUT_S}


def run(args, context):
    how = args["how"]
    if how == "spin":
        while True:
            pass
    if how == "sleep":
        time.sleep(100000)
    if how == "swallow":
        # A tool that catches every Exception still cannot outlive its limit.
        while True:
            try:
                time.sleep(100000)
            except Exception:
                pass
    if how == "exit":
        os._exit(3)
    if how == "segfault":
        ctypes.string_at(0)
    if how == "huge":
        return {"measurements": {"blob": "x" * 100_000_000}}
    return {"measurements": {"how": how}}
"#;

/// A Rhai tool that never returns by itself: only its time limit (far below what its
/// operation limit would take) stops it.
pub const SPIN_RHAI: &str = "fn spec() { #{ name: \"spin\", description: \"Loops.\", parameters: #{ type: \"object\" }, timeout_s: 0.001 } }
fn run(h, args) {
    let i = 0;
    loop { i += 1; }
}
";

/// A Rhai tool whose result (one 512 KiB string) is within the scripts' own limits but over
/// the tool-result limit.
pub const HUGE_RHAI: &str = "fn spec() { #{ name: \"huge\", description: \"Returns a lot.\", parameters: #{ type: \"object\" } } }
fn run(h, args) {
    let s = \"x\";
    while s.len() < 524288 { s += s; }
    #{ measurements: #{ blob: s } }
}
";

const SCENARIO: &str = r#"
name: hostile-tools
world:
  rooms:
    - {name: room, type: living_room, min: [0, 0], max: [5, 4]}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [1.0, 2.0], color: [0.6, 0.3, 0.1]}
agent:
  start: {at: [3.95, 2.0], yaw: 0}
task: {kind: objectnav, target: chair}
"#;

/// A tool call the planner makes: (tool, how).
pub type Call = (&'static str, &'static str);

fn planner(calls: &[Call]) -> String {
    let script: String = calls
        .iter()
        .map(|(tool, how)| {
            format!(
                "        #{{ action: #{{ tool: \"{tool}\", args: #{{ how: \"{how}\" }} }} }},\n"
            )
        })
        .collect();
    format!(
        r#"
fn plan(role, ctx) {{
    if role == "init" {{ return #{{ todos: [#{{ text: "find a chair", kind: "object" }}] }}; }}
    if role == "verify" {{ return #{{ analysis: "none", decision: "CONTINUE", target_view: (), bbox_2d: [] }}; }}
    let script = [
{script}    ];
    let d = ctx.state.decision;
    if d < script.len() {{ return script[d]; }}
    #{{ action: "observe" }}
}}
"#
    )
}

/// Write `hostile.py` (with `timeout_s`), the Rhai tools, the planner making `calls` and the
/// scenario (`max_steps`) into `dir`; returns the scenario path.
pub fn scenario(dir: &Path, timeout_s: f64, calls: &[Call], max_steps: u32) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(
        dir.join("hostile.py"),
        HOSTILE_PY.replace("TIMEOUT_S", &timeout_s.to_string()),
    )
    .unwrap();
    std::fs::write(dir.join("spin.rhai"), SPIN_RHAI).unwrap();
    std::fs::write(dir.join("huge.rhai"), HUGE_RHAI).unwrap();
    std::fs::write(dir.join("planner.rhai"), planner(calls)).unwrap();
    let text = format!(
        "{SCENARIO}limits: {{max_steps: {max_steps}}}\nplanner: {{script: planner.rhai}}\ntools: [hostile.py, spin.rhai, huge.rhai]\n"
    );
    let path = dir.join("scenario.yaml");
    std::fs::write(&path, text).unwrap();
    path
}
