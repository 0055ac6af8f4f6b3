//! The sections of one evaluation's report page: provenance, time split, the per-family
//! table as in table.md, failure taxonomy bars, SR/OSR against the step budget and the
//! episode list with links to the viewers.

use std::collections::BTreeMap;
use std::fmt::Write;

use super::budget::FamilyCurve;
use super::eval_data::EvalData;
use super::html::escape;
use super::page::{kv_table, metres, notes, pct, url_segment};
use super::provenance_view;
use super::svg::{PALETTE, Segment, Series, line_chart, stacked_bar, stacked_rows};
use crate::eval::summary::FamilySummary;
use crate::eval::tables::{interval_caption, interval_texts};
use crate::eval::taxonomy::{ALL, Category};

/// The step-budget curves and what the page should say about how exact they are.
pub struct BudgetView {
    pub budgets: Vec<u64>,
    pub curves: Vec<FamilyCurve>,
    /// Episodes whose per-step goal distance was rebuilt with the run's oracle.
    pub exact: usize,
    pub total: usize,
}

/// Which episodes have a viewer page to link to.
pub type Viewers = BTreeMap<String, bool>;

pub fn body(
    d: &EvalData,
    budget: &BudgetView,
    viewers: &Viewers,
    extra_notes: &[String],
) -> String {
    let mut h = String::new();
    let name = d
        .dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let _ = writeln!(h, "<h1>Evaluation {}</h1>", escape(&name));
    let mut all_notes = d.notes.clone();
    all_notes.extend_from_slice(extra_notes);
    h.push_str(&notes(&all_notes));
    h.push_str("<section><h2>Run</h2>");
    h.push_str(&kv_table("provenance", &provenance_view::rows(d)));
    h.push_str("<p class=\"caption\">Suite hash: SHA-256 of the sorted (episode id, scenario file SHA-256) pairs. Protocol: the success criterion the runs recorded.</p>");
    timing(&mut h, d);
    h.push_str("</section>\n");
    families(&mut h, d);
    taxonomy(&mut h, d);
    budget_section(&mut h, budget);
    episodes(&mut h, d, viewers);
    h
}

fn timing(h: &mut String, d: &EvalData) {
    let t = &d.summary.timing;
    h.push_str("<h3>Where the wall time went</h3><div id=\"timing\">");
    let part = |label: &str, s: f64, share: f64, color| Segment {
        label: format!("{label} {share:.1}%"),
        value: s,
        color,
    };
    if t.total_s > 0.0 {
        h.push_str(&stacked_bar(
            "timing-bar",
            &[
                part("rendering", t.render_s, t.render_pct, PALETTE[0]),
                part("other Python", t.python_s, t.python_pct, PALETTE[6]),
                part("planner", t.planner_s, t.planner_pct, PALETTE[3]),
                part("harness", t.harness_s, t.harness_pct, PALETTE[4]),
            ],
            640.0,
        ));
        let _ = write!(
            h,
            "<p class=\"caption\">{:.1} min of episode wall time summed over {} episodes (not the elapsed time of a parallel run).",
            t.total_s / 60.0,
            t.episodes
        );
    } else {
        h.push_str("<p class=\"caption\">No episode recorded its timing.");
    }
    let r = &d.summary.rotation;
    if r.steps > 0.0 {
        let _ = write!(
            h,
            " Observation rotations: {} of {} steps ({:.2}%).",
            r.rotation_steps, r.steps, r.share_pct
        );
    }
    h.push_str("</p></div>");
}

fn family_rows(d: &EvalData) -> Vec<(String, FamilySummary)> {
    let mut rows: Vec<(String, FamilySummary)> = d
        .summary
        .families
        .iter()
        .map(|(k, v)| (k.clone(), v.clone()))
        .collect();
    rows.push(("all".into(), d.summary.overall()));
    rows
}

fn families(h: &mut String, d: &EvalData) {
    h.push_str("<section><h2>Results per task family</h2>\n<table class=\"grid\" id=\"families\"><thead><tr><th>Family</th><th>Episodes</th><th>SR</th><th>SPL</th><th>OSR</th><th>NE (m)</th><th>nDTW</th><th>SDTW</th><th>Gap</th></tr></thead><tbody>");
    for (name, f) in family_rows(d) {
        let m = &f.mean;
        let class = if name == "all" { " class=\"all\"" } else { "" };
        let _ = write!(
            h,
            "<tr{class}><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&name),
            f.num_episodes,
            pct(m.success),
            pct(m.spl),
            pct(m.oracle_success),
            metres(m.ne),
            pct(m.ndtw),
            pct(m.sdtw),
            pct(f.gap)
        );
    }
    h.push_str("</tbody></table><p class=\"caption\">As in table.md: SR, SPL, OSR, nDTW, SDTW and Gap = OSR - SR in %; NE in metres; <code>-</code> = not defined for the family. Families are the suite's (its <code>family:</code>, else the task kind).</p>\n");
    intervals(h, d);
    h.push_str("</section>\n");
}

/// The same rows' 95 % intervals, as in table.md's second table.
fn intervals(h: &mut String, d: &EvalData) {
    h.push_str("<table class=\"grid\" id=\"families-ci95\"><thead><tr><th>Family</th><th>Episodes</th><th>SR 95%</th><th>SPL 95%</th><th>OSR 95%</th><th>NE (m) 95%</th><th>nDTW 95%</th><th>SDTW 95%</th></tr></thead><tbody>");
    for (name, f) in family_rows(d) {
        let class = if name == "all" { " class=\"all\"" } else { "" };
        let _ = write!(
            h,
            "<tr{class}><td>{}</td><td>{}</td>",
            escape(&name),
            f.num_episodes
        );
        for cell in interval_texts(&f, "-") {
            let _ = write!(h, "<td>{cell}</td>");
        }
        h.push_str("</tr>");
    }
    let _ = write!(
        h,
        "</tbody></table><p class=\"caption\">{}</p>",
        escape(&interval_caption())
    );
}

/// Table order, then categories this version does not know, as in table.md.
fn categories(d: &EvalData) -> Vec<Category> {
    let mut cats: Vec<Category> = ALL.to_vec();
    for k in d.summary.failures.keys() {
        let c = Category::parse(k);
        if !cats.contains(&c) {
            cats.push(c);
        }
    }
    cats
}

fn category_color(c: &Category, i: usize) -> &'static str {
    match c {
        Category::Success => "#1e8c46",
        Category::NeverStopped => "#f08c00",
        Category::StoppedEarly => "#dc143c",
        Category::StoppedAtLookalike => "#8c3cbe",
        Category::StepBudget => "#b4823c",
        Category::Stuck => "#505a64",
        Category::PlannerUnavailable => "#00a0b4",
        Category::Error => "#14181e",
        Category::Other(_) => PALETTE[i % PALETTE.len()],
    }
}

fn taxonomy(h: &mut String, d: &EvalData) {
    let cats = categories(d);
    // Only categories that occur get a key entry; the table below lists them all.
    let used: Vec<(usize, &Category)> = cats
        .iter()
        .enumerate()
        .filter(|(_, c)| d.summary.failures.get(c.as_str()).copied().unwrap_or(0) > 0)
        .collect();
    let rows: Vec<(String, Vec<usize>)> = family_rows(d)
        .into_iter()
        .map(|(name, f)| {
            let counts = used
                .iter()
                .map(|(_, c)| f.failures.get(c.as_str()).copied().unwrap_or(0))
                .collect();
            (name, counts)
        })
        .collect();
    let keys: Vec<(String, &'static str)> = used
        .iter()
        .map(|(i, c)| (c.label().to_string(), category_color(c, *i)))
        .collect();
    h.push_str("<section><h2>Failure taxonomy</h2>\n<div id=\"taxonomy\">");
    h.push_str(&stacked_rows("taxonomy-chart", &rows, &keys));
    h.push_str("</div><table class=\"grid\" id=\"taxonomy-table\"><thead><tr><th>Family</th>");
    for c in &cats {
        let _ = write!(h, "<th>{}</th>", escape(c.label()));
    }
    h.push_str("</tr></thead><tbody>");
    for (name, f) in family_rows(d) {
        let _ = write!(h, "<tr><td>{}</td>", escape(&name));
        for c in &cats {
            let _ = write!(
                h,
                "<td>{}</td>",
                f.failures.get(c.as_str()).copied().unwrap_or(0)
            );
        }
        h.push_str("</tr>");
    }
    h.push_str("</tbody></table></section>\n");
}

fn budget_section(h: &mut String, b: &BudgetView) {
    h.push_str("<section><h2>SR and OSR against the step budget</h2>\n<div class=\"charts\" id=\"budget\">");
    for (i, c) in b.curves.iter().enumerate() {
        let color = if c.family == "all" {
            "#14181e"
        } else {
            PALETTE[i % PALETTE.len()]
        };
        let series = [
            Series {
                name: "SR".into(),
                color,
                dashed: false,
                values: c.sr.clone(),
            },
            Series {
                name: "OSR".into(),
                color,
                dashed: true,
                values: c.osr.clone(),
            },
        ];
        h.push_str(&line_chart(
            &format!("budget-{i}"),
            &format!("{} ({} episodes)", c.family, c.episodes),
            &b.budgets,
            &series,
            "step budget",
        ));
    }
    h.push_str(
        "</div><table class=\"grid\" id=\"budget-table\"><thead><tr><th>Family</th><th>rate</th>",
    );
    for x in &b.budgets {
        let _ = write!(h, "<th>{x}</th>");
    }
    h.push_str("</tr></thead><tbody>");
    for c in &b.curves {
        for (name, vals) in [("SR", &c.sr), ("OSR", &c.osr)] {
            let _ = write!(h, "<tr><td>{}</td><td>{name}</td>", escape(&c.family));
            for v in vals {
                let _ = write!(h, "<td>{}</td>", pct(*v));
            }
            h.push_str("</tr>");
        }
    }
    let _ = write!(
        h,
        "</tbody></table><p class=\"caption\">The table's definitions at every budget B: the episode ends after min(B, steps) steps; SR needs its STOP within B steps and the final geodesic distance strictly below the success distance; OSR counts any position up to then, the start included. The last column is the step cap and equals the table above; OSR &ge; SR everywhere. Goal distances rebuilt with the run's own oracle for {} of {} episodes",
        b.exact, b.total
    );
    if b.exact < b.total {
        h.push_str(" (the others count their recorded outcome from their last step on: exact at the cap, a lower bound on OSR before it; see the notes)");
    }
    h.push_str(".</p></section>\n");
}

fn episodes(h: &mut String, d: &EvalData, viewers: &Viewers) {
    h.push_str("<section><h2>Episodes</h2>\n<p class=\"caption\">Click a column header to sort (again to reverse); ties keep the episode order.</p><table class=\"grid sortable episodes\" id=\"episodes\"><thead><tr><th>episode</th><th>family</th><th>success</th><th>failure</th><th>steps</th><th>SPL</th><th>NE (m)</th><th>viewer</th></tr></thead><tbody>");
    for (i, r) in d.records.iter().enumerate() {
        let m = r.metrics();
        let cat = r.category();
        let link = if viewers.get(&r.episode_id).copied().unwrap_or(false) {
            format!(
                "<a href=\"episodes/{}/viewer.html\">viewer</a>",
                escape(&url_segment(&crate::eval::episode_folder_name(
                    &r.episode_id
                )))
            )
        } else {
            "no event log".into()
        };
        let (yes, class) = if m.success {
            ("yes", "yes")
        } else {
            ("no", "no")
        };
        let _ = write!(
            h,
            "<tr data-i=\"{i}\"><td>{}</td><td>{}</td><td class=\"{class}\">{yes}</td><td data-sort=\"{}\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{link}</td></tr>",
            escape(&r.episode_id),
            escape(&r.family),
            escape(cat.as_str()),
            escape(cat.label()),
            m.steps,
            pct(m.spl),
            metres(m.ne),
        );
    }
    h.push_str("</tbody></table></section>\n");
}
