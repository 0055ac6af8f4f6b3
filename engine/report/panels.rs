//! Dashboard panels 1, 2, 5, 6 and 7 (the map and its key are in `map_panel`).

use image::{Rgb, RgbImage};

use super::dashboard_input::{CheckResult, HarnessView, RgbView, RunStatus, TaskView, TodoView};
use super::draw::{Color, blit, fill_rect, resize_bilinear, stroke_rect};
use super::layout::{self, ACCENT, BORDER, INK, MUTED, PAD, Rect, frame};
use super::text::{Style, TextCursor, chars_fitting, draw_line, wrap};

const PASS: Color = Rgb([30, 140, 70]);
const FAIL: Color = Rgb([200, 40, 40]);
const NOT_RUN: Color = Rgb([150, 150, 150]);
const BOX: Color = Rgb([255, 210, 0]);

pub fn run_status(img: &mut RgbImage, r: Rect, s: &RunStatus) {
    fill_rect(img, r.x, r.y, r.w, r.h, layout::PANEL);
    stroke_rect(img, r.x, r.y, r.w, r.h, 1, BORDER);
    fill_rect(img, r.x + 6, r.y + 6, 22, 20, ACCENT);
    draw_line(
        img,
        r.x + 13,
        r.y + 8,
        "1",
        &Style::bold(Rgb([255, 255, 255])),
        1,
    );
    let key = Style::bold(MUTED);
    let val = Style::title(INK);
    let mut x = r.x + 38;
    let y = r.y + 6;
    let fields = [
        ("planner", none_if_empty(&s.planner)),
        ("episode", none_if_empty(&s.episode_id)),
        ("decision", s.decision.to_string()),
        ("step", format!("{}/{}", s.step, s.max_steps)),
    ];
    for (k, v) in fields {
        x += draw_line(img, x, y + 3, k, &key, 12) + 6;
        x += draw_line(img, x, y, &v, &val, 28) + 22;
    }
    // Step budget used, as a bar under the header.
    let bar_x = r.x + 38;
    let bar_w = r.w - 38 - 12;
    fill_rect(img, bar_x, r.y + r.h - 12, bar_w, 6, Rgb([225, 228, 234]));
    if s.max_steps > 0 {
        let frac = (f64::from(s.step) / f64::from(s.max_steps)).clamp(0.0, 1.0);
        fill_rect(
            img,
            bar_x,
            r.y + r.h - 12,
            (bar_w as f64 * frac) as i64,
            6,
            ACCENT,
        );
    }
    // The action has the second row to itself: one line in the large font when it fits,
    // else wrapped onto two lines of the body font (panel 6 has the rest, if any).
    let gx = r.x + r.w - 400;
    let ay = y + 30;
    let ax = r.x + 38 + draw_line(img, r.x + 38, ay + 3, "action", &key, 12) + 6;
    let action = none_if_empty(&s.action);
    let action_w = (r.x + r.w - 12 - ax).max(0);
    if action.chars().count() <= chars_fitting(&val, action_w) {
        draw_line(img, ax, ay, &action, &val, usize::MAX);
    } else {
        let body = Style::body(INK);
        let width = chars_fitting(&body, action_w);
        let lines = wrap(&action, width);
        for (i, line) in lines.iter().take(2).enumerate() {
            let more = i == 1 && lines.len() > 2;
            let text = if more {
                format!("{line}~")
            } else {
                line.clone()
            };
            // The "~" that marks more text may use one cell of the margin.
            draw_line(
                img,
                ax,
                ay - 2 + i as i64 * body.line_h(),
                &text,
                &body,
                width + 1,
            );
        }
    }
    let gd = match s.goal_distance_m {
        Some(d) if d.is_finite() => format!("{d:.2} m"),
        _ => "n/a".to_string(),
    };
    let w = draw_line(img, gx, y + 3, "goal dist.", &key, 12) + 6;
    let w2 = draw_line(img, gx + w, y, &gd, &val, 12) + 8;
    draw_line(
        img,
        gx + w + w2,
        y + 3,
        "(evaluator diagnostic)",
        &Style::body(MUTED),
        24,
    );
}

fn none_if_empty(s: &str) -> String {
    if s.trim().is_empty() {
        "-".to_string()
    } else {
        s.to_string()
    }
}

pub fn rgb(img: &mut RgbImage, r: Rect, v: &RgbView) {
    frame(img, r, 2, "RGB observation");
    let b = r.body();
    let expected = u64::from(v.width) * u64::from(v.height) * 3;
    let src = if v.width == 0 || v.height == 0 {
        Err("no RGB observation yet".to_string())
    } else if v.rgb.len() as u64 != expected {
        Err(format!(
            "frame data has {} bytes, expected {}x{}x3",
            v.rgb.len(),
            v.width,
            v.height
        ))
    } else {
        Ok(())
    };
    match src {
        Ok(()) => {}
        Err(msg) => {
            fill_rect(img, b.x, b.y, b.w, b.h, Rgb([40, 40, 44]));
            draw_line(
                img,
                b.x + 12,
                b.y + 12,
                &msg,
                &Style::body(Rgb([230, 230, 230])),
                chars_fitting(&Style::body(INK), b.w - 24),
            );
            return;
        }
    }
    // Fit inside the body keeping the aspect ratio.
    let scale = (b.w as f64 / f64::from(v.width)).min(b.h as f64 / f64::from(v.height));
    let dw = ((f64::from(v.width) * scale).round() as u32).max(1);
    let dh = ((f64::from(v.height) * scale).round() as u32).max(1);
    let scaled = resize_bilinear(&v.rgb, v.width, v.height, dw, dh);
    let ox = b.x + (b.w - i64::from(dw)) / 2;
    let oy = b.y + (b.h - i64::from(dh)) / 2;
    fill_rect(img, b.x, b.y, b.w, b.h, Rgb([20, 20, 22]));
    blit(img, &scaled, ox, oy);
    if let Some([x1, y1, x2, y2]) = v.box_px
        && [x1, y1, x2, y2].iter().all(|c| c.is_finite())
    {
        let (bx1, bx2) = (x1.min(x2).max(0.0), x1.max(x2).min(f64::from(v.width)));
        let (by1, by2) = (y1.min(y2).max(0.0), y1.max(y2).min(f64::from(v.height)));
        if bx2 > bx1 && by2 > by1 {
            let px = |u: f64| ox + (u * scale).round() as i64;
            let py = |u: f64| oy + (u * scale).round() as i64;
            let (rx, ry) = (px(bx1), py(by1));
            let (rw, rh) = ((px(bx2) - rx).max(3), (py(by2) - ry).max(3));
            stroke_rect(img, rx, ry, rw, rh, 3, BOX);
            let label = if v.box_label.is_empty() {
                "grounding box"
            } else {
                v.box_label.as_str()
            };
            let s = Style::bold(INK);
            let n = chars_fitting(&s, b.w - 8).min(label.chars().count() + 1);
            let ly = if ry - 20 >= b.y { ry - 20 } else { ry + 3 };
            fill_rect(img, rx, ly, n as i64 * s.char_w() + 6, 18, BOX);
            draw_line(img, rx + 3, ly + 1, label, &s, n);
        }
    }
}

pub fn harness(img: &mut RgbImage, r: Rect, h: &HarnessView) {
    frame(img, r, 5, "Harness state");
    let b = r.body();
    let mut c = TextCursor::new(b.x, b.y, b.w, b.y + b.h);
    let key = Style::bold(INK);
    let body = Style::body(INK);
    let muted = Style::body(MUTED);
    c.line(img, "decision", &key);
    c.para(img, &none_if_empty(&h.decision), &body, 16, 4);
    c.gap(4);
    c.line(img, "validation", &key);
    c.para(img, &none_if_empty(&h.validation), &body, 16, 2);
    c.gap(4);
    c.line(img, "stop checks", &key);
    if h.stop_checks.is_empty() {
        c.line(img, "  not requested this step", &muted);
    }
    for check in &h.stop_checks {
        if c.remaining() < 2 * body.line_h() {
            break;
        }
        let (label, color) = match check.result {
            CheckResult::Pass => ("PASS", PASS),
            CheckResult::Fail => ("FAIL", FAIL),
            CheckResult::NotRun => ("----", NOT_RUN),
        };
        fill_rect(img, c.x, c.y + 1, 44, body.line_h() - 2, color);
        draw_line(
            img,
            c.x + 6,
            c.y,
            label,
            &Style::bold(Rgb([255, 255, 255])),
            4,
        );
        let name_w = 13;
        draw_line(img, c.x + 52, c.y, &check.name, &Style::bold(INK), name_w);
        let vx = c.x + 52 + (name_w as i64 + 1) * body.char_w();
        draw_line(
            img,
            vx,
            c.y,
            &check.value,
            &body,
            chars_fitting(&body, c.x + c.width - vx),
        );
        c.gap(body.line_h() + 2);
    }
    c.gap(4);
    c.line(img, "ST graph", &key);
    c.para(
        img,
        &format!(
            "places {}   entities {}   edges {}   failure annotations {}",
            h.places, h.entities, h.edges, h.failure_annotations
        ),
        &body,
        16,
        2,
    );
    c.gap(4);
    c.line(img, "executor", &key);
    c.para(
        img,
        &format!(
            "actions {}   replans {}   collisions {}",
            h.executor_actions, h.executor_replans, h.executor_collisions
        ),
        &body,
        16,
        2,
    );
}

pub fn task(img: &mut RgbImage, r: Rect, t: &TaskView) {
    frame(img, r, 6, "Task and action");
    let b = r.body();
    let mut c = TextCursor::new(b.x, b.y, b.w, b.y + b.h);
    let key = Style::bold(INK);
    let kind = if t.kind.is_empty() {
        "task".to_string()
    } else {
        format!("task ({})", t.kind)
    };
    c.line(img, &kind, &key);
    let label = match t.kind.as_str() {
        "objectnav" => format!("target category: {}", none_if_empty(&t.text)),
        _ => none_if_empty(&t.text),
    };
    // Leave room for the action below even when the instruction is long.
    let lines_left = ((c.remaining() / key.line_h()) - 5).max(1) as usize;
    c.para(img, &label, &Style::body(INK), 0, lines_left);
    c.gap(8);
    c.line(img, "current action", &key);
    // Wrapped onto every line the panel has left: an action is never cut short.
    let action = Style::body(ACCENT);
    let lines = (c.remaining() / action.line_h()).max(1) as usize;
    c.para(img, &none_if_empty(&t.action), &action, 16, lines);
}

/// Colour of a TODO status; unknown statuses are grey.
pub fn status_color(status: &str) -> Color {
    match status.to_ascii_lowercase().as_str() {
        "active" | "in_progress" | "running" => Rgb([30, 100, 210]),
        "completed" | "done" | "complete" => PASS,
        "failed" | "abandoned" => FAIL,
        "blocked" | "skipped" | "revised" => Rgb([220, 130, 20]),
        _ => NOT_RUN,
    }
}

pub fn todos(img: &mut RgbImage, r: Rect, todos: &[TodoView]) {
    frame(img, r, 7, "TODO memory");
    let b = r.body();
    let mut c = TextCursor::new(b.x, b.y, b.w, b.y + b.h);
    let body = Style::body(INK);
    if todos.is_empty() {
        c.line(img, "no subgoals yet", &Style::body(MUTED));
        return;
    }
    let chip_w = 11 * body.char_w();
    for (i, t) in todos.iter().enumerate() {
        // Keep a line for the "N more" note unless this is the last item.
        let needed = if i + 1 == todos.len() { 2 } else { 4 } * body.line_h();
        if c.remaining() < needed {
            let more = format!("... {} more", todos.len() - i);
            draw_line(
                img,
                c.x,
                c.y,
                &more,
                &Style::body(MUTED),
                chars_fitting(&body, c.width),
            );
            break;
        }
        let color = status_color(&t.status);
        fill_rect(img, c.x, c.y + 1, chip_w, body.line_h() - 2, color);
        let status = if t.status.is_empty() {
            "?"
        } else {
            t.status.as_str()
        };
        draw_line(
            img,
            c.x + 4,
            c.y,
            status,
            &Style::bold(Rgb([255, 255, 255])),
            10,
        );
        let id_x = c.x + chip_w + 6;
        let idw = draw_line(img, id_x, c.y, &t.id, &Style::bold(INK), 10);
        let mut sub = TextCursor::new(
            id_x + idw + 8,
            c.y,
            c.x + c.width - (id_x + idw + 8),
            c.bottom,
        );
        sub.para(img, &none_if_empty(&t.text), &body, 0, 3);
        c.y = sub.y.max(c.y + body.line_h());
        let ev = if t.evidence_ids.is_empty() {
            "evidence: none".to_string()
        } else {
            format!("evidence: {}", t.evidence_ids.join(", "))
        };
        let mut sub = TextCursor::new(id_x, c.y, c.x + c.width - id_x, c.bottom);
        sub.para(img, &ev, &Style::body(MUTED), 16, 2);
        c.y = sub.y;
        c.gap(PAD / 2);
    }
}
