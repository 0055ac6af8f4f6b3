//! No ground truth in any request. Two episodes in the real pybullet world (an ObjectNav
//! one that grounds, approaches and is verified, and an instruction one that explores)
//! run with the LLM planner against the loopback server; their oracles hold canary values:
//! the goal position, the success distance, the object list (positions, and a category
//! that only stands in a room without a door) and the geodesic start-goal distance the
//! oracle computes. None of them, in any encoding below, may appear in a request body the
//! server received, in the prompts the run folder records (events.jsonl) or in its
//! transcript. Positive controls: the same search finds the canaries in the scenario
//! copy, where they belong, and in each encoding planted in a text.
//!
//! Encodings: decimals with 3 to 6 places, the shortest form and as f32 (fewer places are
//! left out: the agent's own pose is printed with two and may come near any point), the
//! goal and each object as JSON, and base64 (standard and URL-safe, at every alignment)
//! of each of those texts.

use crate::common::episode::{
    RoleScript, assert_ok, events, llm_planner, metrics, planner, run, scenario_with,
};
use crate::common::fake_openai::{FakeOpenAi, temp_dir};
use base64::Engine as _;
use base64::engine::general_purpose::{STANDARD_NO_PAD, URL_SAFE_NO_PAD};
use serde_json::{Value, json};
use std::path::Path;

/// A ground-truth value and how the oracle names it.
struct Canary {
    what: String,
    texts: Vec<String>,
}

fn decimals(x: f64) -> Vec<String> {
    let mut out: Vec<String> = (3..=6).map(|p| format!("{x:.p$}")).collect();
    for short in [format!("{x}"), format!("{}", x as f32)] {
        if short.split('.').nth(1).is_some_and(|d| d.len() >= 3) {
            out.push(short);
        }
    }
    out.sort();
    out.dedup();
    out
}

/// Base64 of `text` wherever it starts in an encoded string: the characters that depend
/// on `text`'s bytes alone, for each of the three alignments, in both alphabets.
fn base64_forms(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for pad in 0..3usize {
        let mut bytes = vec![b'\0'; pad];
        bytes.extend_from_slice(text.as_bytes());
        let from = pad.div_ceil(3) * 4;
        let to = bytes.len() / 3 * 4;
        for engine in [&STANDARD_NO_PAD, &URL_SAFE_NO_PAD] {
            let enc = engine.encode(&bytes);
            if to > from {
                out.push(enc[from..to].to_string());
            }
        }
    }
    out
}

impl Canary {
    fn number(what: &str, x: f64) -> Self {
        Self::texts(what, decimals(x))
    }
    fn texts(what: &str, mut texts: Vec<String>) -> Self {
        let encoded: Vec<String> = texts.iter().flat_map(|t| base64_forms(t)).collect();
        texts.extend(encoded);
        Self {
            what: what.to_string(),
            texts,
        }
    }
    /// The first encoding of this canary found in `hay` (outside image payloads, whose
    /// random base64 would hold short forms by chance; a decimal point is not base64).
    fn found_in(&self, hay: &str) -> Option<String> {
        let hay = without_image_payloads(hay);
        self.texts
            .iter()
            .find(|t| hay.contains(t.as_str()))
            .cloned()
    }
}

fn without_image_payloads(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find(";base64,") {
        let (head, tail) = rest.split_at(at + ";base64,".len());
        out.push_str(head);
        out.push_str("<payload>");
        let end = tail
            .find(|c: char| {
                !(c.is_ascii_alphanumeric() || matches!(c, '+' | '/' | '=' | '-' | '_'))
            })
            .unwrap_or(tail.len());
        rest = &tail[end..];
    }
    out.push_str(rest);
    out
}

/// One episode's world with canaries: `(scenario, canaries without the geodesic)`.
fn world(kind: &str) -> (Value, Vec<Canary>) {
    let (goal, success_m, objects, task) = match kind {
        "objectnav" => (
            None,
            1.1347,
            json!([
                {"category": "chair", "shape": "box", "size": [0.5, 0.5, 0.9], "at": [3.5179, 2.4613], "color": [0.6, 0.3, 0.1]},
                {"category": "plant", "shape": "cylinder", "radius": 0.2, "height": 0.8, "at": [5.6183, 0.7427], "color": [0.1, 0.6, 0.2]},
                {"category": "quokka statue", "shape": "box", "size": [0.4, 0.4, 0.6], "at": [7.8361, 2.5219], "color": [0.5, 0.5, 0.5]}
            ]),
            json!({"kind": "objectnav", "target": "chair"}),
        ),
        _ => (
            Some([5.1473, 1.0629]),
            2.8173,
            json!([
                {"category": "plant", "shape": "cylinder", "radius": 0.22, "height": 0.9, "at": [5.8137, 1.2461], "color": [0.1, 0.6, 0.2]},
                {"category": "bench", "shape": "box", "size": [1.2, 0.4, 0.45], "at": [3.0518, 0.2736], "color": [0.5, 0.35, 0.2]},
                {"category": "quokka statue", "shape": "box", "size": [0.4, 0.4, 0.6], "at": [7.8361, 1.0219], "color": [0.5, 0.5, 0.5]}
            ]),
            json!({"kind": "instruction", "instruction": "Walk down the corridor and stop next to the plant.", "goal": [5.1473, 1.0629]}),
        ),
    };
    let width = if kind == "objectnav" { 5.0 } else { 2.0 };
    let scenario = json!({
        "name": format!("canary-{kind}"),
        "world": {
            // The second room has no door: what stands there cannot be seen.
            "rooms": [
                {"name": "room", "type": "living_room", "min": [0, 0], "max": [6.5, width]},
                {"name": "sealed", "type": "storage", "min": [7, 0], "max": [8.5, width]}
            ],
            "objects": objects,
        },
        "agent": {"start": {"at": [1.0, if kind == "objectnav" { 2.5 } else { 1.0 }], "yaw": 0}},
        "task": task,
        "limits": {"success_distance": success_m},
        "perception": {"profile": "clean"},
    });
    let mut canaries = vec![Canary::number("success distance", success_m)];
    if let Some([x, y]) = goal {
        canaries.push(Canary::number("goal x", x));
        canaries.push(Canary::number("goal y", y));
        canaries.push(Canary::texts(
            "goal",
            vec![json!([x, y]).to_string(), format!("[{x}, {y}]")],
        ));
    }
    for o in objects.as_array().into_iter().flatten() {
        let [x, y] = [0, 1].map(|i| o["at"][i].as_f64().expect("a coordinate"));
        let name = o["category"].as_str().expect("a category");
        canaries.push(Canary::number(&format!("{name} x"), x));
        canaries.push(Canary::number(&format!("{name} y"), y));
        canaries.push(Canary::texts(
            &format!("object {name}"),
            vec![o.to_string()],
        ));
    }
    canaries.push(Canary::texts("hidden category", vec!["quokka".to_string()]));
    (scenario, canaries)
}

/// Writes the scenario (our `planner:` and budget) and runs it; returns the run folder.
fn run_episode(kind: &str, script: RoleScript, dir: &Path) -> (std::path::PathBuf, Vec<String>) {
    let (scenario, _) = world(kind);
    let base = dir.join("base.yaml");
    std::fs::write(&base, serde_yaml::to_string(&scenario).expect("yaml")).expect("write");
    let server = FakeOpenAi::start_responder(move |req| script.respond(req));
    let path = scenario_with(
        base.to_str().expect("path"),
        dir,
        llm_planner(&server.base_url(), 5.0, 1),
        90,
    );
    let out = dir.join("run");
    assert_ok(&run(&path, &out, &[]));
    let bodies: Vec<String> = server
        .requests()
        .iter()
        .map(|r| {
            // The bytes as sent, and every string decoded (escapes undone).
            let mut text = String::from_utf8_lossy(&r.body).to_string();
            collect_strings(&r.json(), &mut text);
            text
        })
        .collect();
    (out, bodies)
}

fn collect_strings(v: &Value, out: &mut String) {
    match v {
        Value::String(s) => {
            out.push('\n');
            out.push_str(s);
        }
        Value::Array(items) => items.iter().for_each(|i| collect_strings(i, out)),
        Value::Object(map) => map.values().for_each(|i| collect_strings(i, out)),
        _ => {}
    }
}

#[test]
fn no_ground_truth_value_reaches_a_request_prompt_or_transcript() {
    for (kind, script) in [
        ("objectnav", RoleScript::objectnav()),
        ("instruction", RoleScript::explorer()),
    ] {
        let dir = temp_dir(&format!("llm-canary-{kind}"));
        let (_, mut canaries) = world(kind);
        let (out, bodies) = run_episode(kind, script, &dir);
        assert!(bodies.len() >= 3, "{kind}: only {} requests", bodies.len());
        let m = metrics(&out);
        let geodesic = m["shortest_path_length"]
            .as_f64()
            .unwrap_or_else(|| panic!("no geodesic start-goal distance in {m}"));
        assert!(geodesic > 1.0, "{kind}: {m}");
        canaries.push(Canary::number("geodesic start-goal distance", geodesic));

        let transcript =
            std::fs::read_to_string(out.join("transcripts.jsonl")).expect("transcript");
        let prompts: Vec<String> = events(&out)
            .iter()
            .filter_map(|e| planner(e)["prompt"].as_str().map(str::to_string))
            .collect();
        assert!(!prompts.is_empty(), "{kind}: no recorded prompt");
        let places = bodies
            .iter()
            .enumerate()
            .map(|(i, b)| (format!("request {i}"), b.clone()))
            .chain([("transcripts.jsonl".to_string(), transcript)])
            .chain(
                prompts
                    .into_iter()
                    .enumerate()
                    .map(|(i, p)| (format!("recorded prompt {i}"), p)),
            );
        for (place, text) in places {
            for c in &canaries {
                if let Some(form) = c.found_in(&text) {
                    let at = text.find(&form).unwrap_or(0);
                    let around = &text[at.saturating_sub(200)..(at + 200).min(text.len())];
                    panic!("{kind}: the {} ({form}) is in {place}: …{around}…", c.what);
                }
            }
        }
        // Control: the canaries are the oracle's, and the search finds them there.
        let copy = std::fs::read_to_string(out.join("scenario.yaml")).expect("scenario copy");
        for c in canaries.iter().filter(|c| c.what.ends_with(" x")) {
            assert!(
                c.found_in(&copy).is_some(),
                "{kind}: {} not in the copy",
                c.what
            );
        }
    }
}

/// The search sees every encoding it claims to, wherever it sits in a text.
#[test]
fn each_canary_encoding_is_found_where_it_is_planted() {
    let c = Canary::number("goal x", 5.1473);
    for planted in ["x 5.147 m", "at 5.147300", "5.1473", "[5.1473,1.0]"] {
        assert!(c.found_in(planted).is_some(), "{planted}");
    }
    for prefix in ["", "a", "ab", "abc"] {
        for text in [
            format!("{prefix}goal at 5.1473 m"),
            format!("{prefix}[5.147, 1]"),
        ] {
            for engine in [&STANDARD_NO_PAD, &URL_SAFE_NO_PAD] {
                let encoded = engine.encode(text.as_bytes());
                assert!(c.found_in(&encoded).is_some(), "{text} as {encoded}");
            }
        }
    }
    assert!(c.found_in("x 5.15 m, 5.14 m").is_none());
    // Not inside an image's payload, where short forms occur by chance.
    let image = format!(
        "data:image/jpeg;base64,{}",
        STANDARD_NO_PAD.encode("5.1473")
    );
    assert!(c.found_in(&image).is_none());
}
