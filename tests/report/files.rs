//! The dashboard files of a run: saved under the viewer's naming, listed in
//! decision order for the GIF, embedded by the viewer; `write_report` picks the page.

use crate::fixtures::dashboard_fixture::dashboard_input;
use crate::fixtures::run_fixture::{RunOptions, metrics, temp_dir, write_run};
use harnessvln::report::{
    dashboard_frames, dashboard_path, save_dashboard, write_gif, write_report,
};

#[test]
fn saved_dashboards_feed_the_gif_and_the_viewer() {
    let dir = temp_dir("files-run");
    write_run(
        &dir,
        &RunOptions {
            decisions: 3,
            truncated_tail: false,
            dashboards: false,
        },
    );
    for d in [0u32, 2, 1] {
        let mut input = dashboard_input();
        input.status.decision = d;
        let p = save_dashboard(&dir, d, &input).expect("save dashboard");
        assert_eq!(p, dashboard_path(&dir, d));
    }
    // Not a dashboard frame: ignored by the listing.
    std::fs::write(dir.join("dashboard/notes.txt"), "x").expect("stray file");
    std::fs::copy(dashboard_path(&dir, 0), dir.join("dashboard/step-0010.png")).expect("copy");
    let frames = dashboard_frames(&dir).expect("list frames");
    let names: Vec<String> = frames
        .iter()
        .filter_map(|p| p.file_name()?.to_str().map(str::to_string))
        .collect();
    assert_eq!(
        names,
        [
            "step-0000.png",
            "step-0001.png",
            "step-0002.png",
            "step-0010.png"
        ]
    );
    write_gif(&frames, &dir.join("dashboard.gif")).expect("gif");
    assert!(
        std::fs::metadata(dir.join("dashboard.gif"))
            .expect("gif file")
            .len()
            > 1000
    );

    let page = write_report(&dir).expect("report for a run folder");
    assert_eq!(page, dir.join("viewer.html"));
    let html = std::fs::read_to_string(&page).expect("read viewer");
    assert!(html.contains("\"dashboard_key\":\"dashboard/step-0001.png\""));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn write_report_picks_the_eval_page_and_rejects_other_folders() {
    let eval = temp_dir("files-eval");
    let ep = eval.join("episodes/e1");
    std::fs::create_dir_all(&ep).expect("episode dir");
    std::fs::write(
        ep.join("metrics.json"),
        metrics("e1", "objectnav", true, 60).to_string(),
    )
    .expect("metrics");
    let page = write_report(&eval).expect("report for an eval folder");
    assert_eq!(page, eval.join("report.html"));
    let other = temp_dir("files-other");
    let err = write_report(&other).expect_err("not a run or eval folder");
    assert!(err.to_string().contains("neither a run folder"), "{err}");
    let _ = std::fs::remove_dir_all(&eval);
    let _ = std::fs::remove_dir_all(&other);
}
