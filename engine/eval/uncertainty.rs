//! 95 % intervals and the paired test behind the eval tables and `compare`: Wilson score
//! intervals for proportions (SR, OSR), percentile bootstrap intervals for per-episode
//! means (SPL, NE, nDTW, SDTW, and paired differences), and the exact McNemar test on
//! paired success flags.
//!
//! The bootstrap is deterministic so tables are reproducible byte for byte: every interval
//! draws [`BOOTSTRAP_RESAMPLES`] resamples from a PCG-64 generator seeded with
//! [`BOOTSTRAP_SEED`], over the finite values sorted ascending, so the interval depends on
//! the multiset of values only (not on episode order, shard merges or episode ids).

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use serde::Serialize;

/// The two-sided 95 % standard normal quantile, Φ⁻¹(0.975).
pub const Z95: f64 = 1.959_963_984_540_054;
/// Resamples per bootstrap interval: 2000 keeps a 100-episode table at a few milliseconds
/// (see `bootstrap_of_a_100_episode_suite_is_cheap` in tests/eval/uncertainty.rs).
pub const BOOTSTRAP_RESAMPLES: usize = 2000;
/// The generator's seed for every bootstrap interval.
pub const BOOTSTRAP_SEED: u64 = 26;

/// A closed interval; both ends NaN (null in JSON) when it is not defined (no episodes).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Interval {
    pub lo: f64,
    pub hi: f64,
}

impl Interval {
    pub const UNDEFINED: Interval = Interval {
        lo: f64::NAN,
        hi: f64::NAN,
    };

    pub fn is_defined(&self) -> bool {
        self.lo.is_finite() && self.hi.is_finite()
    }

    pub fn contains(&self, v: f64) -> bool {
        self.lo <= v && v <= self.hi
    }
}

/// The Wilson score interval of `successes` out of `n` at 95 %; undefined for n = 0.
pub fn wilson(successes: usize, n: usize) -> Interval {
    if n == 0 || successes > n {
        return Interval::UNDEFINED;
    }
    let (k, n) = (successes as f64, n as f64);
    let p = k / n;
    let z2 = Z95 * Z95;
    let denom = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denom;
    let half = Z95 * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / denom;
    // Clamped: at p = 0 or 1 rounding can step a hair outside [0, 1].
    Interval {
        lo: (centre - half).max(0.0),
        hi: (centre + half).min(1.0),
    }
}

/// The `q` quantile of ascending `sorted` by linear interpolation between order statistics
/// (the default of numpy and R, type 7).
fn quantile(sorted: &[f64], q: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * q;
    let (i, frac) = (h.floor() as usize, h - h.floor());
    match sorted.get(i + 1) {
        Some(next) => sorted[i] + frac * (next - sorted[i]),
        None => sorted[i],
    }
}

/// The 95 % percentile bootstrap interval of the mean of the finite `values` (non-finite
/// ones are skipped, as the tables' means skip them); undefined when none is finite.
pub fn bootstrap_mean(values: impl IntoIterator<Item = f64>) -> Interval {
    let mut v: Vec<f64> = values.into_iter().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return Interval::UNDEFINED;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let mut rng = Pcg64::seed_from_u64(BOOTSTRAP_SEED);
    let mut means: Vec<f64> = (0..BOOTSTRAP_RESAMPLES)
        .map(|_| (0..n).map(|_| v[rng.random_range(0..n)]).sum::<f64>() / n as f64)
        .collect();
    means.sort_by(f64::total_cmp);
    Interval {
        lo: quantile(&means, 0.025),
        hi: quantile(&means, 0.975),
    }
}

/// The paired bootstrap interval of mean(b) - mean(a) over pairs where both are finite:
/// resampling episodes jointly is resampling their differences.
pub fn paired_bootstrap_difference(pairs: impl IntoIterator<Item = (f64, f64)>) -> Interval {
    bootstrap_mean(
        pairs
            .into_iter()
            .filter(|(a, b)| a.is_finite() && b.is_finite())
            .map(|(a, b)| b - a),
    )
}

/// The exact two-sided McNemar p-value for `b` and `c` discordant pairs: the binomial test
/// of min(b, c) against Binomial(b + c, 1/2), p = min(1, 2 P(X <= min(b, c))). The sum of
/// C(n, i) is kept as `sum * 2^exp` and rescaled by exact powers of two, so small cases are
/// exact (b = 1, c = 8 gives 20/512) and hundreds of thousands of pairs neither overflow
/// nor turn into NaN.
pub fn mcnemar_exact(b: usize, c: usize) -> f64 {
    const CHUNK: i32 = 500;
    let big = 2f64.powi(CHUNK);
    let (n, k) = (b + c, b.min(c));
    let (mut term, mut sum) = (1.0_f64, 1.0_f64);
    let mut exp = -(n as i64);
    for i in 1..=k {
        // C(n, i) = C(n, i - 1) (n - i + 1) / i
        term = term * (n - i + 1) as f64 / i as f64;
        sum += term;
        if sum > big {
            (term, sum, exp) = (term / big, sum / big, exp + i64::from(CHUNK));
        }
    }
    // sum * 2^exp <= 1, so exp <= 0: scale down in steps a double can represent.
    let mut p = 2.0 * sum;
    while exp < 0 && p > 0.0 {
        let step = exp.max(-i64::from(CHUNK));
        p *= 2f64.powi(step as i32);
        exp -= step;
    }
    p.min(1.0)
}

/// The 95 % intervals of one table row: proportions in [0, 1], NE in metres.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RowIntervals {
    /// Wilson.
    pub success: Interval,
    pub oracle_success: Interval,
    /// Percentile bootstrap over episodes.
    pub spl: Interval,
    pub ne: Interval,
    pub ndtw: Interval,
    pub sdtw: Interval,
}

impl RowIntervals {
    pub fn of(episodes: &[crate::score::metrics::EpisodeMetrics]) -> RowIntervals {
        let n = episodes.len();
        let count = |f: fn(&crate::score::metrics::EpisodeMetrics) -> bool| {
            episodes.iter().filter(|e| f(e)).count()
        };
        RowIntervals {
            success: wilson(count(|e| e.success), n),
            oracle_success: wilson(count(|e| e.oracle_success), n),
            spl: bootstrap_mean(episodes.iter().map(|e| e.spl)),
            ne: bootstrap_mean(episodes.iter().map(|e| e.ne)),
            ndtw: bootstrap_mean(episodes.iter().map(|e| e.ndtw)),
            sdtw: bootstrap_mean(episodes.iter().map(|e| e.sdtw)),
        }
    }
}

/// How the intervals were computed, for summary.json and the table captions.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Method {
    pub level: f64,
    pub proportions: &'static str,
    pub means: &'static str,
    pub resamples: usize,
    pub seed: u64,
}

pub const METHOD: Method = Method {
    level: 0.95,
    proportions: "Wilson score interval",
    means: "percentile bootstrap over episodes (PCG-64, linear-interpolated percentiles)",
    resamples: BOOTSTRAP_RESAMPLES,
    seed: BOOTSTRAP_SEED,
};

/// The exact McNemar test on paired success flags.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct McNemar {
    /// Episodes A solved and B did not.
    pub a_only: usize,
    /// Episodes B solved and A did not.
    pub b_only: usize,
    pub both: usize,
    pub neither: usize,
    pub p_value: f64,
}

/// One matched episode's numbers in both runs.
pub struct Pair<'a> {
    pub episode_id: &'a str,
    pub a_success: f64,
    pub b_success: f64,
    pub a_spl: f64,
    pub b_spl: f64,
}

/// The paired statistics of two evaluations of one suite, over episodes matched by id.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PairedTest {
    /// Matched episodes whose success both runs recorded: the test's sample.
    pub paired: usize,
    /// Matched episodes left out: success not recorded (null or not 0/1) in a run.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub success_not_recorded: Vec<String>,
    pub mcnemar: McNemar,
    /// mean(B - A) over the paired episodes, and its paired bootstrap 95 % interval.
    pub sr_difference: f64,
    pub sr_difference_ci95: Interval,
    /// Over paired episodes whose SPL both runs recorded.
    pub spl_difference: f64,
    pub spl_difference_ci95: Interval,
    pub resamples: usize,
    pub seed: u64,
}

fn flag(v: f64) -> Option<bool> {
    (v == 0.0 || v == 1.0).then_some(v == 1.0)
}

fn mean_difference(pairs: &[(f64, f64)]) -> f64 {
    let d: Vec<f64> = pairs
        .iter()
        .filter(|(a, b)| a.is_finite() && b.is_finite())
        .map(|(a, b)| b - a)
        .collect();
    if d.is_empty() {
        f64::NAN
    } else {
        d.iter().sum::<f64>() / d.len() as f64
    }
}

pub fn paired_test<'a>(pairs: impl IntoIterator<Item = Pair<'a>>) -> PairedTest {
    let mut not_recorded = Vec::new();
    let (mut success, mut spl) = (Vec::new(), Vec::new());
    let mut m = McNemar {
        a_only: 0,
        b_only: 0,
        both: 0,
        neither: 0,
        p_value: f64::NAN,
    };
    for p in pairs {
        let (Some(a), Some(b)) = (flag(p.a_success), flag(p.b_success)) else {
            not_recorded.push(p.episode_id.to_string());
            continue;
        };
        match (a, b) {
            (true, false) => m.a_only += 1,
            (false, true) => m.b_only += 1,
            (true, true) => m.both += 1,
            (false, false) => m.neither += 1,
        }
        success.push((f64::from(u8::from(a)), f64::from(u8::from(b))));
        spl.push((p.a_spl, p.b_spl));
    }
    m.p_value = mcnemar_exact(m.a_only, m.b_only);
    PairedTest {
        paired: success.len(),
        success_not_recorded: not_recorded,
        mcnemar: m,
        sr_difference: mean_difference(&success),
        sr_difference_ci95: paired_bootstrap_difference(success.iter().copied()),
        spl_difference: mean_difference(&spl),
        spl_difference_ci95: paired_bootstrap_difference(spl.iter().copied()),
        resamples: BOOTSTRAP_RESAMPLES,
        seed: BOOTSTRAP_SEED,
    }
}
