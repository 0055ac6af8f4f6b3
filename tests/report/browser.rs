//! The pages in headless Chromium. Issue 5: moving the viewer's slider (input event) and the
//! arrow keys changes the shown decision, step number and frame; the planner reply with a
//! script payload shows as text and nothing runs. Issue 14: the viewer's views and boxes,
//! the evaluation and ablation reports rendered, sorted and linked.

use crate::eval_report::fixture_eval;
use crate::fixtures::ablation_fixture::write_ablation;
use crate::fixtures::cdp::Browser;
use crate::fixtures::run_fixture::{
    EVIL_REPLY, RunOptions, temp_dir, write_multiview_run, write_run,
};
use harnessvln::report::{write_episode_viewer, write_report};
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
    // The agent's recorded map, as a run writes it: the trajectory is drawn on it.
    image::RgbaImage::from_pixel(60, 40, image::Rgba([252, 252, 250, 255]))
        .save(dir.join("map.png"))
        .expect("map.png");
    std::fs::write(
        dir.join("map.json"),
        r#"{"image": "map.png", "min_xy_m": [-1.0, -1.0], "cell_m": 0.1, "width": 60, "height": 40}"#,
    )
    .expect("map.json");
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
    // Titled with the episode id (not the run id, which here carries markup and in an
    // eval is a worker's temporary folder name).
    let title = b.eval("document.title").expect("title");
    assert_eq!(title, json!("HarnessVLN episode smoke-1"));
    assert_eq!(
        b.eval("document.querySelector('header h1').textContent")
            .expect("heading"),
        json!("Episode smoke-1")
    );
    // The poses sit on the recorded map: an image under them, 6 m x 4 m from (-1, -1).
    assert_eq!(
        b.eval("(function(){var i=document.querySelector('svg.traj image.map'); return i && [i.getAttribute('x'), i.getAttribute('y'), i.getAttribute('width'), i.getAttribute('height'), i.getAttribute('href').slice(0, 22)].join(' ');})()")
            .expect("map image"),
        json!("-1 -3 6 4 data:image/png;base64,")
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

fn distinct_colours(png: &[u8]) -> usize {
    let img = image::load_from_memory(png)
        .expect("screenshot is an image")
        .to_rgb8();
    img.pixels()
        .map(|p| p.0)
        .collect::<std::collections::HashSet<_>>()
        .len()
}

fn open(dir: &std::path::Path, page: &std::path::Path, ready: &str) -> Browser {
    let mut b = Browser::launch(&dir.join("chromium-profile")).unwrap_or_else(|e| panic!("{e}"));
    b.call(
        "Page.navigate",
        json!({"url": format!("file://{}", page.display())}),
    )
    .expect("navigate");
    b.wait_for(ready).expect("page ready");
    b
}

/// Issue 14: a decision that took four views opens on the one its grounding box was found
/// on, draws the box on that frame (and only there), and lets you flip through the views.
#[test]
fn viewer_opens_on_the_grounding_frame_and_flips_through_the_views() {
    let dir = temp_dir("browser-views");
    write_multiview_run(&dir);
    let page = write_episode_viewer(&dir).expect("viewer");
    let mut b = open(&dir, &page, "window.__viewerReady === true");
    let boxes = |b: &mut Browser| {
        b.eval("document.querySelectorAll('#boxes .box').length")
            .expect("boxes")
            .as_u64()
            .unwrap_or(99)
    };
    // Where the box sits on the shown frame, as fractions of the image.
    let placement = |b: &mut Browser| -> Vec<f64> {
        let v = b
            .eval("(function(){var i=document.getElementById('frame').getBoundingClientRect(), \
                   r=document.querySelector('#boxes .box').getBoundingClientRect(); \
                   return [(r.left-i.left)/i.width, (r.top-i.top)/i.height, r.width/i.width, r.height/i.height];})()")
            .expect("placement");
        v.as_array()
            .expect("list")
            .iter()
            .map(|x| (x.as_f64().unwrap_or(f64::NAN) * 1000.0).round() / 1000.0)
            .collect()
    };
    assert_eq!(text(&mut b, "decision-num"), "0");
    assert_eq!(
        frame_src(&mut b),
        expected_frame(&dir, 3),
        "not the grounding frame"
    );
    assert!(text(&mut b, "view-label").starts_with("view 3 of 4"));
    assert_eq!(boxes(&mut b), 1);
    assert_eq!(placement(&mut b), vec![0.25, 0.25, 0.375, 0.5]);
    assert!(text(&mut b, "frame-caption").contains("chair 0.80"));
    assert_eq!(
        b.eval("document.querySelectorAll('img.thumb').length")
            .expect("thumbs"),
        json!(4)
    );
    let with_box = b.screenshot_png().expect("screenshot");
    assert!(distinct_colours(&with_box) > 50, "blank screenshot");

    // Flip to the previous view: another frame, and the box does not follow it there.
    b.eval("document.getElementById('prev-view').click()")
        .expect("prev view");
    assert_eq!(frame_src(&mut b), expected_frame(&dir, 2));
    assert_eq!(boxes(&mut b), 0);
    assert!(
        b.screenshot_png().expect("screenshot") != with_box,
        "screenshot did not change with the view"
    );
    b.key("ArrowDown", 40).expect("ArrowDown");
    assert_eq!(frame_src(&mut b), expected_frame(&dir, 3));
    assert_eq!(boxes(&mut b), 1);

    // A move takes no new views: the same four are shown, the box marked as older.
    b.key("ArrowRight", 39).expect("ArrowRight");
    assert_eq!(text(&mut b, "decision-num"), "1");
    assert_eq!(frame_src(&mut b), expected_frame(&dir, 3));
    assert!(text(&mut b, "boxes").contains("(decision 0)"));

    // The stop request's box sits on the view it cites.
    b.key("ArrowRight", 39).expect("ArrowRight");
    assert_eq!(frame_src(&mut b), expected_frame(&dir, 6));
    assert!(text(&mut b, "view-label").starts_with("view 2 of 4"));
    assert_eq!(
        b.eval("document.querySelector('#boxes .box').className")
            .expect("class"),
        json!("box stop now")
    );
    assert_eq!(placement(&mut b), vec![0.25, 0.25, 0.25, 0.5]);
    drop(b);
    let _ = std::fs::remove_dir_all(&dir);
}

fn column(b: &mut Browser, col: usize) -> Vec<String> {
    let v = b
        .eval(&format!(
            "Array.prototype.map.call(document.querySelectorAll('#episodes tbody tr'), function (r) {{ return r.cells[{col}].textContent; }})"
        ))
        .expect("column");
    v.as_array()
        .expect("list")
        .iter()
        .map(|x| x.as_str().unwrap_or_default().to_string())
        .collect()
}

/// The evaluation report in Chromium: its hash-pinned script runs (the CSP lets nothing
/// else), the charts render, the episode list sorts by failure category, and every viewer
/// link points at a file.
#[test]
fn eval_report_renders_sorts_by_failure_and_links_every_viewer() {
    let eval = fixture_eval("browser-eval");
    let page = write_report(&eval).expect("report");
    let mut b = open(&eval, &page, "window.__reportReady === true");
    for id in [
        "provenance",
        "families",
        "taxonomy-chart",
        "budget-table",
        "episodes",
    ] {
        assert_eq!(
            b.eval(&format!("!!document.getElementById('{id}')"))
                .expect("element"),
            json!(true),
            "{id} missing"
        );
    }
    // Taxonomy, two families and all in the budget section.
    let charts = b
        .eval("document.querySelectorAll('svg.chart').length")
        .expect("charts");
    assert!(charts.as_u64().unwrap_or(0) >= 5, "{charts}");
    let shot = b.screenshot_png().expect("screenshot");
    assert!(distinct_colours(&shot) > 50, "blank screenshot");

    let ids = column(&mut b, 0);
    assert_eq!(ids, ["ep-evil", "ins-1", "obj-1", "obj-2"]);
    b.eval("document.querySelectorAll('#episodes thead th')[3].click()")
        .expect("sort by failure");
    let failures = column(&mut b, 3);
    assert_eq!(failures[2..], ["success", "success"], "{failures:?}");
    assert_eq!(failures[1], "never stopped");
    // Ties keep the episode order.
    assert_eq!(column(&mut b, 0)[2..], ["ins-1", "obj-1"]);
    b.eval("document.querySelectorAll('#episodes thead th')[3].click()")
        .expect("reverse");
    assert_eq!(column(&mut b, 3)[..2], ["success", "success"]);

    let hrefs = b
        .eval("Array.prototype.map.call(document.querySelectorAll('a[href]'), function (a) { return a.getAttribute('href'); })")
        .expect("links");
    let hrefs: Vec<String> = hrefs
        .as_array()
        .expect("list")
        .iter()
        .filter_map(|h| h.as_str().map(str::to_string))
        .collect();
    assert_eq!(hrefs, ["episodes/obj-1/viewer.html"]);
    for h in &hrefs {
        assert!(eval.join(h).is_file(), "{h} does not exist");
    }
    assert!(
        !b.events.iter().any(|(m, _)| m == "Runtime.exceptionThrown"),
        "script error in the page"
    );
    drop(b);
    let _ = std::fs::remove_dir_all(&eval);
}

/// The ablation page in Chromium: the table and three grouped bar charts, drawn.
#[test]
fn ablation_report_renders_its_table_and_charts() {
    let tmp = temp_dir("browser-ablation");
    let dir = write_ablation(&tmp);
    let page = write_report(&dir).expect("report");
    let mut b = open(&tmp, &page, "window.__reportReady === true");
    let bars = b
        .eval("document.querySelectorAll('#ablation-chart rect.bar').length")
        .expect("bars");
    assert_eq!(bars, json!(36));
    let tall = b
        .eval("Array.prototype.filter.call(document.querySelectorAll('#ablation-chart rect.bar'), function (r) { return r.getBoundingClientRect().height > 50; }).length")
        .expect("drawn bars");
    assert!(tall.as_u64().unwrap_or(0) >= 12, "bars not drawn: {tall}");
    let shot = b.screenshot_png().expect("screenshot");
    assert!(distinct_colours(&shot) > 50, "blank screenshot");
    drop(b);
    let _ = std::fs::remove_dir_all(&tmp);
}

/// Issue 25: a run over two floors keeps one map per floor; the viewer shows the floor of
/// the decision on the slider ("follow"), a floor's button pins that floor's map, and each
/// floor's poses are drawn on its own map. The run is real: up and down the stairs of
/// scenarios/storeys/backtrack-across-floors.yaml.
#[test]
fn viewer_switches_floors_and_draws_each_floors_poses_on_its_map() {
    let dir = temp_dir("browser-floors");
    let run = dir.join("run");
    let scenario = std::path::Path::new(crate::common::episode::PROJECT)
        .join("scenarios/storeys/backtrack-across-floors.yaml");
    crate::common::episode::assert_ok(&crate::common::episode::run(&scenario, &run, &[]));
    let map: Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("map.json")).unwrap()).unwrap();
    let numbers: Vec<u64> = map["floors"]
        .as_array()
        .expect("map.json lists the floors")
        .iter()
        .map(|f| f["number"].as_u64().unwrap())
        .collect();
    assert_eq!(numbers, [0, 1], "{map}");
    assert!(run.join("map-floor-1.png").is_file());
    let page = write_episode_viewer(&run).expect("write viewer");
    let mut b = open(&dir, &page, "window.__viewerReady === true");
    let shown = |b: &mut Browser| {
        b.eval("(function(){var i=document.querySelector('svg.traj image.map'); return [document.getElementById('floor-shown').textContent, i ? i.getAttribute('width') : null, document.querySelectorAll('svg.traj line.done, svg.traj line.todo').length];})()")
            .expect("floor shown")
    };
    // Decision 1 is on the start's floor (upstairs, z 2.8); the last is back there.
    let first = shown(&mut b);
    assert_eq!(first[0], json!("floor 0 (z 2.80 m)"), "{first}");
    // The way downstairs is floor 1's: pinning it swaps the map and the poses drawn.
    b.eval("document.querySelector('#floors button[data-floor=\"1\"]').click()")
        .expect("click floor 1");
    let lower = shown(&mut b);
    assert_eq!(lower[0], json!("floor 1 (z 0.00 m)"), "{lower}");
    assert_ne!(lower[1], first[1], "another map image: {lower} vs {first}");
    assert_ne!(lower[2], first[2], "other poses: {lower} vs {first}");
    // Back to following the slider.
    b.eval("document.querySelector('#floors button[data-floor=\"follow\"]').click()")
        .expect("click follow");
    assert_eq!(shown(&mut b), first);
    drop(b);
    let _ = std::fs::remove_dir_all(&dir);
}
