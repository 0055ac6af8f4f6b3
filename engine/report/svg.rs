//! Inline SVG charts for the evaluation and ablation reports; every label goes through
//! `escape`, every number is drawn from finite values only.

use std::fmt::Write;

use super::html::escape;

pub const PALETTE: [&str; 8] = [
    "#1e6ee6", "#dc143c", "#1e8c46", "#f08c00", "#8c3cbe", "#505a64", "#00a0b4", "#b4823c",
];

fn open(s: &mut String, id: &str, w: f64, h: f64) {
    let _ = write!(
        s,
        r#"<svg class="chart" id="{}" xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" role="img">"#,
        escape(id)
    );
}

fn text(s: &mut String, x: f64, y: f64, anchor: &str, size: u32, label: &str) {
    let _ = write!(
        s,
        r#"<text x="{x:.1}" y="{y:.1}" text-anchor="{anchor}" font-size="{size}">{}</text>"#,
        escape(label)
    );
}

/// One part of a stacked bar.
pub struct Segment {
    pub label: String,
    pub value: f64,
    pub color: &'static str,
}

/// One horizontal bar split into its parts (e.g. where the wall time went), with a key.
pub fn stacked_bar(id: &str, parts: &[Segment], width: f64) -> String {
    let total: f64 = parts
        .iter()
        .map(|p| p.value)
        .filter(|v| v.is_finite() && *v > 0.0)
        .sum();
    let (bar_h, key_h) = (22.0, 20.0);
    let h = bar_h + 8.0 + key_h;
    let mut s = String::new();
    open(&mut s, id, width, h);
    let mut x = 0.0;
    for p in parts {
        if !(p.value.is_finite() && p.value > 0.0 && total > 0.0) {
            continue;
        }
        let w = p.value / total * width;
        let _ = write!(
            s,
            r#"<rect x="{x:.1}" y="0" width="{w:.1}" height="{bar_h}" fill="{}"><title>{}</title></rect>"#,
            p.color,
            escape(&p.label)
        );
        x += w;
    }
    let mut kx = 0.0;
    for p in parts {
        let _ = write!(
            s,
            r#"<rect x="{kx:.1}" y="{}" width="12" height="12" fill="{}"/>"#,
            bar_h + 10.0,
            p.color
        );
        text(&mut s, kx + 16.0, bar_h + 20.5, "start", 12, &p.label);
        kx += 16.0 + 7.0 * p.label.chars().count() as f64 + 18.0;
    }
    s.push_str("</svg>");
    s
}

/// One stacked horizontal bar per row (e.g. a family's failure categories), counts in the
/// segments, one key for the categories.
pub fn stacked_rows(
    id: &str,
    rows: &[(String, Vec<usize>)],
    categories: &[(String, &'static str)],
) -> String {
    let (label_w, bar_w, row_h) = (110.0, 560.0, 26.0);
    let key_rows = categories.len().div_ceil(3) as f64;
    let h = rows.len().max(1) as f64 * row_h + 10.0 + key_rows * 18.0;
    let mut s = String::new();
    open(&mut s, id, label_w + bar_w + 20.0, h);
    for (i, (label, counts)) in rows.iter().enumerate() {
        let y = i as f64 * row_h;
        let total: usize = counts.iter().sum();
        text(&mut s, label_w - 8.0, y + 16.0, "end", 13, label);
        let mut x = label_w;
        for (k, n) in counts.iter().enumerate() {
            if *n == 0 || total == 0 {
                continue;
            }
            let w = *n as f64 / total as f64 * bar_w;
            let (name, color) = categories
                .get(k)
                .map(|(n, c)| (n.as_str(), *c))
                .unwrap_or(("other", PALETTE[5]));
            let _ = write!(
                s,
                r#"<rect x="{x:.1}" y="{:.1}" width="{w:.1}" height="{}" fill="{color}"><title>{}: {n}</title></rect>"#,
                y + 3.0,
                row_h - 8.0,
                escape(name)
            );
            if w >= 18.0 {
                let _ = write!(
                    s,
                    r##"<text x="{:.1}" y="{:.1}" text-anchor="middle" font-size="11" fill="#fff">{n}</text>"##,
                    x + w / 2.0,
                    y + 16.0
                );
            }
            x += w;
        }
    }
    let ky = rows.len() as f64 * row_h + 8.0;
    for (k, (name, color)) in categories.iter().enumerate() {
        let (col, row) = ((k % 3) as f64, (k / 3) as f64);
        let x = label_w + col * 190.0;
        let y = ky + row * 18.0;
        let _ = write!(
            s,
            r#"<rect x="{x:.1}" y="{y:.1}" width="11" height="11" fill="{color}"/>"#
        );
        text(&mut s, x + 15.0, y + 10.0, "start", 11, name);
    }
    s.push_str("</svg>");
    s
}

pub struct Series {
    pub name: String,
    pub color: &'static str,
    pub dashed: bool,
    pub values: Vec<f64>,
}

/// Line chart of rates in [0, 1] over the given x values (step budgets), with a title.
pub fn line_chart(id: &str, title: &str, xs: &[u64], series: &[Series], x_label: &str) -> String {
    let (w, h) = (350.0, 230.0);
    let (l, r, t, b) = (42.0, 12.0, 26.0, 38.0);
    let pw = w - l - r;
    let ph = h - t - b;
    let xmin = 0.0;
    let xmax = xs.last().copied().unwrap_or(1).max(1) as f64;
    let px = |x: f64| l + (x - xmin) / (xmax - xmin) * pw;
    let py = |y: f64| t + (1.0 - y.clamp(0.0, 1.0)) * ph;
    let mut s = String::new();
    open(&mut s, id, w, h);
    text(&mut s, l, 16.0, "start", 13, title);
    for k in 0..=4 {
        let y = f64::from(k) / 4.0;
        let _ = write!(
            s,
            r##"<line x1="{l}" x2="{:.1}" y1="{y0:.1}" y2="{y0:.1}" stroke="#e0e3e8"/>"##,
            l + pw,
            y0 = py(y),
        );
        text(
            &mut s,
            l - 5.0,
            py(y) + 4.0,
            "end",
            10,
            &format!("{:.0}%", y * 100.0),
        );
    }
    let tick_every = xs.len().div_ceil(5).max(1);
    for (i, x) in xs.iter().enumerate() {
        if i % tick_every == tick_every - 1 || i + 1 == xs.len() {
            text(
                &mut s,
                px(*x as f64),
                t + ph + 14.0,
                "middle",
                10,
                &x.to_string(),
            );
        }
    }
    text(&mut s, l + pw / 2.0, h - 8.0, "middle", 11, x_label);
    let _ = write!(
        s,
        r##"<rect x="{l}" y="{t}" width="{pw:.1}" height="{ph:.1}" fill="none" stroke="#a0a6b0"/>"##
    );
    for (i, se) in series.iter().enumerate() {
        // A budget of 0 steps: nothing has happened yet.
        let pts: Vec<String> = std::iter::once((0u64, 0.0))
            .chain(xs.iter().copied().zip(se.values.iter().copied()))
            .filter(|(_, v)| v.is_finite())
            .map(|(x, v)| format!("{:.1},{:.1}", px(x as f64), py(v)))
            .collect();
        let dash = if se.dashed {
            r#" stroke-dasharray="6 4""#
        } else {
            ""
        };
        let _ = write!(
            s,
            r#"<polyline class="series" data-name="{}" fill="none" stroke="{}" stroke-width="2"{dash} points="{}"/>"#,
            escape(&se.name),
            se.color,
            pts.join(" ")
        );
        // The key sits on the title line, right-aligned, clear of the curves.
        let lx = w - r - (series.len() - i) as f64 * 56.0;
        let ly = 12.0;
        let _ = write!(
            s,
            r#"<line x1="{lx:.1}" x2="{:.1}" y1="{ly:.1}" y2="{ly:.1}" stroke="{}" stroke-width="2"{dash}/>"#,
            lx + 18.0,
            se.color,
        );
        text(&mut s, lx + 22.0, ly + 4.0, "start", 11, &se.name);
    }
    s.push_str("</svg>");
    s
}

/// Vertical bars grouped by category (e.g. families), one bar per series (e.g. ablation
/// variants), values in [0, 1] shown as percent.
pub fn grouped_bars(id: &str, title: &str, groups: &[String], series: &[Series]) -> String {
    let bar = 10.0;
    let group_w = bar * series.len().max(1) as f64 + 18.0;
    let (l, t, b) = (40.0, 26.0, 44.0);
    let ph = 170.0;
    let key_w: f64 = series
        .iter()
        .map(|se| 28.0 + 6.5 * se.name.chars().count() as f64)
        .sum();
    let w = (l + group_w * groups.len().max(1) as f64 + 10.0).max(l + key_w);
    let h = t + ph + b;
    let py = |y: f64| t + (1.0 - y.clamp(0.0, 1.0)) * ph;
    let mut s = String::new();
    open(&mut s, id, w, h);
    text(&mut s, l, 16.0, "start", 13, title);
    for k in 0..=4 {
        let y = f64::from(k) / 4.0;
        let _ = write!(
            s,
            r##"<line x1="{l}" x2="{:.1}" y1="{y0:.1}" y2="{y0:.1}" stroke="#e0e3e8"/>"##,
            w - 10.0,
            y0 = py(y)
        );
        text(
            &mut s,
            l - 5.0,
            py(y) + 4.0,
            "end",
            10,
            &format!("{:.0}%", y * 100.0),
        );
    }
    for (g, name) in groups.iter().enumerate() {
        let gx = l + g as f64 * group_w + 9.0;
        for (k, se) in series.iter().enumerate() {
            let Some(v) = se.values.get(g).copied().filter(|v| v.is_finite()) else {
                continue;
            };
            let x = gx + k as f64 * bar;
            // A zero is drawn as a sliver, so it reads as "0", not as "missing".
            let top = py(v).min(py(0.0) - 1.5);
            let _ = write!(
                s,
                r#"<rect class="bar" x="{x:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="{}"><title>{} {}: {:.1}%</title></rect>"#,
                top,
                bar - 2.0,
                py(0.0) - top,
                se.color,
                escape(name),
                escape(&se.name),
                v * 100.0
            );
        }
        text(
            &mut s,
            gx + (group_w - 18.0) / 2.0,
            t + ph + 14.0,
            "middle",
            11,
            name,
        );
    }
    let mut kx = l;
    for se in series {
        let _ = write!(
            s,
            r#"<rect x="{kx:.1}" y="{:.1}" width="11" height="11" fill="{}"/>"#,
            t + ph + 24.0,
            se.color
        );
        text(&mut s, kx + 14.0, t + ph + 34.0, "start", 11, &se.name);
        kx += 14.0 + 6.5 * se.name.chars().count() as f64 + 14.0;
    }
    s.push_str("</svg>");
    s
}
