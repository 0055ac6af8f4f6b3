//! The paired lines of `harnessvln compare` for two evaluations: the sample, the exact
//! McNemar p-value on success and the SR/SPL differences with their 95 % intervals.

use super::uncertainty::{Interval, PairedTest};

/// `+7.0` points of a difference in [-1, 1].
fn points(v: f64) -> String {
    if v.is_finite() {
        format!("{:+.1}", 100.0 * v)
    } else {
        "-".into()
    }
}

fn points_interval(i: &Interval) -> String {
    if i.is_defined() {
        format!("[{}, {}]", points(i.lo), points(i.hi))
    } else {
        "(not defined)".into()
    }
}

/// Four decimals, and two significant digits below a thousandth.
fn p_text(p: f64) -> String {
    if p >= 0.001 {
        format!("{p:.4}")
    } else {
        format!("{p:.1e}")
    }
}

/// The paired lines: sample, McNemar, the two differences with their intervals.
pub fn paired_text(p: &PairedTest, only_in_a: usize, only_in_b: usize) -> String {
    let m = &p.mcnemar;
    let mut t = format!(
        "paired: {} episode(s) matched by id; unpaired: {only_in_a} only in A, {only_in_b} only in B",
        p.paired
    );
    if !p.success_not_recorded.is_empty() {
        t.push_str(&format!(
            "; left out, success not recorded: {}",
            p.success_not_recorded.join(", ")
        ));
    }
    t.push_str(&format!(
        "\nsuccess, exact McNemar: p = {} (A only {}, B only {}, both {}, neither {})\n",
        p_text(m.p_value),
        m.a_only,
        m.b_only,
        m.both,
        m.neither
    ));
    t.push_str(&format!(
        "B - A, paired bootstrap 95% ({} resamples, seed {}): SR {} points {}; SPL {} points {}\n",
        p.resamples,
        p.seed,
        points(p.sr_difference),
        points_interval(&p.sr_difference_ci95),
        points(p.spl_difference),
        points_interval(&p.spl_difference_ci95)
    ));
    t
}
