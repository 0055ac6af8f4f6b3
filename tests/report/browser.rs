//! Issue 5 acceptance: the episode viewer in headless Chromium. Moving the slider
//! (input event) and the arrow keys changes the shown decision, step number and frame;
//! the planner reply with a script payload shows as text and nothing runs.

use crate::fixtures::cdp::Browser;
use crate::fixtures::run_fixture::{EVIL_REPLY, RunOptions, temp_dir, write_run};
use harnessvln::report::write_episode_viewer;
use serde_json::{Value, json};

fn text(b: &mut Browser, id: &str) -> String {
    b.eval(&format!("document.getElementById('{id}').textContent"))
        .expect("read element")
        .as_str()
        .unwrap_or_default()
        .to_string()
}

fn frame_src(b: &mut Browser) -> String {
    b.eval("document.getElementById('frame').src")
        .expect("frame src")
        .as_str()
        .unwrap_or_default()
        .to_string()
}

fn expected_frame(dir: &std::path::Path, ob: u32) -> String {
    use base64::Engine;
    let bytes = std::fs::read(dir.join(format!("frames/ob-{ob:06}.jpg"))).expect("frame file");
    format!(
        "data:image/jpeg;base64,{}",
        base64::engine::general_purpose::STANDARD.encode(bytes)
    )
}

#[test]
fn viewer_slider_and_keys_move_between_decisions_and_no_script_runs() {
    let dir = temp_dir("browser-viewer");
    write_run(
        &dir,
        &RunOptions {
            decisions: 5,
            truncated_tail: true,
            dashboards: true,
        },
    );
    let page = write_episode_viewer(&dir).expect("write viewer");
    let mut b = match Browser::launch(&dir.join("chromium-profile")) {
        Ok(b) => b,
        Err(e) => panic!("{e}"),
    };
    // Any alert the page's data managed to run is counted instead of blocking.
    b.call(
        "Page.addScriptToEvaluateOnNewDocument",
        json!({"source": "window.alert = function () { window.__alerted = (window.__alerted || 0) + 1; };"}),
    )
    .expect("install alert hook");
    let url = format!("file://{}", page.display());
    b.call("Page.navigate", json!({"url": url}))
        .expect("navigate");
    b.wait_for("window.__viewerReady === true")
        .expect("viewer ready");

    assert_eq!(text(&mut b, "decision-num"), "0");
    assert_eq!(text(&mut b, "step-num"), "0");
    assert_eq!(frame_src(&mut b), expected_frame(&dir, 1));
    let shot_before = b.screenshot_png().expect("screenshot");

    // The slider, as a user drags it: value then an input event.
    b.eval("(function(){var s=document.getElementById('slider'); s.value='2'; s.dispatchEvent(new Event('input', {bubbles: true})); return true;})()")
        .expect("move slider");
    assert_eq!(text(&mut b, "decision-num"), "2");
    assert_eq!(text(&mut b, "step-num"), "8");
    assert_eq!(frame_src(&mut b), expected_frame(&dir, 3));
    let shot_after = b.screenshot_png().expect("screenshot");
    assert_ne!(
        shot_before, shot_after,
        "screenshot did not change after moving the slider"
    );
    if let Some(path) = std::env::var_os("HARNESSVLN_SAVE_SCREENSHOT") {
        std::fs::write(path, &shot_after).expect("save screenshot");
    }
    let png = image::load_from_memory(&shot_after).expect("screenshot is an image");
    assert!(png.width() > 100 && png.height() > 100);

    // Arrow keys.
    b.key("ArrowRight", 39).expect("ArrowRight");
    assert_eq!(text(&mut b, "decision-num"), "3");
    assert_eq!(frame_src(&mut b), expected_frame(&dir, 4));
    b.key("ArrowLeft", 37).expect("ArrowLeft");
    b.key("ArrowLeft", 37).expect("ArrowLeft");
    assert_eq!(text(&mut b, "decision-num"), "1");
    assert_eq!(text(&mut b, "step-num"), "4");

    // Decision 1 carries the script payload: shown verbatim as text, never parsed.
    assert_eq!(text(&mut b, "planner-reply"), EVIL_REPLY);
    assert_eq!(
        b.eval("document.querySelectorAll('script').length")
            .expect("count"),
        json!(3)
    );
    assert_eq!(
        b.eval("document.querySelectorAll('img[onerror], #app script').length")
            .expect("count"),
        json!(0)
    );
    // The prompt's "<b>bold?</b>" stays text too.
    assert_eq!(
        b.eval("document.getElementById('app').innerHTML.includes('<b>bold?')")
            .expect("markup"),
        json!(false)
    );
    assert!(text(&mut b, "planner-prompt").contains("<b>bold?</b>"));
    let title = b.eval("document.title").expect("title");
    assert!(
        title
            .as_str()
            .is_some_and(|t| t.contains("</title><script>")),
        "title: {title}"
    );
    assert_eq!(
        b.eval("typeof window.__alerted").expect("alert flag"),
        json!("undefined")
    );
    assert!(
        !b.events
            .iter()
            .any(|(m, _)| m == "Page.javascriptDialogOpening"),
        "a dialog opened"
    );
    // The truncated tail of events.jsonl is reported in the page.
    assert!(text(&mut b, "notes").contains("truncated"));

    // A fragment opens the viewer at a decision.
    b.call("Page.navigate", json!({"url": "about:blank"}))
        .expect("navigate away");
    b.wait_for("location.href === 'about:blank'")
        .expect("blank page");
    b.call("Page.navigate", json!({"url": format!("{url}#step=4")}))
        .expect("navigate");
    b.wait_for("window.__viewerReady === true && document.getElementById('decision-num').textContent === '4'")
        .expect("fragment selects decision 4");
    assert_eq!(frame_src(&mut b), expected_frame(&dir, 5));
    assert!(
        b.eval("document.getElementById('dashboard').src.startsWith('data:image/jpeg')")
            .expect("dash")
            == Value::Bool(true)
    );

    // Control: the hook does see alerts, so the check above could fail.
    assert_eq!(
        b.eval("alert('probe'); window.__alerted").expect("probe"),
        json!(1)
    );
    drop(b);
    let _ = std::fs::remove_dir_all(&dir);
}
