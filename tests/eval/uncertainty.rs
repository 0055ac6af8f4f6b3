//! The statistics behind the eval tables' intervals and `compare`'s paired test, against
//! values computed with scipy (`binomtest(k, n).proportion_ci(method="wilson")`,
//! `binomtest(min(b, c), b + c, 0.5).pvalue`) and against what a bootstrap must do.

use std::time::Instant;

use harnessvln::eval::uncertainty::{
    BOOTSTRAP_RESAMPLES, Interval, Pair, RowIntervals, bootstrap_mean, mcnemar_exact, paired_test,
    wilson,
};
use harnessvln::score::metrics::EpisodeMetrics;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn wilson_matches_scipy() {
    for (k, n, lo, hi) in [
        (93, 100, 0.8625048526092649, 0.9656807389327273),
        (1, 2, 0.09453120573423074, 0.9054687942657693),
        (3, 4, 0.30064184258240184, 0.9544127391902995),
        (0, 10, 0.0, 0.27753279986288926),
        (10, 10, 0.7224672001371109, 1.0),
    ] {
        let i = wilson(k, n);
        assert!(
            close(i.lo, lo, 1e-12) && close(i.hi, hi, 1e-12),
            "{k}/{n}: {i:?}"
        );
    }
    // No episodes: no interval (the tables print `-`), and never a panic.
    assert!(!wilson(0, 0).is_defined());
    assert!(!wilson(3, 2).is_defined());
}

#[test]
fn mcnemar_exact_matches_the_binomial_test() {
    // 2 (C(9,0) + C(9,1)) / 2^9 = 20 / 512.
    assert_eq!(mcnemar_exact(1, 8), 0.0390625);
    assert_eq!(mcnemar_exact(8, 1), 0.0390625);
    assert_eq!(mcnemar_exact(0, 0), 1.0);
    assert_eq!(mcnemar_exact(5, 5), 1.0);
    assert!(close(mcnemar_exact(0, 20), 1.9073486328125e-06, 1e-18));
    assert!(close(mcnemar_exact(480, 520), 0.2174482932041415, 1e-12));
    assert!(close(
        mcnemar_exact(4000, 4200),
        0.027972423571324654,
        1e-12
    ));
    // Far past where 2^n and C(n, k) overflow an f64: still a probability.
    assert_eq!(mcnemar_exact(100_000, 100_000), 1.0);
    let tiny = mcnemar_exact(0, 5000);
    assert!((0.0..1e-300).contains(&tiny), "{tiny}");
}

fn shuffled(v: &[f64]) -> Vec<f64> {
    // A fixed permutation: reversed, then odd positions first.
    let r: Vec<f64> = v.iter().rev().copied().collect();
    r.iter()
        .skip(1)
        .step_by(2)
        .chain(r.iter().step_by(2))
        .copied()
        .collect()
}

#[test]
fn bootstrap_is_deterministic_and_holds_the_mean() {
    let v: Vec<f64> = (0..40).map(|i| ((i * 37) % 11) as f64 / 10.0).collect();
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    let i = bootstrap_mean(v.iter().copied());
    assert!(i.contains(mean) && i.lo < i.hi, "{i:?} vs {mean}");
    // Same values, same interval, to the bit; episode order does not matter.
    assert_eq!(bootstrap_mean(v.iter().copied()), i);
    assert_eq!(bootstrap_mean(shuffled(&v)), i);
    // Non-finite values are skipped, as the means skip them.
    let with_nan = v.iter().copied().chain([f64::NAN, f64::INFINITY]);
    assert_eq!(bootstrap_mean(with_nan), i);
    assert!(!bootstrap_mean([f64::NAN]).is_defined());
    assert!(!bootstrap_mean([]).is_defined());
    assert_eq!(bootstrap_mean([0.7; 5]), Interval { lo: 0.7, hi: 0.7 });
}

#[test]
fn bootstrap_of_a_proportion_is_close_to_the_normal_interval() {
    // 93 of 100: p +- 1.96 sqrt(p (1 - p) / n) = [0.880, 0.980]; the percentile
    // bootstrap's ends fall within a point of it (they are multiples of 0.01).
    let v: Vec<f64> = (0..100).map(|i| if i < 93 { 1.0 } else { 0.0 }).collect();
    let i = bootstrap_mean(v);
    let half = 1.959964 * (0.93_f64 * 0.07 / 100.0).sqrt();
    assert!(close(i.lo, 0.93 - half, 0.011), "{i:?}");
    assert!(close(i.hi, 0.93 + half, 0.011), "{i:?}");
}

fn suite_of(n: usize) -> Vec<EpisodeMetrics> {
    (0..n)
        .map(|k| {
            let x = ((k * 7919) % 101) as f64 / 100.0;
            EpisodeMetrics {
                episode_id: format!("e{k:03}"),
                path_length: 8.0 + x,
                ne: 3.0 * x,
                oracle_ne: 2.0 * x,
                success: x < 0.9,
                oracle_success: x < 0.95,
                spl: 1.0 - x,
                steps: 100,
                ndtw: 0.5 + x / 2.0,
                sdtw: 0.4 * x,
            }
        })
        .collect()
}

#[test]
fn bootstrap_of_a_100_episode_suite_is_cheap() {
    let episodes = suite_of(100);
    let start = Instant::now();
    let row = RowIntervals::of(&episodes);
    let took = start.elapsed();
    // Four bootstraps of BOOTSTRAP_RESAMPLES x 100 draws each: a few milliseconds in a
    // release build; a second is a generous bound for a loaded machine.
    assert!(took.as_secs_f64() < 1.0, "{took:?}");
    let mean_spl = episodes.iter().map(|e| e.spl).sum::<f64>() / 100.0;
    assert!(row.spl.contains(mean_spl), "{:?}", row.spl);
    assert_eq!(RowIntervals::of(&episodes), row);
    assert_eq!(BOOTSTRAP_RESAMPLES, 2000);
}

fn pair(id: &str, a: f64, b: f64) -> Pair<'_> {
    Pair {
        episode_id: id,
        a_success: a,
        b_success: b,
        a_spl: 0.5 * a,
        b_spl: 0.5 * b,
    }
}

#[test]
fn paired_test_counts_discordant_pairs_and_brackets_the_differences() {
    let ids: Vec<String> = (0..11).map(|k| format!("e{k}")).collect();
    // One episode only A solves, eight only B solves, one both; e10's success is null.
    let mut pairs = vec![pair(&ids[0], 1.0, 0.0), pair(&ids[1], 1.0, 1.0)];
    pairs.extend((2..10).map(|k| pair(&ids[k], 0.0, 1.0)));
    pairs.push(pair(&ids[10], f64::NAN, 1.0));
    let t = paired_test(pairs);
    assert_eq!(t.paired, 10);
    assert_eq!(t.success_not_recorded, vec!["e10".to_string()]);
    let m = &t.mcnemar;
    assert_eq!((m.a_only, m.b_only, m.both, m.neither), (1, 8, 1, 0));
    assert_eq!(m.p_value, 0.0390625);
    // Differences: eight +1, one -1, one 0.
    assert!(close(t.sr_difference, 0.7, 1e-12));
    assert!(close(t.spl_difference, 0.35, 1e-12));
    let (sr, spl) = (t.sr_difference_ci95, t.spl_difference_ci95);
    assert!(sr.contains(0.7) && sr.lo > 0.0 && sr.hi <= 1.0, "{sr:?}");
    assert!(close(spl.lo, 0.5 * sr.lo, 1e-12) && close(spl.hi, 0.5 * sr.hi, 1e-12));
    // Nothing paired: no evidence either way, no interval.
    let none = paired_test(Vec::new());
    assert_eq!(none.paired, 0);
    assert_eq!(none.mcnemar.p_value, 1.0);
    assert!(!none.sr_difference_ci95.is_defined());
}
