//! `harnessvln report DIR` on an `eval --ablate` folder (`DIR/<variant>/`): `DIR/report.html`
//! with the ablation table of ablation.md (paper Table 3 shape), grouped bar charts of SR, SPL
//! and OSR per family and variant, and a link to each variant's own report (written too).

use std::collections::BTreeSet;
use std::fmt::Write;
use std::path::{Path, PathBuf};

use super::ReportError;
use super::eval_data::{EvalData, is_eval_dir, read_eval};
use super::eval_report::write_eval_report;
use super::html::escape;
use super::page::{kv_table, notes, page, pct, url_segment, write_page};
use super::provenance_view::{self, suite_hash};
use super::svg::{PALETTE, Series, grouped_bars};
use crate::eval::VARIANTS;
use crate::eval::summary::FamilySummary;

/// Whether `dir` holds the variant folders `eval --ablate` writes.
pub fn is_ablation_dir(dir: &Path) -> bool {
    VARIANTS
        .iter()
        .any(|(name, ..)| is_eval_dir(&dir.join(name)))
}

struct Variant {
    name: &'static str,
    switches: [bool; 3],
    data: EvalData,
}

fn mark(b: bool) -> &'static str {
    if b { "✓" } else { "✗" }
}

fn label(v: &Variant) -> String {
    match v.switches {
        [false, false, false] => "base".into(),
        [true, false, false] => "+Mem".into(),
        [true, true, false] => "+Graph".into(),
        [true, true, true] => "+Stop (full)".into(),
        _ => v.name.to_string(),
    }
}

/// The family's summary, `all` being the overall row.
fn family<'a>(d: &'a EvalData, f: &str, all: &'a FamilySummary) -> Option<&'a FamilySummary> {
    if f == "all" {
        Some(all)
    } else {
        d.summary.families.get(f)
    }
}

/// Write `<dir>/report.html` for an ablation folder and each variant's report.
pub fn write_ablation_report(dir: &Path) -> Result<PathBuf, ReportError> {
    let mut variants = Vec::new();
    let mut page_notes = Vec::new();
    for &(name, memory, graph, stop) in VARIANTS {
        let vdir = dir.join(name);
        if !is_eval_dir(&vdir) {
            page_notes.push(format!(
                "variant {name}: no folder {name}/episodes; left out"
            ));
            continue;
        }
        write_eval_report(&vdir)?;
        variants.push(Variant {
            name,
            switches: [memory, graph, stop],
            data: read_eval(&vdir)?,
        });
    }
    let hashes: BTreeSet<Option<String>> = variants
        .iter()
        .map(|v| suite_hash(&v.data.summary.provenance))
        .collect();
    if hashes.len() > 1 {
        page_notes.push(
            "the variants did not run the same scenario files (their suite hashes differ); rows are not comparable"
                .into(),
        );
    }
    let html = page(
        &format!(
            "HarnessVLN ablation {}",
            dir.file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default()
        ),
        &body(dir, &variants, &page_notes),
    );
    let out = dir.join("report.html");
    write_page(&out, "ablation report", &html)?;
    Ok(out)
}

fn body(dir: &Path, variants: &[Variant], page_notes: &[String]) -> String {
    let mut h = String::new();
    let _ = writeln!(
        h,
        "<h1>Ablation {}</h1>",
        escape(
            &dir.file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default()
        )
    );
    h.push_str(&notes(page_notes));
    if let Some(full) = variants.last() {
        // Everything but the switches is shared by the variants; the full harness speaks for them.
        let rows: Vec<(&str, String)> = provenance_view::rows(&full.data)
            .into_iter()
            .filter(|(k, _)| *k != "harness switches" && *k != "forwarded flags")
            .collect();
        h.push_str("<section><h2>Run</h2>");
        h.push_str(&kv_table("provenance", &rows));
        h.push_str("<p class=\"caption\">Cumulative variants as in the paper's Table 3, each run on the same episodes: base (memory, graph and stop validation off), +Mem, +Graph, +Stop (the full harness).</p></section>\n");
    }
    let fams: Vec<String> = variants
        .iter()
        .flat_map(|v| v.data.summary.families.keys().cloned())
        .collect::<BTreeSet<_>>()
        .into_iter()
        .chain(std::iter::once("all".to_string()))
        .collect();
    let overall: Vec<FamilySummary> = variants.iter().map(|v| v.data.summary.overall()).collect();
    table(&mut h, variants, &fams, &overall);
    h.push_str("<section><h2>SR, SPL and OSR per family and variant</h2><div class=\"charts\" id=\"ablation-chart\">");
    type Pick = fn(&FamilySummary) -> f64;
    let metrics: [(&str, Pick); 3] = [
        ("SR", |f| f.mean.success),
        ("SPL", |f| f.mean.spl),
        ("OSR", |f| f.mean.oracle_success),
    ];
    for (metric, pick) in metrics {
        let series: Vec<Series> = variants
            .iter()
            .zip(&overall)
            .enumerate()
            .map(|(i, (v, all))| Series {
                name: label(v),
                color: PALETTE[i % PALETTE.len()],
                dashed: false,
                values: fams
                    .iter()
                    .map(|f| family(&v.data, f, all).map_or(f64::NAN, pick))
                    .collect(),
            })
            .collect();
        h.push_str(&grouped_bars(
            &format!("ablation-{}", metric.to_ascii_lowercase()),
            metric,
            &fams,
            &series,
        ));
    }
    h.push_str("</div></section>\n");
    h
}

fn table(h: &mut String, variants: &[Variant], fams: &[String], overall: &[FamilySummary]) {
    h.push_str("<section><h2>Ablation table</h2>\n<table class=\"grid\" id=\"ablation\"><thead><tr><th rowspan=\"2\">Variant (its report)</th><th rowspan=\"2\">Mem.</th><th rowspan=\"2\">Graph</th><th rowspan=\"2\">Stop</th>");
    for f in fams {
        let _ = write!(h, "<th colspan=\"3\" class=\"group\">{}</th>", escape(f));
    }
    h.push_str("</tr><tr>");
    for _ in fams {
        h.push_str("<th>SR</th><th>SPL</th><th>OSR</th>");
    }
    h.push_str("</tr></thead><tbody>");
    for (v, all) in variants.iter().zip(overall) {
        let [m, g, s] = v.switches;
        let _ = write!(
            h,
            "<tr><td><a href=\"{}/report.html\">{}</a></td><td>{}</td><td>{}</td><td>{}</td>",
            escape(&url_segment(v.name)),
            escape(&label(v)),
            mark(m),
            mark(g),
            mark(s)
        );
        for f in fams {
            match family(&v.data, f, all) {
                Some(x) => {
                    let _ = write!(
                        h,
                        "<td>{}</td><td>{}</td><td>{}</td>",
                        pct(x.mean.success),
                        pct(x.mean.spl),
                        pct(x.mean.oracle_success)
                    );
                }
                None => h.push_str("<td>-</td><td>-</td><td>-</td>"),
            }
        }
        h.push_str("</tr>");
    }
    let counts: Vec<String> = fams
        .iter()
        .filter(|f| *f != "all")
        .map(|f| {
            let n = variants
                .first()
                .and_then(|v| v.data.summary.families.get(f))
                .map_or(0, |s| s.num_episodes);
            format!("{f} {n}")
        })
        .collect();
    let _ = writeln!(
        h,
        "</tbody></table><p class=\"caption\">As in ablation.md, plus the all-episodes columns. Episodes per family: {}. SR, SPL, OSR in %.</p></section>",
        escape(&counts.join(", "))
    );
}
