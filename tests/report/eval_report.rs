//! The evaluation report: per-family table, failure taxonomy chart, SR/OSR by step
//! budget and working links to episode viewers, with episode text escaped.

use crate::fixtures::run_fixture::{RunOptions, metrics, temp_dir, write_run};
use harnessvln::report::write_eval_report;
use serde_json::json;

fn write_episode(
    eval: &std::path::Path,
    id: &str,
    kind: &str,
    success: bool,
    steps: u32,
    with_log: bool,
) {
    let dir = eval.join("episodes").join(id);
    if with_log {
        write_run(
            &dir,
            &RunOptions {
                decisions: 2,
                truncated_tail: false,
                dashboards: false,
            },
        );
    } else {
        std::fs::create_dir_all(&dir).expect("episode dir");
    }
    let mut m = metrics(id, kind, success, steps);
    if id == "ep-evil" {
        m["failure_category"] = json!("<script>alert(1)</script>");
    }
    std::fs::write(dir.join("metrics.json"), m.to_string()).expect("metrics");
}

#[test]
fn eval_report_has_table_taxonomy_budget_curve_and_links() {
    let eval = temp_dir("eval-report");
    write_episode(&eval, "obj-1", "objectnav", true, 80, true);
    write_episode(&eval, "obj-2", "objectnav", false, 500, false);
    write_episode(&eval, "ins-1", "instruction", true, 160, false);
    write_episode(&eval, "ep-evil", "instruction", false, 120, false);
    std::fs::create_dir_all(eval.join("episodes/unfinished")).expect("unfinished dir");
    std::fs::write(
        eval.join("summary.json"),
        json!({"planner": "heuristic</td><script>", "episodes": 4}).to_string(),
    )
    .expect("summary");

    let out = write_eval_report(&eval).expect("report");
    assert_eq!(out, eval.join("report.html"));
    let html = std::fs::read_to_string(&out).expect("read report");
    assert!(
        !html.to_ascii_lowercase().contains("<script"),
        "no script element may appear"
    );
    assert!(
        html.contains("&lt;script&gt;alert(1)&lt;/script&gt;"),
        "failure category shown as text"
    );
    assert!(html.contains("heuristic&lt;/td&gt;&lt;script&gt;"));

    // Per-family rows: objectnav SR 50.0, instruction SR 50.0; SPL of objectnav = (0.8 + 0) / 2.
    let families = &html[html.find("id=\"families\"").expect("family table")..];
    let families = &families[..families.find("</table>").expect("end")];
    assert!(
        families.contains(
            "<td>objectnav</td><td>2</td><td>50.0</td><td>40.0</td><td>100.0</td><td>2.25</td>"
        ),
        "{families}"
    );
    assert!(families.contains("<td>all</td><td>4</td>"), "{families}");

    // Taxonomy chart counts: 2 successes, one never_stopped, one with the odd name.
    let tax = &html[html.find("id=\"taxonomy\"").expect("taxonomy")..];
    let tax = &tax[..tax.find("</svg>").expect("svg end")];
    assert!(tax.contains("<svg"));
    assert!(
        tax.contains(">success</text>") && tax.contains(">2</text>"),
        "{tax}"
    );
    assert!(tax.contains(">never_stopped</text>"));

    // Budgets 50..500; the objectnav episode that succeeded at step 80 counts from 100 on.
    let budget = &html[html.find("id=\"budget-table\"").expect("budget table")..];
    let budget = &budget[..budget.find("</table>").expect("end")];
    assert!(budget.contains("<th>50</th>") && budget.contains("<th>500</th>"));
    assert!(
        budget.contains("<td>objectnav</td><td>SR</td><td>0.0</td><td>50.0</td>"),
        "{budget}"
    );
    assert!(html[html.find("id=\"budget\"").expect("chart")..].contains("<polyline"));

    // Links: the episode with an event log got a viewer; the others say so.
    assert!(html.contains("<a href=\"episodes/obj-1/viewer.html\">viewer</a>"));
    assert!(eval.join("episodes/obj-1/viewer.html").is_file());
    assert!(html.contains("episode unfinished: no metrics.json"));
    std::fs::write("/tmp/evaldir.txt", eval.display().to_string()).unwrap();
}

#[test]
fn eval_report_without_episodes_folder_is_a_clear_error() {
    let eval = temp_dir("eval-empty");
    let err = write_eval_report(&eval).expect_err("no episodes folder");
    assert!(err.to_string().contains("episodes"), "{err}");
    let _ = std::fs::remove_dir_all(&eval);
}
