//! Running the real `harnessvln` binary on a scenario written to a temp dir, with a fake
//! OpenAI server that answers by planner role (read from the request's system prompt).
#![allow(dead_code)]

use super::fake_openai::{Captured, Scripted};
use harnessvln::record::DecisionLine;
use serde_json::{Value, json};
use std::collections::{HashMap, VecDeque};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::Mutex;

/// Maps a plan prompt to the scripted reply.
type PlanPolicy = Box<dyn Fn(&str) -> String + Send + Sync>;

pub const PROJECT: &str = env!("CARGO_MANIFEST_DIR");

/// Planner role of a request, from the system prompt the prompt flow wrote.
pub fn role_of(req: &Captured) -> &'static str {
    let v = req.json();
    let system = message_text(&v["messages"][0]);
    if system.contains("task initialiser") {
        "init"
    } else if system.contains("verify stop requests") {
        "verify"
    } else if system.contains("planner of an embodied") {
        "plan"
    } else if system.contains("ground") {
        "ground"
    } else {
        "recover"
    }
}

/// All text of a wire message (string content or text parts).
pub fn message_text(msg: &Value) -> String {
    match &msg["content"] {
        Value::String(s) => s.clone(),
        Value::Array(parts) => parts
            .iter()
            .filter_map(|p| p["text"].as_str())
            .collect::<Vec<_>>()
            .join("\n"),
        _ => String::new(),
    }
}

/// Steps left from the plan prompt's "Step N of M." line.
fn budget_left(text: &str) -> Option<u32> {
    let line = text.lines().find(|l| l.starts_with("Step "))?;
    let mut it = line.trim_end_matches('.').split_whitespace();
    let (_, n, _, m) = (
        it.next()?,
        it.next()?.parse::<u32>().ok()?,
        it.next()?,
        it.next()?.parse::<u32>().ok()?,
    );
    Some(m.saturating_sub(n))
}

pub fn plan_reply(action: &str, stop: bool) -> String {
    json!({"todo_updates": [], "action": action, "stop": stop}).to_string()
}

pub fn verify_stop() -> String {
    json!({"analysis": "a chair is clearly visible ahead", "decision": "STOP", "target_view": "forward", "bbox_2d": []}).to_string()
}

pub fn init_reply() -> String {
    json!({"todos": [{"text": "find a chair", "kind": "object"}]}).to_string()
}

/// Replies per role: injected steps first (faults), then a scripted sequence of good
/// replies, then the role's default forever.
pub struct RoleScript {
    injected: Mutex<HashMap<&'static str, VecDeque<Scripted>>>,
    sequence: Mutex<HashMap<&'static str, VecDeque<String>>>,
    defaults: HashMap<&'static str, String>,
    /// For plan requests after the sequence: reply from the user prompt text.
    plan_policy: Option<PlanPolicy>,
}

impl RoleScript {
    /// The ObjectNav path the heuristic takes on objectnav-in-view: ground, approach,
    /// ground again, stop (verified with an empty box so the harness uses its own).
    pub fn objectnav() -> Self {
        let plan: VecDeque<String> = [
            plan_reply("ground_target", false),
            plan_reply("approach target", false),
            plan_reply("ground_target", false),
        ]
        .into_iter()
        .collect();
        Self::new(
            vec![("plan", plan)],
            vec![
                ("init", init_reply()),
                ("plan", plan_reply("request_stop", true)),
                ("verify", verify_stop()),
            ],
        )
    }

    /// A planner that never finds anything: explores the first offered frontier, or
    /// observes when none is offered (so no proposal is rejected as not offered).
    pub fn explorer() -> Self {
        let mut s = Self::new(
            vec![],
            vec![
                ("init", init_reply()),
                ("plan", plan_reply("observe", false)),
                ("verify", verify_stop()),
            ],
        );
        let turn = std::sync::atomic::AtomicUsize::new(0);
        s.plan_policy = Some(Box::new(move |text: &str| {
            if text.contains("\"explore frontier-0\"") {
                plan_reply("explore frontier-0", false)
            } else if budget_left(text).is_some_and(|left| left < 12) {
                // An observation needs 12 steps; walk with what is left, trying each
                // direction in turn so a blocked one does not repeat.
                let dirs = ["forward", "left", "behind", "right"];
                let k = turn.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                plan_reply(&format!("navigate to {}", dirs[k % dirs.len()]), false)
            } else {
                plan_reply("observe", false)
            }
        }));
        s
    }

    pub fn new(
        sequences: Vec<(&'static str, VecDeque<String>)>,
        defaults: Vec<(&'static str, String)>,
    ) -> Self {
        Self {
            injected: Mutex::new(HashMap::new()),
            sequence: Mutex::new(sequences.into_iter().collect()),
            defaults: defaults.into_iter().collect(),
            plan_policy: None,
        }
    }

    /// Answer the next `role` requests with these steps before the good replies.
    pub fn inject(self, role: &'static str, steps: Vec<Scripted>) -> Self {
        if let Ok(mut m) = self.injected.lock() {
            m.entry(role).or_default().extend(steps);
        }
        self
    }

    pub fn respond(&self, req: &Captured) -> Scripted {
        let role = role_of(req);
        if let Some(step) = self
            .injected
            .lock()
            .ok()
            .and_then(|mut m| m.get_mut(role).and_then(VecDeque::pop_front))
        {
            return step;
        }
        if let Some(text) = self
            .sequence
            .lock()
            .ok()
            .and_then(|mut m| m.get_mut(role).and_then(VecDeque::pop_front))
        {
            return Scripted::ok(&text);
        }
        if let (Some(policy), "plan") = (&self.plan_policy, role) {
            let v = req.json();
            let text = v["messages"]
                .as_array()
                .and_then(|m| m.get(1))
                .map(message_text)
                .unwrap_or_default();
            return Scripted::ok(&policy(&text));
        }
        match self.defaults.get(role) {
            Some(text) => Scripted::ok(text),
            None => Scripted::status(
                500,
                &format!("fake server: no reply scripted for role {role}"),
            ),
        }
    }
}

/// Writes `base` (a scenario under scenarios/) into `dir/scenario.yaml` with `planner:` and
/// `limits:` replaced; returns the path.
pub fn scenario_with(base: &str, dir: &Path, planner: Value, max_steps: u32) -> PathBuf {
    let text = std::fs::read_to_string(Path::new(PROJECT).join(base)).expect("read base scenario");
    let mut doc: serde_yaml::Value = serde_yaml::from_str(&text).expect("parse base scenario");
    let map = doc.as_mapping_mut().expect("scenario is a mapping");
    map.insert(
        "planner".into(),
        serde_yaml::to_value(&planner).expect("planner yaml"),
    );
    map.insert(
        "limits".into(),
        serde_yaml::to_value(json!({"max_steps": max_steps})).expect("limits yaml"),
    );
    map.remove("expect");
    let path = dir.join("scenario.yaml");
    std::fs::write(&path, serde_yaml::to_string(&doc).expect("yaml")).expect("write scenario");
    path
}

/// The `planner:` section for the fake server: tiny timeouts so failures stay fast.
pub fn llm_planner(base_url: &str, timeout_s: f64, max_retries: u32) -> Value {
    json!({"kind": "llm", "base_url": base_url, "model": "fake-model", "api_key_env": "HVLN_TEST_KEY",
           "timeout_s": timeout_s, "max_retries": max_retries})
}

pub fn harnessvln() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_harnessvln"));
    c.current_dir(PROJECT)
        .env("HVLN_TEST_KEY", "test-key-not-secret");
    c
}

/// `harnessvln run SCENARIO --out OUT --quiet EXTRA...`
pub fn run(scenario: &Path, out: &Path, extra: &[&str]) -> Output {
    let mut c = harnessvln();
    c.arg("run")
        .arg(scenario)
        .arg("--out")
        .arg(out)
        .arg("--quiet")
        .args(extra);
    c.output().expect("spawn harnessvln")
}

pub fn assert_ok(out: &Output) {
    assert!(
        out.status.success(),
        "harnessvln failed ({:?})\nstdout:\n{}\nstderr:\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// `run` of an episode that ended in error (a script error): exit status 1, and stderr
/// says so, naming the error the run folder's metrics.json records and where. Returns the
/// recorded error.
pub fn assert_episode_error(out: &Output, run_dir: &Path) -> String {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(1),
        "an episode that ended in error exits 1\nstdout:\n{}\nstderr:\n{stderr}",
        String::from_utf8_lossy(&out.stdout)
    );
    let m = metrics(run_dir);
    assert_eq!(m["failure_category"], "error", "{m}");
    let error = m["error"]
        .as_str()
        .unwrap_or_else(|| panic!("metrics.json records no error: {m}"))
        .to_string();
    assert!(
        stderr.contains(&format!("harnessvln: error: {error}")) && stderr.contains("metrics.json"),
        "stderr must name the error ({error}):\n{stderr}"
    );
    error
}

/// A decision's planner record (`null` when it made no planner call).
pub fn planner(e: &DecisionLine) -> &Value {
    static NONE: Value = Value::Null;
    e.planner.as_ref().unwrap_or(&NONE)
}

/// The failure detail of a decision's feedback (empty without one).
pub fn failure_detail(e: &DecisionLine) -> String {
    e.feedback
        .as_ref()
        .and_then(|f| f.failure.as_ref())
        .map(|f| f.detail.clone())
        .unwrap_or_default()
}

/// The run's events.jsonl as typed decision lines (a line that does not parse fails the test).
pub fn events(run: &Path) -> Vec<DecisionLine> {
    let path = run.join("events.jsonl");
    read_jsonl(&path)
        .into_iter()
        .map(|v| {
            serde_json::from_value(v.clone())
                .unwrap_or_else(|e| panic!("not a decision line in {}: {e}: {v}", path.display()))
        })
        .collect()
}

pub fn transcripts(run: &Path) -> Vec<Value> {
    read_jsonl(&run.join("transcripts.jsonl"))
}

pub fn read_jsonl(path: &Path) -> Vec<Value> {
    std::fs::read_to_string(path)
        .unwrap_or_default()
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            serde_json::from_str(l)
                .unwrap_or_else(|e| panic!("bad JSON line in {}: {e}: {l}", path.display()))
        })
        .collect()
}

pub fn metrics(run: &Path) -> Value {
    let text = std::fs::read_to_string(run.join("metrics.json"))
        .unwrap_or_else(|e| panic!("metrics.json in {}: {e}", run.display()));
    serde_json::from_str(&text).expect("metrics.json is JSON")
}

/// `(tool, args)` of every decision, in order.
pub fn actions(events: &[DecisionLine]) -> Vec<(Value, Value)> {
    events
        .iter()
        .map(|e| (json!(e.tool), e.args.clone().unwrap_or(Value::Null)))
        .collect()
}

/// The call outcomes recorded in each decision's planner field, flattened.
pub fn planner_outcomes(events: &[DecisionLine]) -> Vec<String> {
    events
        .iter()
        .filter_map(|e| e.planner.as_ref()?["outcomes"].as_array())
        .flatten()
        .filter_map(|o| o.as_str().map(str::to_string))
        .collect()
}
