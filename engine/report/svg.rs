//! Inline SVG charts for the evaluation report; every label goes through `escape`.

use std::fmt::Write;

use super::html::escape;

pub const PALETTE: [&str; 6] = [
    "#1e6ee6", "#dc143c", "#1e8c46", "#f08c00", "#8c3cbe", "#505a64",
];

/// Horizontal bar chart of counts, one bar per label, sorted as given.
pub fn bar_chart(items: &[(String, usize)]) -> String {
    let row_h = 26;
    let label_w = 230;
    let bar_w = 420;
    let h = items.len().max(1) * row_h + 10;
    let max = items.iter().map(|(_, n)| *n).max().unwrap_or(0).max(1);
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<svg class="chart" xmlns="http://www.w3.org/2000/svg" width="{}" height="{h}" role="img">"#,
        label_w + bar_w + 60
    );
    for (i, (label, n)) in items.iter().enumerate() {
        let y = i * row_h + 5;
        let w = (*n as f64 / max as f64 * bar_w as f64).round();
        let color = PALETTE[i % PALETTE.len()];
        let _ = write!(
            s,
            r#"<text x="{}" y="{}" text-anchor="end" font-size="13">{}</text><rect x="{}" y="{}" width="{w}" height="{}" fill="{color}"/><text x="{}" y="{}" font-size="13">{n}</text>"#,
            label_w - 8,
            y + 17,
            escape(label),
            label_w,
            y + 3,
            row_h - 8,
            label_w as f64 + w + 6.0,
            y + 17,
        );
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

/// Line chart of rates in [0, 1] over the given x values (step budgets).
pub fn line_chart(xs: &[u64], series: &[Series], x_label: &str) -> String {
    let (w, h) = (640.0, 300.0);
    let (l, r, t, b) = (50.0, 170.0, 12.0, 40.0);
    let pw = w - l - r;
    let ph = h - t - b;
    let xmin = xs.first().copied().unwrap_or(0) as f64;
    let xmax = xs.last().copied().unwrap_or(1) as f64;
    let xspan = (xmax - xmin).max(1.0);
    let px = |x: f64| l + (x - xmin) / xspan * pw;
    let py = |y: f64| t + (1.0 - y.clamp(0.0, 1.0)) * ph;
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<svg class="chart" xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" role="img">"#
    );
    for k in 0..=4 {
        let y = f64::from(k) / 4.0;
        let _ = write!(
            s,
            r##"<line x1="{l}" x2="{}" y1="{y0}" y2="{y0}" stroke="#e0e3e8"/><text x="{}" y="{}" text-anchor="end" font-size="11">{:.0}%</text>"##,
            l + pw,
            l - 6.0,
            py(y) + 4.0,
            y * 100.0,
            y0 = py(y),
        );
    }
    let tick_every = (xs.len() / 8).max(1);
    for (i, x) in xs.iter().enumerate() {
        if i % tick_every == 0 || i + 1 == xs.len() {
            let _ = write!(
                s,
                r#"<text x="{}" y="{}" text-anchor="middle" font-size="11">{x}</text>"#,
                px(*x as f64),
                t + ph + 16.0
            );
        }
    }
    let _ = write!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle" font-size="12">{}</text>"#,
        l + pw / 2.0,
        h - 6.0,
        escape(x_label)
    );
    let _ = write!(
        s,
        r##"<rect x="{l}" y="{t}" width="{pw}" height="{ph}" fill="none" stroke="#a0a6b0"/>"##
    );
    for (i, se) in series.iter().enumerate() {
        let pts: Vec<String> = xs
            .iter()
            .zip(&se.values)
            .filter(|(_, v)| v.is_finite())
            .map(|(x, v)| format!("{:.1},{:.1}", px(*x as f64), py(*v)))
            .collect();
        let dash = if se.dashed {
            r#" stroke-dasharray="6 4""#
        } else {
            ""
        };
        let _ = write!(
            s,
            r#"<polyline fill="none" stroke="{}" stroke-width="2"{dash} points="{}"/>"#,
            se.color,
            pts.join(" ")
        );
        let ly = t + 10.0 + i as f64 * 18.0;
        let _ = write!(
            s,
            r#"<line x1="{}" x2="{}" y1="{ly}" y2="{ly}" stroke="{}" stroke-width="2"{dash}/><text x="{}" y="{}" font-size="12">{}</text>"#,
            l + pw + 10.0,
            l + pw + 34.0,
            se.color,
            l + pw + 40.0,
            ly + 4.0,
            escape(&se.name),
        );
    }
    s.push_str("</svg>");
    s
}
