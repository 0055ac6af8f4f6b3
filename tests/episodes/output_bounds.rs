//! Bounded output (record::limits): an `h.log` flood is cut per decision with a marker, a
//! huge tool result is `bad_tool_output` naming its size, and an over-long events.jsonl line
//! stays valid JSON that says it was truncated.

use std::path::Path;

use harnessvln::limits::{EVENT_LINE_BYTES, LOG_BYTES_PER_DECISION, TOOL_RESULT_BYTES};
use serde_json::Value;

use super::hostile::scenario;
use crate::common::episode::{PROJECT, assert_ok, events, failure_detail, run, scenario_with};
use crate::common::fake_openai::temp_dir;
use harnessvln::record::DecisionLine;

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let target = to.join(entry.file_name());
        if entry.path().is_dir() {
            copy_dir(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), &target).unwrap();
        }
    }
}

fn logs(line: &DecisionLine) -> Vec<&str> {
    line.events
        .iter()
        .filter(|e| e.kind == "script_log")
        .filter_map(|e| e.detail.as_deref())
        .collect()
}

#[test]
fn an_h_log_flood_is_cut_per_decision_with_a_marker() {
    let dir = temp_dir("log-flood");
    let scripts = dir.join("scripts");
    copy_dir(&Path::new(PROJECT).join("scripts"), &scripts);
    let loop_path = scripts.join("loop.rhai");
    let original = std::fs::read_to_string(&loop_path).unwrap();
    // 300 logs of 512 KiB a decision: 150 MB of events.jsonl per decision without a cap.
    let flood = original.replace(
        "    h.update(feedback);",
        "    let s = \"x\";\n    while s.len() < 524288 { s += s; }\n    for i in 0..300 { h.log(s); }\n    h.update(feedback);",
    );
    assert_ne!(flood, original, "loop.rhai changed shape; update this test");
    std::fs::write(&loop_path, flood).unwrap();
    let out = dir.join("run");
    let scenario = Path::new(PROJECT).join("scenarios/smoke/objectnav-in-view.yaml");
    let scripts_arg = scripts.display().to_string();
    assert_ok(&run(
        &scenario,
        &out,
        &["--max-steps", "24", "--scripts", &scripts_arg],
    ));
    let ev = events(&out);
    assert!(ev.len() >= 2, "{} decisions", ev.len());
    let size = std::fs::metadata(out.join("events.jsonl")).unwrap().len() as usize;
    assert!(
        size < ev.len() * (LOG_BYTES_PER_DECISION + 64 * 1024),
        "{size} bytes for {} decisions",
        ev.len()
    );
    for line in &ev {
        let kept = logs(line);
        let bytes: usize = kept.iter().map(|t| t.len()).sum();
        assert!(bytes <= LOG_BYTES_PER_DECISION, "{bytes}");
        // One log cut short, saying so; the other 299 of the decision dropped.
        assert_eq!(kept.len(), 1, "decision {}", line.decision);
        assert!(
            kept[0].ends_with("its later logs are dropped]"),
            "{}",
            &kept[0][kept[0].len() - 120..]
        );
    }
}

#[test]
fn a_huge_tool_result_is_bad_tool_output_naming_its_size() {
    let dir = temp_dir("huge-result");
    // Two looks of 9 steps each after the two calls, then a third: the budget ends it.
    let scenario = scenario(&dir, 600.0, &[("hostile", "huge"), ("huge", "-")], 27);
    let out = dir.join("run");
    assert_ok(&run(&scenario, &out, &[]));
    let ev = events(&out);
    // Python: {"measurements": {"blob": "x" * 10**8}} is 10**8 + 30 bytes of JSON.
    for (line, size) in ev.iter().zip([100_000_030usize, 524_288 + 30]) {
        assert_eq!(line.failure_type(), Some("bad_tool_output"), "{line}");
        let detail = failure_detail(line);
        let limit = format!("limit of {TOOL_RESULT_BYTES} bytes");
        assert!(detail.contains(&limit), "{detail}");
        // The Rhai size is counted without conversion, to within a few bytes.
        let named: usize = detail
            .split(" bytes of JSON")
            .next()
            .and_then(|t| t.rsplit(' ').next())
            .and_then(|n| n.parse().ok())
            .unwrap_or_else(|| panic!("no size in {detail}"));
        assert!(named.abs_diff(size) <= 8, "{named} vs {size}: {detail}");
    }
    assert_eq!(
        ev.last().unwrap().terminal_reason.as_deref(),
        Some("step_budget")
    );
}

/// A prompt of 512 KiB and a planner reply of 800 KiB (each within the scripts' string
/// limit) make a decision line over the limit: it is cut to the limit, keeps its small
/// fields and says what it emptied.
#[test]
fn an_over_long_event_line_stays_valid_json_and_says_it_was_truncated() {
    let dir = temp_dir("long-line");
    let scripts = dir.join("scripts");
    copy_dir(&Path::new(PROJECT).join("scripts"), &scripts);
    let prompt_path = scripts.join("prompts/plan.rhai");
    let original = std::fs::read_to_string(&prompt_path).unwrap();
    let padded = original.replace(
        "    let images = [];",
        "    let pad = \"p\";\n    while pad.len() < 524288 { pad += pad; }\n    text += pad;\n    let images = [];",
    );
    assert_ne!(
        padded, original,
        "prompts/plan.rhai changed shape; update this test"
    );
    std::fs::write(&prompt_path, padded).unwrap();
    let script = dir.join("planner.rhai");
    std::fs::write(
        &script,
        r#"
fn plan(role, ctx) {
    if role == "init" { return #{ todos: [#{ text: "find a chair", kind: "object" }] }; }
    if role == "verify" { return #{ analysis: "none", decision: "CONTINUE", target_view: (), bbox_2d: [] }; }
    let s = "y";
    while s.len() < 524288 { s += s; }
    #{ action: "observe", thoughts: s, more_thoughts: s.sub_string(0, 300000) }
}
"#,
    )
    .unwrap();
    let planner = serde_json::json!({"kind": "heuristic", "script": script.display().to_string()});
    let scenario = scenario_with("scenarios/smoke/objectnav-in-view.yaml", &dir, planner, 24);
    let out = dir.join("run");
    let scripts_arg = scripts.display().to_string();
    assert_ok(&run(&scenario, &out, &["--scripts", &scripts_arg]));
    let text = std::fs::read_to_string(out.join("events.jsonl")).unwrap();
    let mut truncated = 0;
    for (i, raw) in text.lines().enumerate() {
        assert!(
            raw.len() <= EVENT_LINE_BYTES,
            "line {}: {} bytes",
            i + 1,
            raw.len()
        );
        let line: Value = serde_json::from_str(raw).unwrap();
        assert_eq!(line["decision"], i as u64 + 1);
        assert_eq!(
            line["script_error"],
            Value::Null,
            "{}",
            &raw[..raw.len().min(2000)]
        );
        if let Some(t) = line.get("truncated") {
            truncated += 1;
            assert!(
                t["line_bytes"].as_u64().unwrap() > EVENT_LINE_BYTES as u64,
                "{t}"
            );
            assert_eq!(t["limit_bytes"], EVENT_LINE_BYTES, "{t}");
            assert_eq!(t["emptied_fields"][0], "planner", "{t}");
            assert_eq!(line["tool"], "observe");
            assert_eq!(line["planner"], Value::Null);
        }
    }
    assert!(truncated > 0, "no line was over the limit");
}
