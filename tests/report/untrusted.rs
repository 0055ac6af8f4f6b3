//! Run and eval folders are untrusted input: `report` writes through no symlink, embeds no
//! file a symlink points to, reads no frame that is not a bounded regular JPEG, never blocks
//! on a FIFO, and finds the folder of an episode whose id is not file-safe.

use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

use crate::fixtures::run_fixture::{RunOptions, metrics, temp_dir, write_run};
use harnessvln::eval::episode_folder_name;
use harnessvln::report::{write_episode_viewer, write_report};
use serde_json::{Value, json};

fn run(tag: &str) -> PathBuf {
    let dir = temp_dir(tag).join("run");
    write_run(
        &dir,
        &RunOptions {
            decisions: 2,
            truncated_tail: false,
            dashboards: false,
        },
    );
    dir
}

fn script_json(html: &str, id: &str) -> Value {
    let open = format!("<script type=\"application/json\" id=\"{id}\">");
    let start = html.find(&open).expect("data block") + open.len();
    let end = start + html[start..].find("</script>").expect("end of data block");
    serde_json::from_str(&html[start..end]).expect("data block is JSON")
}

/// The viewer of `dir`, written on another thread: a hang fails the test instead of the suite.
fn viewer_within(dir: &Path, limit: Duration) -> (String, Value) {
    let (tx, rx) = mpsc::channel();
    let d = dir.to_path_buf();
    std::thread::spawn(move || {
        let _ = tx.send(write_episode_viewer(&d).map_err(|e| e.to_string()));
    });
    let out = rx
        .recv_timeout(limit)
        .expect("report did not finish in time (blocked?)")
        .expect("viewer written");
    let html = std::fs::read_to_string(out).expect("read viewer");
    let data = script_json(&html, "viewer-data");
    (html, data)
}

fn notes(data: &Value) -> String {
    data["notes"].to_string()
}

#[test]
fn a_symlinked_viewer_html_is_replaced_and_its_target_left_alone() {
    let dir = run("untrusted-viewer-link");
    let victim = dir.parent().unwrap().join("victim.txt");
    std::fs::write(&victim, "precious").unwrap();
    std::os::unix::fs::symlink(&victim, dir.join("viewer.html")).unwrap();
    write_episode_viewer(&dir).expect("viewer");
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious");
    let meta = std::fs::symlink_metadata(dir.join("viewer.html")).unwrap();
    assert!(
        meta.is_file(),
        "viewer.html is now a file of the run folder"
    );
}

#[test]
fn a_symlinked_report_html_is_replaced_and_its_target_left_alone() {
    let eval = temp_dir("untrusted-report-link");
    let ep = eval.join("episodes/ep-1");
    std::fs::create_dir_all(&ep).unwrap();
    std::fs::write(
        ep.join("metrics.json"),
        metrics("ep-1", "objectnav", true, 8).to_string(),
    )
    .unwrap();
    let victim = eval.parent().unwrap().join(format!(
        "victim-{}.txt",
        eval.file_name().unwrap().to_string_lossy()
    ));
    std::fs::write(&victim, "precious").unwrap();
    std::os::unix::fs::symlink(&victim, eval.join("report.html")).unwrap();
    write_report(&eval).expect("report");
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious");
    assert!(
        std::fs::symlink_metadata(eval.join("report.html"))
            .unwrap()
            .is_file()
    );
    let _ = std::fs::remove_file(victim);
}

#[test]
fn a_frame_symlinked_to_etc_passwd_is_not_embedded() {
    let dir = run("untrusted-frame-link");
    let frame = dir.join("frames/ob-000001.jpg");
    std::fs::remove_file(&frame).unwrap();
    std::os::unix::fs::symlink("/etc/passwd", &frame).unwrap();
    let (html, data) = viewer_within(&dir, Duration::from_secs(60));
    let images = script_json(&html, "viewer-images");
    assert!(images.get("frames/ob-000001.jpg").is_none(), "{images}");
    assert!(
        !html.contains("cm9vdDp4OjA6MDo"),
        "base64 of root:x:0:0 in the page"
    );
    let n = notes(&data);
    assert!(n.contains("ob-000001.jpg") && n.contains("symlink"), "{n}");
    // The other frame is still shown.
    assert!(images.get("frames/ob-000002.jpg").is_some());
}

#[test]
fn a_frame_that_is_not_a_jpeg_is_not_embedded() {
    let dir = run("untrusted-frame-text");
    std::fs::write(
        dir.join("frames/ob-000001.jpg"),
        "root:x:0:0:root:/root:/bin/bash\n",
    )
    .unwrap();
    let (html, data) = viewer_within(&dir, Duration::from_secs(60));
    assert!(
        script_json(&html, "viewer-images")
            .get("frames/ob-000001.jpg")
            .is_none()
    );
    assert!(notes(&data).contains("not a JPEG"), "{}", notes(&data));
}

#[test]
fn a_3_gb_sparse_frame_is_refused_by_size_without_reading_it() {
    let dir = run("untrusted-frame-huge");
    let f = std::fs::File::create(dir.join("frames/ob-000001.jpg")).unwrap();
    f.set_len(3 * 1024 * 1024 * 1024).unwrap();
    let (_, data) = viewer_within(&dir, Duration::from_secs(60));
    let n = notes(&data);
    assert!(
        n.contains("ob-000001.jpg") && n.contains("over the bound"),
        "{n}"
    );
}

#[test]
fn a_fifo_in_frames_does_not_block_report() {
    let dir = run("untrusted-frame-fifo");
    let frame = dir.join("frames/ob-000001.jpg");
    std::fs::remove_file(&frame).unwrap();
    let made = std::process::Command::new("mkfifo")
        .arg(&frame)
        .status()
        .unwrap();
    assert!(made.success());
    let (_, data) = viewer_within(&dir, Duration::from_secs(60));
    let n = notes(&data);
    assert!(n.contains("FIFO"), "{n}");
}

#[test]
fn an_eval_episode_viewer_is_titled_with_the_episode_id() {
    let dir = run("untrusted-title");
    let mut r: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("run.json")).unwrap()).unwrap();
    r["run_id"] = json!(".partial-r2r-2-22772");
    std::fs::write(dir.join("run.json"), r.to_string()).unwrap();
    std::fs::write(
        dir.join("metrics.json"),
        metrics("r2r-2", "instruction", true, 8).to_string(),
    )
    .unwrap();
    let (html, data) = viewer_within(&dir, Duration::from_secs(60));
    assert!(
        html.contains("<title>HarnessVLN episode r2r-2</title>"),
        "titled with the episode id, not the worker's temporary folder"
    );
    // The page's heading ("Episode ...") is drawn from `title`, not from run.json's run_id.
    assert_eq!(data["title"], "r2r-2");
    assert!(
        !html.contains("\"Episode \" + (run.run_id"),
        "heading uses data.title"
    );
}

/// A run's map as the engine records it: `w` x `h` cells of `cell_m` from `min`.
fn write_map(dir: &Path, min: [f64; 2], cell_m: f64, w: u32, h: u32) {
    let img = image::RgbaImage::from_pixel(w, h, image::Rgba([252, 252, 250, 255]));
    img.save(dir.join("map.png")).unwrap();
    std::fs::write(
        dir.join("map.json"),
        json!({"image": "map.png", "min_xy_m": min, "cell_m": cell_m, "width": w, "height": h})
            .to_string(),
    )
    .unwrap();
}

/// The viewer of a mesh-scene episode drew the poses on a blank canvas: it now draws the
/// occupancy map the run recorded (map.json, map.png) under them, placed in world metres.
#[test]
fn the_viewer_draws_the_poses_on_the_recorded_map() {
    let dir = run("untrusted-map");
    write_map(&dir, [-1.5, 0.5], 0.05, 80, 40);
    let (_, data) = viewer_within(&dir, Duration::from_secs(60));
    let map = &data["map"];
    assert_eq!(map["key"], "map.png", "{map}");
    assert_eq!(map["x_m"], -1.5);
    assert_eq!(map["y_m"], 0.5);
    assert!(
        (map["width_m"].as_f64().unwrap() - 4.0).abs() < 1e-9,
        "{map}"
    );
    assert!(
        (map["height_m"].as_f64().unwrap() - 2.0).abs() < 1e-9,
        "{map}"
    );
    let html = std::fs::read_to_string(dir.join("viewer.html")).unwrap();
    let images = script_json(&html, "viewer-images");
    assert!(
        images["map.png"]
            .as_str()
            .is_some_and(|u| u.starts_with("data:image/png;base64,")),
        "the map is embedded"
    );
    // A run without a map (recorded before maps were kept) has none, and no note.
    std::fs::remove_file(dir.join("map.json")).unwrap();
    let (_, data) = viewer_within(&dir, Duration::from_secs(60));
    assert!(data["map"].is_null());
    assert!(!notes(&data).contains("map"), "{}", notes(&data));
}

/// map.json and map.png are untrusted like the rest: a non-finite or absurd placement, a
/// path of its own choosing, a map.png that is a symlink or not a PNG are notes, not a map.
#[test]
fn a_hostile_map_is_a_note_not_a_map() {
    let dir = run("untrusted-map-hostile");
    let outside = dir.parent().unwrap().join("secret.png");
    write_map(dir.parent().unwrap(), [0.0, 0.0], 0.05, 4, 4);
    std::fs::rename(dir.parent().unwrap().join("map.png"), &outside).unwrap();
    let bad_metas = [
        json!({"min_xy_m": [f64::MAX, 0.0], "cell_m": 0.05, "width": 4, "height": 4}).to_string(),
        r#"{"min_xy_m": [0, 0], "cell_m": -1, "width": 4, "height": 4}"#.to_string(),
        r#"{"min_xy_m": [0, 0], "cell_m": 0.05, "width": 100000000, "height": 4}"#.to_string(),
        r#"{"min_xy_m": "here", "cell_m": 0.05, "width": 4, "height": 4}"#.to_string(),
        "{not json".to_string(),
    ];
    write_map(&dir, [0.0, 0.0], 0.05, 4, 4);
    for meta in &bad_metas {
        std::fs::write(dir.join("map.json"), meta).unwrap();
        let (_, data) = viewer_within(&dir, Duration::from_secs(60));
        assert!(data["map"].is_null(), "{meta}: {}", data["map"]);
        assert!(
            notes(&data).contains("map.json not used"),
            "{meta}: {}",
            notes(&data)
        );
    }
    // It names another image: ignored, map.png is the only one used.
    std::fs::write(
        dir.join("map.json"),
        json!({"image": outside, "min_xy_m": [0.0, 0.0], "cell_m": 0.05, "width": 4, "height": 4})
            .to_string(),
    )
    .unwrap();
    std::fs::remove_file(dir.join("map.png")).unwrap();
    std::os::unix::fs::symlink(&outside, dir.join("map.png")).unwrap();
    let (html, data) = viewer_within(&dir, Duration::from_secs(60));
    assert!(data["map"].is_null(), "{}", data["map"]);
    assert!(notes(&data).contains("symlink"), "{}", notes(&data));
    assert!(script_json(&html, "viewer-images").get("map.png").is_none());
    std::fs::remove_file(dir.join("map.png")).unwrap();
    std::fs::write(dir.join("map.png"), b"root:x:0:0").unwrap();
    let (_, data) = viewer_within(&dir, Duration::from_secs(60));
    assert!(data["map"].is_null());
    assert!(
        notes(&data).contains("not an image/png"),
        "{}",
        notes(&data)
    );
}

const WEIRD_ID: &str = "xss<img src=x onerror=alert(2)>\"q\"'&amp;";

#[test]
fn an_episode_id_that_is_not_file_safe_is_found_in_its_hashed_folder() {
    let eval = temp_dir("untrusted-weird-id");
    let folder = episode_folder_name(WEIRD_ID);
    assert_ne!(folder, WEIRD_ID, "eval gives this id a hashed folder");
    let ep = eval.join("episodes").join(&folder);
    write_run(
        &ep,
        &RunOptions {
            decisions: 2,
            truncated_tail: false,
            dashboards: false,
        },
    );
    let m = metrics(WEIRD_ID, "objectnav", true, 8);
    std::fs::write(ep.join("metrics.json"), m.to_string()).unwrap();
    let mut m_line = m.clone();
    m_line.as_object_mut().unwrap().remove("trajectory");
    let record = json!({"episode_id": WEIRD_ID, "family": "objectnav", "task_kind": "objectnav",
        "scenario": "s.yaml", "scenario_sha256": "00", "failure_category": "success", "metrics": m_line});
    std::fs::write(eval.join("results.jsonl"), format!("{record}\n")).unwrap();
    let out = write_report(&eval).expect("report");
    let html = std::fs::read_to_string(out).unwrap();
    assert!(
        !html.contains("not in results.jsonl"),
        "folder not matched to its id"
    );
    assert!(!html.contains("no event log"));
    assert!(
        html.contains(&format!("href=\"episodes/{folder}/viewer.html\"")),
        "viewer link to the hashed folder"
    );
    assert!(ep.join("viewer.html").is_file());
    assert!(!html.contains("<img src=x"), "id escaped");
}

#[test]
fn a_symlinked_episode_folder_is_not_followed_by_report() {
    let eval = temp_dir("untrusted-episode-link");
    let outside = run("untrusted-episode-link-outside");
    std::fs::create_dir_all(eval.join("episodes")).unwrap();
    std::os::unix::fs::symlink(&outside, eval.join("episodes/ep-1")).unwrap();
    let out = write_report(&eval).expect("report");
    let html = std::fs::read_to_string(out).unwrap();
    assert!(html.contains("episodes/ep-1 is a symlink"), "noted");
    assert!(
        !outside.join("viewer.html").exists(),
        "nothing written outside"
    );
}
