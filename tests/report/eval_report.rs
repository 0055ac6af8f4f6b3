//! The evaluation report: provenance, the per-family table exactly as table.md, failure
//! taxonomy bars, SR/OSR against the step budget with the table's metric definitions, and
//! working, escaped links to every episode's viewer.

use std::path::{Path, PathBuf};

use crate::fixtures::report_html::{budget_rows, cells_of_table, table_md_rows};
use crate::fixtures::run_fixture::{RunOptions, metrics, temp_dir, write_run};
use harnessvln::bench::generate;
use harnessvln::eval::{
    DEFAULT_EPISODE_TIMEOUT, EvalOptions, RunOverrides, RunnerCommand, run_eval,
};
use harnessvln::report::{write_eval_report, write_report};
use serde_json::json;

fn write_episode(eval: &Path, id: &str, kind: &str, success: bool, steps: u32, with_log: bool) {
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

/// Four run folders without results.jsonl, as `harnessvln run --out DIR/episodes/ID` leaves
/// them: the report falls back to task kinds as families.
pub fn fixture_eval(tag: &str) -> PathBuf {
    let eval = temp_dir(tag);
    write_episode(&eval, "obj-1", "objectnav", true, 80, true);
    write_episode(&eval, "obj-2", "objectnav", false, 500, false);
    write_episode(&eval, "ins-1", "instruction", true, 160, false);
    write_episode(&eval, "ep-evil", "instruction", false, 120, false);
    std::fs::create_dir_all(eval.join("episodes/unfinished")).expect("unfinished dir");
    eval
}

#[test]
fn eval_report_of_bare_run_folders_has_table_taxonomy_budget_and_links() {
    let eval = fixture_eval("eval-report");
    let out = write_report(&eval).expect("report");
    assert_eq!(out, eval.join("report.html"));
    let html = std::fs::read_to_string(&out).expect("read report");
    // One script element: the page's own sorting code, pinned by hash in the CSP.
    let lower = html.to_ascii_lowercase();
    assert_eq!(lower.matches("<script").count(), 1, "unexpected scripts");
    assert!(html.contains("script-src 'sha256-"));
    assert!(!lower.contains("<script>alert"));
    assert!(
        html.contains("&lt;script&gt;alert(1)"),
        "failure category shown as text"
    );
    for needle in ["src=\"http", "href=\"http", "@import", "url("] {
        assert!(!lower.contains(needle), "external reference {needle}");
    }
    // The models, textures and detector weights are credited at the foot of the page.
    assert!(
        html.contains("Sweet Home 3D") && html.contains("NanoDet by RangiLyu (Apache-2.0)"),
        "credits"
    );

    // Per-family rows: objectnav SR 50.0, SPL (0.8 + 0) / 2, OSR 100, NE (0.5 + 4) / 2.
    let fam = cells_of_table(&html, "families");
    assert_eq!(
        fam[1],
        [
            "instruction",
            "2",
            "50.0",
            "40.0",
            "100.0",
            "2.25",
            "70.0",
            "35.0",
            "50.0"
        ]
    );
    assert_eq!(
        fam[2],
        [
            "objectnav",
            "2",
            "50.0",
            "40.0",
            "100.0",
            "2.25",
            "70.0",
            "35.0",
            "50.0"
        ]
    );
    assert_eq!(fam[3][..2], ["all", "4"]);

    // Taxonomy: 2 successes, obj-2 never stopped (its own category), the odd name kept.
    let tax = cells_of_table(&html, "taxonomy-table");
    let header = &tax[0];
    let col = |name: &str| header.iter().position(|h| h == name).expect(name);
    let all = tax.iter().find(|r| r[0] == "all").expect("all row");
    assert_eq!(all[col("success")], "2");
    assert_eq!(all[col("never stopped")], "1");
    assert!(header.iter().any(|h| h.contains("alert(1)")), "{header:?}");
    assert!(html[html.find("id=\"taxonomy-chart\"").expect("chart")..].contains("<rect"));

    // No scenario.yaml in these folders: the curve falls back to the recorded outcome from
    // the last step on, says so, and still ends at the table.
    let budget = budget_rows(&html);
    assert_eq!(budget.budgets.last(), Some(&500));
    let obj_sr = &budget.rows[&("objectnav".to_string(), "SR".to_string())];
    assert_eq!(obj_sr[0], "0.0");
    assert_eq!(obj_sr.last().map(String::as_str), Some("50.0"));
    assert!(html.contains("episode obj-1: "), "fallback noted");
    assert!(html.contains("for 0 of 4 episodes"));

    // Links: the episode with an event log got a viewer; the others say so.
    assert!(html.contains("<a href=\"episodes/obj-1/viewer.html\">viewer</a>"));
    assert!(eval.join("episodes/obj-1/viewer.html").is_file());
    assert!(html.contains("episode unfinished: no metrics.json"));
    let _ = std::fs::remove_dir_all(&eval);
}

#[test]
fn families_come_from_results_not_from_task_kinds() {
    let eval = temp_dir("eval-families");
    std::fs::create_dir_all(eval.join("episodes")).expect("episodes");
    let mut lines = String::new();
    for (id, family, success) in [
        ("a", "ovon", true),
        ("b", "objectnav", false),
        ("c", "ovon", false),
    ] {
        let m = metrics(id, "objectnav", success, 40);
        let rec = json!({"episode_id": id, "family": family, "task_kind": "objectnav",
            "scenario": "s.yaml", "scenario_sha256": "00", "failure_category": if success {"success"} else {"never_stopped"},
            "metrics": m});
        lines.push_str(&format!("{rec}\n"));
        std::fs::create_dir_all(eval.join("episodes").join(id)).expect("dir");
    }
    std::fs::write(eval.join("results.jsonl"), lines).expect("results");
    let html = std::fs::read_to_string(write_eval_report(&eval).expect("report")).expect("read");
    let fam = cells_of_table(&html, "families");
    let names: Vec<&str> = fam.iter().skip(1).map(|r| r[0].as_str()).collect();
    assert_eq!(names, ["objectnav", "ovon", "all"]);
    assert_eq!(fam[2][..3], ["ovon", "2", "50.0"]);
    let _ = std::fs::remove_dir_all(&eval);
}

#[test]
fn eval_report_without_episodes_folder_is_a_clear_error() {
    let eval = temp_dir("eval-empty");
    let err = write_eval_report(&eval).expect_err("no episodes folder");
    assert!(err.to_string().contains("episodes"), "{err}");
    let err = write_report(&eval).expect_err("not a report folder");
    assert!(err.to_string().contains("ablation folder"), "{err}");
    let _ = std::fs::remove_dir_all(&eval);
}

/// Acceptance of issue 14: a real evaluation (one generated house, one episode per family,
/// the real `harnessvln run`), its table.md, and the report's step-budget curve: OSR >= SR at
/// every budget, and at the step cap the curve is the table, family by family.
#[test]
fn step_budget_curve_of_a_real_eval_never_has_osr_below_sr_and_ends_at_the_table() {
    let tmp = temp_dir("eval-real");
    generate(0, 1, &tmp.join("suite")).expect("generate");
    run_eval(&EvalOptions {
        suite: tmp.join("suite"),
        out: tmp.join("out"),
        jobs: 1,
        shard: None,
        resume: false,
        overrides: RunOverrides {
            max_steps: Some(200),
            ..RunOverrides::default()
        },
        runner: RunnerCommand {
            program: env!("CARGO_BIN_EXE_harnessvln").into(),
            args: vec!["run".into()],
        },
        progress: false,
        episode_timeout: DEFAULT_EPISODE_TIMEOUT,
        prices: None,
    })
    .expect("eval");
    let out = tmp.join("out");
    let html = std::fs::read_to_string(write_report(&out).expect("report")).expect("read");
    let table = table_md_rows(&std::fs::read_to_string(out.join("table.md")).expect("table.md"));

    // Every episode's goal distances were rebuilt with its own oracle (no fallback).
    assert!(
        html.contains("for 4 of 4 episodes"),
        "some episode fell back"
    );
    assert!(!html.contains("id=\"notes\""), "notes: {html}");

    // The family table is table.md, cell for cell.
    let fam = cells_of_table(&html, "families");
    assert_eq!(fam.len() - 1, table.len());
    for (row, md) in fam.iter().skip(1).zip(&table) {
        assert_eq!(row, md);
    }

    let budget = budget_rows(&html);
    assert_eq!(budget.budgets, vec![50, 100, 150, 200]);
    for md in &table {
        let family = md[0].clone();
        let sr = &budget.rows[&(family.clone(), "SR".to_string())];
        let osr = &budget.rows[&(family.clone(), "OSR".to_string())];
        for (b, (s, o)) in budget.budgets.iter().zip(sr.iter().zip(osr)) {
            let (s, o): (f64, f64) = (s.parse().expect("SR"), o.parse().expect("OSR"));
            assert!(o >= s, "{family} at budget {b}: OSR {o} < SR {s}");
        }
        assert_eq!(
            sr.last(),
            Some(&md[2]),
            "{family}: SR at the cap vs table.md"
        );
        assert_eq!(
            osr.last(),
            Some(&md[4]),
            "{family}: OSR at the cap vs table.md"
        );
    }
    // The provenance header reads like a table, not JSON.
    let prov = cells_of_table(&html, "provenance");
    let get = |k: &str| {
        prov.iter()
            .find(|r| r[0] == k)
            .map(|r| r[1].clone())
            .unwrap_or_else(|| panic!("no {k} row in {prov:?}"))
    };
    assert_eq!(get("step cap"), "200");
    assert_eq!(get("seed"), "0");
    assert_eq!(get("planner / model"), "heuristic");
    assert_eq!(get("perception profile"), "clean");
    assert_eq!(
        get("harness switches"),
        "memory on, graph on, stop validation on"
    );
    assert!(get("suite hash").ends_with("(4 scenario files)"));
    assert!(get("protocol").contains("instruction (vlnce): STOP required"));
    assert!(!html.contains("{\"num_episodes\""), "raw JSON in the page");
    let _ = std::fs::remove_dir_all(&tmp);
}
