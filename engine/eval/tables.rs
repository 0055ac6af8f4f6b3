//! Markdown and CSV tables of an evaluation (SR, SPL, OSR, NE, nDTW, SDTW and Gap = OSR - SR
//! per task family; percentages with one decimal), the failure taxonomy, and the cumulative
//! ablation table shaped like the paper's Table 3, and each row's 95 % intervals. Pure
//! functions of the summary, so the same inputs give byte-identical tables.

use std::collections::BTreeSet;

use super::summary::{EvalSummary, FamilySummary};
use super::taxonomy::{ALL, Category};
use super::uncertainty::{Interval, METHOD};

/// `40.0`; not-a-number (no episode defined it) prints as `-` in Markdown and empty in CSV.
fn pct(v: f64, nan: &str) -> String {
    if v.is_finite() {
        format!("{:.1}", 100.0 * v)
    } else {
        nan.to_string()
    }
}

fn metres(v: f64, nan: &str) -> String {
    if v.is_finite() {
        format!("{v:.2}")
    } else {
        nan.to_string()
    }
}

fn cells(f: &FamilySummary, nan: &str) -> [String; 8] {
    let m = &f.mean;
    [
        f.num_episodes.to_string(),
        pct(m.success, nan),
        pct(m.spl, nan),
        pct(m.oracle_success, nan),
        metres(m.ne, nan),
        pct(m.ndtw, nan),
        pct(m.sdtw, nan),
        pct(f.gap, nan),
    ]
}

/// `[86.3, 96.6]` from `show` of each end; `nan` where the interval is not defined.
fn interval(i: &Interval, show: Show, nan: &str) -> String {
    if i.is_defined() {
        format!("[{}, {}]", show(i.lo, nan), show(i.hi, nan))
    } else {
        nan.to_string()
    }
}

/// How a number prints (`pct`, `metres`), with the text for not-a-number.
type Show = fn(f64, &str) -> String;

/// SR, SPL, OSR, NE, nDTW, SDTW intervals in the first table's order and units.
fn interval_cells(f: &FamilySummary) -> [(&Interval, Show); 6] {
    let c = &f.ci95;
    [
        (&c.success, pct),
        (&c.spl, pct),
        (&c.oracle_success, pct),
        (&c.ne, metres),
        (&c.ndtw, pct),
        (&c.sdtw, pct),
    ]
}

/// The first table's rows again, each number's 95 % interval in its place.
fn interval_table(s: &EvalSummary) -> String {
    let mut t = String::from(
        "\n| Family | Episodes | SR 95% | SPL 95% | OSR 95% | NE (m) 95% | nDTW 95% | SDTW 95% |\n",
    );
    t.push_str("|---|---:|---:|---:|---:|---:|---:|---:|\n");
    for (name, f) in rows(s) {
        t.push_str(&format!(
            "| {name} | {} | {} |\n",
            f.num_episodes,
            interval_texts(&f, "-").join(" | ")
        ));
    }
    t.push_str(&format!("\n{}\n", interval_caption()));
    t
}

/// A row's SR, SPL, OSR, NE, nDTW, SDTW intervals as `[lo, hi]`, `nan` where undefined.
pub fn interval_texts(f: &FamilySummary, nan: &str) -> Vec<String> {
    interval_cells(f)
        .iter()
        .map(|(i, show)| interval(i, *show, nan))
        .collect()
}

/// How the intervals were computed, in one sentence.
pub fn interval_caption() -> String {
    format!(
        "95 % intervals: SR and OSR by the {}; SPL, NE, nDTW and SDTW by the {}, {} resamples, seed {}.",
        METHOD.proportions, METHOD.means, METHOD.resamples, METHOD.seed
    )
}

fn rows(s: &EvalSummary) -> Vec<(String, FamilySummary)> {
    let mut out: Vec<(String, FamilySummary)> = s
        .families
        .iter()
        .map(|(k, v)| (k.clone(), v.clone()))
        .collect();
    out.push(("all".to_string(), s.overall()));
    out
}

fn categories(s: &EvalSummary) -> Vec<Category> {
    let mut cats: Vec<Category> = ALL.to_vec();
    let extra: BTreeSet<Category> = s
        .failures
        .keys()
        .map(|k| Category::parse(k))
        .filter(|c| !ALL.contains(c))
        .collect();
    cats.extend(extra);
    cats
}

/// Protocol names present anywhere in the summary, sorted.
fn protocol_names(s: &EvalSummary) -> Vec<String> {
    s.protocols.keys().cloned().collect()
}

/// The benchmark protocols side by side: per family, SR and SPL under each rule the family
/// was scored by (`-` where it was not).
fn protocol_table(s: &EvalSummary) -> String {
    let names = protocol_names(s);
    if names.is_empty() {
        return String::new();
    }
    let mut t = String::from("\n| Family | Episodes |");
    for n in &names {
        t.push_str(&format!(" SR {n} | SPL {n} |"));
    }
    t.push_str("\n|---|---:|");
    t.push_str(&"---:|---:|".repeat(names.len()));
    t.push('\n');
    for (family, f) in rows(s) {
        if f.protocols.is_empty() {
            continue;
        }
        t.push_str(&format!("| {family} | {} |", f.num_episodes));
        for n in &names {
            match f.protocols.get(n) {
                Some(p) => t.push_str(&format!(" {} | {} |", pct(p.success, "-"), pct(p.spl, "-"))),
                None => t.push_str(" - | - |"),
            }
        }
        t.push('\n');
    }
    t.push_str("\nScoring protocols (summary.json `protocols` has each rule's parameters): ");
    t.push_str(
        &names
            .iter()
            .map(|n| {
                let d = s.protocols[n]
                    .rule
                    .as_ref()
                    .map_or("unknown rule", |r| r.description);
                format!("`{n}`: {d}")
            })
            .collect::<Vec<_>>()
            .join("; "),
    );
    t.push_str(". SR and SPL in %; the first table's SR, SPL, OSR and NE follow each episode's first protocol.\n");
    t
}

pub fn markdown(s: &EvalSummary) -> String {
    let mut t =
        String::from("| Family | Episodes | SR | SPL | OSR | NE (m) | nDTW | SDTW | Gap |\n");
    t.push_str("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (name, f) in rows(s) {
        t.push_str(&format!("| {name} | {} |\n", cells(&f, "-").join(" | ")));
    }
    t.push_str("\nSR, SPL, OSR, nDTW, SDTW and Gap = OSR - SR in %; NE in metres; `-` = not defined for the family.\n");
    t.push_str(&interval_table(s));
    let cats = categories(s);
    t.push_str("\n| Family | ");
    t.push_str(
        &cats
            .iter()
            .map(Category::label)
            .collect::<Vec<_>>()
            .join(" | "),
    );
    t.push_str(" |\n|---|");
    t.push_str(&"---:|".repeat(cats.len()));
    t.push('\n');
    for (name, f) in rows(s) {
        let counts: Vec<String> = cats
            .iter()
            .map(|c| f.failures.get(c.as_str()).copied().unwrap_or(0).to_string())
            .collect();
        t.push_str(&format!("| {name} | {} |\n", counts.join(" | ")));
    }
    let r = &s.rotation;
    if r.steps > 0.0 && r.share_pct.is_finite() {
        t.push_str(&format!(
            "\nObservation rotations: {} of {} steps ({:.2}%).\n",
            r.rotation_steps, r.steps, r.share_pct
        ));
    } else {
        t.push_str("\nObservation rotations: no steps recorded.\n");
    }
    t.push_str(&protocol_table(s));
    if let Some(u) = &s.usage {
        t.push('\n');
        t.push_str(&usage_line(u));
        t.push('\n');
    }
    t
}

/// `$0.0123`: cents and a little below them, so small runs do not all show as $0.00.
pub fn usd(v: f64) -> String {
    format!("${v:.4}")
}

/// The planner's calls, tokens and cost in one sentence.
pub fn usage_line(u: &super::summary::EvalUsage) -> String {
    let t = &u.total.total;
    if u.replay_only {
        return format!(
            "Planner: {} calls replayed from recordings, no request sent; cost {} (replay).",
            u.total.replayed_calls,
            usd(0.0)
        );
    }
    let cost = match u.cost_usd {
        Some(c) => format!("cost {}", usd(c)),
        None if !u.unpriced_models.is_empty() => {
            format!(
                "cost unknown (no price for {})",
                u.unpriced_models.join(", ")
            )
        }
        None => "cost not priced (--price-in/--price-out or --prices)".to_string(),
    };
    // Only where the provider reports its prompt cache.
    let cached = if t.cached_tokens > 0 {
        format!(" ({:.0}% cached)", t.cached_share * 100.0)
    } else {
        String::new()
    };
    format!(
        "Planner: {} calls ({} retries, {} failed), {} tokens in{cached}, {} tokens out, {:.1} s in calls; {cost}.",
        t.calls, t.retries, t.failed_calls, t.prompt_tokens, t.completion_tokens, t.wall_s
    )
}

pub fn csv(s: &EvalSummary) -> String {
    let cats = categories(s);
    let protocols = protocol_names(s);
    let mut t = String::from("family,episodes,sr,spl,osr,ne_m,ndtw,sdtw,gap");
    for c in &cats {
        t.push(',');
        t.push_str(c.as_str());
    }
    for m in ["sr", "spl", "osr", "ne_m", "ndtw", "sdtw"] {
        t.push_str(&format!(",{m}_lo95,{m}_hi95"));
    }
    for p in &protocols {
        t.push_str(&format!(",sr_{p},spl_{p}"));
    }
    t.push('\n');
    for (name, f) in rows(s) {
        let mut line = vec![name.clone()];
        line.extend(cells(&f, ""));
        line.extend(
            cats.iter()
                .map(|c| f.failures.get(c.as_str()).copied().unwrap_or(0).to_string()),
        );
        for (i, show) in interval_cells(&f) {
            let defined = i.is_defined();
            line.push(if defined {
                show(i.lo, "")
            } else {
                String::new()
            });
            line.push(if defined {
                show(i.hi, "")
            } else {
                String::new()
            });
        }
        for p in &protocols {
            let m = f.protocols.get(p);
            line.push(m.map_or(String::new(), |m| pct(m.success, "")));
            line.push(m.map_or(String::new(), |m| pct(m.spl, "")));
        }
        t.push_str(&line.join(","));
        t.push('\n');
    }
    t
}

/// One ablation variant: its switches and its evaluation summary.
pub struct AblationRow<'a> {
    pub memory: bool,
    pub graph: bool,
    pub stop: bool,
    pub summary: &'a EvalSummary,
}

fn mark(b: bool) -> &'static str {
    if b { "✓" } else { "✗" }
}

fn families_of(rows: &[AblationRow<'_>]) -> Vec<String> {
    let set: BTreeSet<String> = rows
        .iter()
        .flat_map(|r| r.summary.families.keys().cloned())
        .collect();
    set.into_iter().collect()
}

/// Paper Table 3: Mem. Graph Stop | SR SPL OSR per task family, with the episode counts.
pub fn ablation_markdown(rows: &[AblationRow<'_>]) -> String {
    let fams = families_of(rows);
    let count = |f: &str| {
        rows.first()
            .and_then(|r| r.summary.families.get(f))
            .map_or(0, |s| s.num_episodes)
    };
    let mut t = String::from("| Mem. | Graph | Stop |");
    for f in &fams {
        t.push_str(&format!(" {f} SR | {f} SPL | {f} OSR |"));
    }
    t.push_str("\n|:---:|:---:|:---:|");
    t.push_str(&"---:|".repeat(3 * fams.len()));
    t.push('\n');
    for r in rows {
        t.push_str(&format!(
            "| {} | {} | {} |",
            mark(r.memory),
            mark(r.graph),
            mark(r.stop)
        ));
        for f in &fams {
            match r.summary.families.get(f) {
                Some(s) => t.push_str(&format!(
                    " {} | {} | {} |",
                    pct(s.mean.success, "-"),
                    pct(s.mean.spl, "-"),
                    pct(s.mean.oracle_success, "-")
                )),
                None => t.push_str(" - | - | - |"),
            }
        }
        t.push('\n');
    }
    t.push_str("\nEpisodes per family: ");
    t.push_str(
        &fams
            .iter()
            .map(|f| format!("{f} {}", count(f)))
            .collect::<Vec<_>>()
            .join(", "),
    );
    t.push_str(". SR, SPL, OSR in %.\n");
    t
}

pub fn ablation_csv(rows: &[AblationRow<'_>]) -> String {
    let fams = families_of(rows);
    let mut t = String::from("memory,graph,stop,family,episodes,sr,spl,osr\n");
    for r in rows {
        for f in &fams {
            if let Some(s) = r.summary.families.get(f) {
                t.push_str(&format!(
                    "{},{},{},{f},{},{},{},{}\n",
                    r.memory,
                    r.graph,
                    r.stop,
                    s.num_episodes,
                    pct(s.mean.success, ""),
                    pct(s.mean.spl, ""),
                    pct(s.mean.oracle_success, "")
                ));
            }
        }
    }
    t
}
