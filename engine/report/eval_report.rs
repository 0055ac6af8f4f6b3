//! The evaluation report: one static HTML page per eval directory with the per-family
//! table, the failure taxonomy, SR/OSR against the step budget and links to every
//! episode's viewer. No script at all: everything is rendered here and escaped.

use std::fmt::Write;
use std::path::{Path, PathBuf};

use serde_json::Value;

use super::ReportError;
use super::eval_stats::{Episode, TABLE_KEYS, budget_curve, budgets, family_rows, taxonomy};
use super::html::escape;
use super::run_folder::read_json_opt;
use super::svg::{PALETTE, Series, bar_chart, line_chart};
use super::viewer::write_episode_viewer;

/// Write `<eval_dir>/report.html` and return its path. Episodes that have an event
/// log but no `viewer.html` yet get one, so that every link works.
pub fn write_eval_report(eval_dir: &Path) -> Result<PathBuf, ReportError> {
    let ep_dir = eval_dir.join("episodes");
    let mut notes = Vec::new();
    let summary = read_json_opt(&eval_dir.join("summary.json"), "summary.json")?;
    if summary.is_none() {
        notes.push(
            "summary.json is missing; the table below is computed from the episodes".to_string(),
        );
    }
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(&ep_dir)
        .map_err(|cause| ReportError::Read {
            what: "episodes folder",
            path: ep_dir.clone(),
            cause,
        })?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    let mut episodes = Vec::new();
    let mut links = Vec::new();
    for dir in &dirs {
        let id = dir
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let viewer = ensure_viewer(dir, &mut notes);
        match read_json_opt(&dir.join("metrics.json"), "episode metrics") {
            Ok(Some(m)) => {
                let kind = m
                    .get("task_kind")
                    .and_then(Value::as_str)
                    .unwrap_or("unknown")
                    .to_string();
                episodes.push(Episode {
                    id: id.clone(),
                    task_kind: kind,
                    metrics: m,
                });
            }
            Ok(None) => notes.push(format!(
                "episode {id}: no metrics.json (unfinished?); left out of the numbers"
            )),
            Err(e) => notes.push(format!("episode {id}: {e}; left out of the numbers")),
        }
        links.push((id, viewer));
    }
    let page = render(eval_dir, summary.as_ref(), &episodes, &links, &notes);
    let out = eval_dir.join("report.html");
    std::fs::write(&out, page).map_err(|cause| ReportError::Write {
        what: "evaluation report",
        path: out.clone(),
        cause,
    })?;
    Ok(out)
}

fn ensure_viewer(dir: &Path, notes: &mut Vec<String>) -> bool {
    if dir.join("viewer.html").is_file() {
        return true;
    }
    if !dir.join("events.jsonl").is_file() {
        return false;
    }
    match write_episode_viewer(dir) {
        Ok(_) => true,
        Err(e) => {
            notes.push(format!("viewer not written: {e}"));
            false
        }
    }
}

/// Percent-encode one path segment for an href.
fn url_segment(s: &str) -> String {
    s.bytes()
        .map(|b| match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'_' | b'.' | b'~' => {
                (b as char).to_string()
            }
            _ => format!("%{b:02X}"),
        })
        .collect()
}

fn cell(v: Option<f64>, pct: bool) -> String {
    match v {
        Some(x) if pct => format!("{:.1}", x * 100.0),
        Some(x) => format!("{x:.2}"),
        None => "-".into(),
    }
}

fn render(
    eval_dir: &Path,
    summary: Option<&Value>,
    eps: &[Episode],
    links: &[(String, bool)],
    notes: &[String],
) -> String {
    let mut h = String::new();
    let name = eval_dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let _ = write!(
        h,
        concat!(
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">",
            "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'\">",
            "<title>HarnessVLN evaluation {0}</title><style>{1}</style></head><body>\n<h1>Evaluation {0}</h1>\n"
        ),
        escape(&name),
        CSS
    );
    if !notes.is_empty() {
        h.push_str("<ul class=\"notes\" id=\"notes\">");
        for n in notes {
            let _ = write!(h, "<li>{}</li>", escape(n));
        }
        h.push_str("</ul>\n");
    }
    if let Some(Value::Object(s)) = summary {
        h.push_str("<h2>Run</h2><table class=\"kv\" id=\"summary\">");
        for (k, v) in s {
            let shown = match v {
                Value::Object(_) | Value::Array(_) => {
                    let t = v.to_string();
                    if t.len() > 300 {
                        format!("{}...", t.chars().take(300).collect::<String>())
                    } else {
                        t
                    }
                }
                Value::String(s) => s.clone(),
                other => other.to_string(),
            };
            let _ = write!(
                h,
                "<tr><th>{}</th><td>{}</td></tr>",
                escape(k),
                escape(&shown)
            );
        }
        h.push_str("</table>\n");
    }

    h.push_str("<h2>Results per task family</h2>\n<table class=\"grid\" id=\"families\"><tr><th>family</th><th>N</th>");
    for (label, _) in TABLE_KEYS {
        let _ = write!(h, "<th>{label}</th>");
    }
    h.push_str("<th>Gap = OSR - SR</th></tr>");
    for r in family_rows(eps) {
        let _ = write!(h, "<tr><td>{}</td><td>{}</td>", escape(&r.family), r.n);
        for ((label, _), v) in TABLE_KEYS.iter().zip(&r.values) {
            let pct = !matches!(*label, "NE");
            let _ = write!(h, "<td>{}</td>", cell(*v, pct));
        }
        let _ = write!(h, "<td>{}</td></tr>", cell(r.gap, true));
    }
    h.push_str("</table><p class=\"caption\">SR, SPL, OSR, nDTW, SDTW and Gap in %; NE in metres. Means skip missing values.</p>\n");

    h.push_str("<h2>Failure taxonomy</h2>\n<div id=\"taxonomy\">");
    h.push_str(&bar_chart(&taxonomy(eps)));
    h.push_str("</div>\n");

    budget_section(&mut h, eps);

    h.push_str("<h2>Episodes</h2>\n<table class=\"grid\" id=\"episodes\"><tr><th>episode</th><th>task</th><th>success</th><th>steps</th><th>NE</th><th>failure</th><th>viewer</th></tr>");
    for (id, has_viewer) in links {
        let e = eps.iter().find(|e| &e.id == id);
        let get = |k: &str| e.and_then(|e| e.num(k));
        let link = if *has_viewer {
            format!(
                "<a href=\"episodes/{}/viewer.html\">viewer</a>",
                escape(&url_segment(id))
            )
        } else {
            "no event log".to_string()
        };
        let _ = write!(
            h,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{link}</td></tr>",
            escape(id),
            escape(e.map(|e| e.task_kind.as_str()).unwrap_or("-")),
            match get("success") {
                Some(v) if v > 0.5 => "yes",
                Some(_) => "no",
                None => "-",
            },
            e.and_then(Episode::steps)
                .map(|s| s.to_string())
                .unwrap_or_else(|| "-".into()),
            cell(get("ne"), false),
            escape(
                &e.map(Episode::failure_category)
                    .unwrap_or_else(|| "-".into())
            ),
        );
    }
    h.push_str("</table>\n</body></html>\n");
    h
}

fn budget_section(h: &mut String, eps: &[Episode]) {
    h.push_str("<h2>SR and OSR against step budget</h2>\n<div id=\"budget\">");
    let bs = budgets(eps);
    let mut families: Vec<&str> = eps.iter().map(|e| e.task_kind.as_str()).collect();
    families.sort_unstable();
    families.dedup();
    let mut series = Vec::new();
    let mut rows = Vec::new();
    for (i, f) in families.iter().enumerate() {
        let list: Vec<&Episode> = eps.iter().filter(|e| e.task_kind == *f).collect();
        let (sr, osr) = budget_curve(&list, &bs);
        let color = PALETTE[i % PALETTE.len()];
        rows.push((f.to_string(), sr.clone(), osr.clone()));
        series.push(Series {
            name: format!("{f} SR"),
            color,
            dashed: false,
            values: sr,
        });
        series.push(Series {
            name: format!("{f} OSR"),
            color,
            dashed: true,
            values: osr,
        });
    }
    h.push_str(&line_chart(&bs, &series, "step budget"));
    h.push_str("</div><table class=\"grid\" id=\"budget-table\"><tr><th>family</th><th>rate</th>");
    for b in &bs {
        let _ = write!(h, "<th>{b}</th>");
    }
    h.push_str("</tr>");
    for (f, sr, osr) in rows {
        for (name, vals) in [("SR", sr), ("OSR", osr)] {
            let _ = write!(h, "<tr><td>{}</td><td>{name}</td>", escape(&f));
            for v in vals {
                let _ = write!(h, "<td>{:.1}</td>", v * 100.0);
            }
            h.push_str("</tr>");
        }
    }
    h.push_str("</table><p class=\"caption\">Success at budget B: the episode succeeded within B steps. OSR at budget B: some position in the first B steps was within the success distance of a goal (Euclidean on the floor plane, so it can exceed the recorded geodesic OSR).</p>\n");
}

const CSS: &str = "body{font:14px/1.4 system-ui,sans-serif;margin:20px;color:#1c2028}\
h2{color:#28468c;font-size:17px;margin-top:24px}\
table.grid{border-collapse:collapse}table.grid th,table.grid td{border:1px solid #d0d4da;padding:3px 8px;text-align:right}\
table.grid td:first-child,table.grid th:first-child{text-align:left}\
table#episodes td{text-align:left}table.kv th{text-align:left;color:#606874;padding-right:12px}.notes{color:#a03010}\
.caption{color:#606874;font-size:12px;max-width:900px}";
