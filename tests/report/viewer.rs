//! The episode viewer HTML: self-contained, every recorded text escaped, a crash-
//! truncated event log tolerated.

use crate::fixtures::run_fixture::{EVIL_REPLY, EVIL_SCENARIO, RunOptions, temp_dir, write_run};
use harnessvln::report::write_episode_viewer;
use serde_json::Value;

fn script_json(html: &str, id: &str) -> Value {
    let open = format!("<script type=\"application/json\" id=\"{id}\">");
    let start = html.find(&open).expect("data block") + open.len();
    let end = start + html[start..].find("</script>").expect("end of data block");
    serde_json::from_str(&html[start..end]).expect("data block is JSON")
}

#[test]
fn planner_and_scenario_text_cannot_break_out_of_the_page() {
    let dir = temp_dir("viewer-escape");
    write_run(
        &dir,
        &RunOptions {
            decisions: 3,
            truncated_tail: false,
            dashboards: false,
        },
    );
    let out = write_episode_viewer(&dir).expect("viewer");
    assert_eq!(out, dir.join("viewer.html"));
    let html = std::fs::read_to_string(&out).expect("read viewer");
    let lower = html.to_ascii_lowercase();
    assert!(
        !lower.contains("<script>alert"),
        "unescaped script payload in the page"
    );
    assert!(
        !lower.contains("onerror=\"alert"),
        "unescaped img payload in the page"
    );
    assert!(!lower.contains("</title><script"), "title not escaped");
    // Exactly the page's own script blocks: two JSON data blocks and the viewer code.
    assert_eq!(
        lower.matches("<script").count(),
        3,
        "unexpected script elements"
    );
    assert_eq!(lower.matches("</script>").count(), 3);
    // The text survives as data, byte for byte.
    let data = script_json(&html, "viewer-data");
    assert_eq!(
        data["steps"][1]["event"]["planner"]["reply"],
        Value::String(EVIL_REPLY.into())
    );
    assert_eq!(
        data["run"]["scenario_path"],
        Value::String(EVIL_SCENARIO.into())
    );
    // No external resources: nothing fetched over the network or from disk.
    for needle in ["src=\"http", "href=\"http", "src=\"file", "@import", "url("] {
        assert!(!lower.contains(needle), "external reference {needle}");
    }
    let images = script_json(&html, "viewer-images");
    let frame = images["frames/ob-000001.jpg"]
        .as_str()
        .expect("frame embedded");
    assert!(
        frame.starts_with("data:image/jpeg;base64,/9j/"),
        "{}",
        &frame[..40]
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn truncated_last_line_is_skipped_with_a_note() {
    let dir = temp_dir("viewer-truncated");
    write_run(
        &dir,
        &RunOptions {
            decisions: 4,
            truncated_tail: true,
            dashboards: true,
        },
    );
    let html = std::fs::read_to_string(write_episode_viewer(&dir).expect("viewer")).expect("read");
    let data = script_json(&html, "viewer-data");
    assert_eq!(data["steps"].as_array().map(Vec::len), Some(4));
    let notes = data["notes"].as_array().expect("notes");
    assert!(
        notes.iter().any(|n| n
            .as_str()
            .is_some_and(|s| s.contains("line 5") && s.contains("truncated"))),
        "{notes:?}"
    );
    // Dashboards are found by decision number and embedded.
    assert_eq!(
        data["steps"][2]["dashboard_key"],
        Value::String("dashboard/step-0002.png".into())
    );
    let images = script_json(&html, "viewer-images");
    assert!(
        images["dashboard/step-0002.png"]
            .as_str()
            .is_some_and(|s| s.starts_with("data:image/jpeg;base64,"))
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn frames_outside_the_run_folder_are_not_embedded() {
    let dir = temp_dir("viewer-traversal");
    write_run(
        &dir,
        &RunOptions {
            decisions: 2,
            truncated_tail: false,
            dashboards: false,
        },
    );
    // A frame outside the run folder, named like the observation so it would be picked.
    let outside = dir
        .parent()
        .expect("parent")
        .join(format!("secret-{}", std::process::id()));
    std::fs::create_dir_all(&outside).expect("outside dir");
    let secret = outside.join("ob-000001.jpg");
    crate::fixtures::run_fixture::write_frame(&secret, 9);
    std::fs::remove_file(dir.join("frames/ob-000001.jpg")).expect("drop own frame");
    let log = std::fs::read_to_string(dir.join("events.jsonl")).expect("log");
    let outside_name = outside.file_name().and_then(|n| n.to_str()).expect("name");
    let log = log
        .replacen(
            "\"frame\":\"frames/ob-000001.jpg\"",
            &format!("\"frame\":\"../{outside_name}/ob-000001.jpg\""),
            1,
        )
        // An observation id that walks out of frames/ is not followed either.
        .replacen(
            "\"observation_ids\":[\"ob-000002\"]",
            "\"observation_ids\":[\"../../secret\"]",
            1,
        );
    std::fs::write(dir.join("events.jsonl"), log).expect("rewrite log");
    let walked = dir.parent().expect("parent").join("secret.jpg");
    crate::fixtures::run_fixture::write_frame(&walked, 9);
    let html = std::fs::read_to_string(write_episode_viewer(&dir).expect("viewer")).expect("read");
    let data = script_json(&html, "viewer-data");
    assert_eq!(data["steps"][0]["frame_key"], Value::Null);
    assert_eq!(data["steps"][1]["frame_key"], Value::Null);
    assert!(data["notes"].to_string().contains("outside the run folder"));
    let images = script_json(&html, "viewer-images");
    assert_eq!(images.as_object().map(|o| o.len()), Some(0), "{images}");
    let _ = std::fs::remove_dir_all(&outside);
    let _ = std::fs::remove_file(&walked);
    let _ = std::fs::remove_file(&secret);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn missing_event_log_is_an_error_naming_the_file() {
    let dir = temp_dir("viewer-missing");
    let err = write_episode_viewer(&dir).expect_err("no events.jsonl");
    assert!(err.to_string().contains("events.jsonl"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
