//! summary.json of an evaluation: the keys of `harnessvln metrics` (`num_episodes`, `mean`,
//! `skipped`, `episodes`) plus per-family sections, failure taxonomy counts, the share of steps
//! spent on observation rotations, where the wall time went, and provenance. Every mean and
//! sum skips non-finite values (NaN-safe); NaN serialises as JSON null. Each row's 95 %
//! intervals (`ci95`) come from `uncertainty`, the method under `ci95_method`.

use std::collections::BTreeMap;

use serde::Serialize;
use serde_json::Value;

use super::provenance::Provenance;
use super::record::EpisodeRecord;
use super::uncertainty::{METHOD, Method, RowIntervals};
use crate::planner::{PriceTable, Usage, UsageReport};
use crate::scenario::ProtocolName;
use crate::score::metrics::{EpisodeMetrics, MeanMetrics, Summary, summarize};
use crate::score::protocol::{ProtocolRule, rule};

/// Means of one scoring protocol's numbers over the episodes scored by it (NaN-safe).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ProtocolMeans {
    pub num_episodes: usize,
    pub success: f64,
    pub spl: f64,
    pub oracle_success: f64,
    pub ne: f64,
}

/// A protocol's parameters (what it counts as success) with its means over all episodes.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ProtocolSummary {
    /// The rule's parameters; null for a name this build does not know.
    pub rule: Option<ProtocolRule>,
    #[serde(flatten)]
    pub mean: ProtocolMeans,
}

fn mean_of(values: impl Iterator<Item = f64>) -> f64 {
    let (sum, n) = finite_sum(values);
    if n == 0 { f64::NAN } else { sum / n as f64 }
}

/// Per protocol name, the means over the records that carry it.
pub fn protocol_means<'a>(
    records: impl Iterator<Item = &'a EpisodeRecord> + Clone,
) -> BTreeMap<String, ProtocolMeans> {
    let mut names: Vec<String> = records.clone().flat_map(|r| r.protocol_names()).collect();
    names.sort();
    names.dedup();
    names
        .into_iter()
        .map(|name| {
            let scored: Vec<Value> = records
                .clone()
                .filter_map(|r| r.protocol(&name).cloned())
                .collect();
            let get = |key: &str| mean_of(scored.iter().map(|m| super::lenient::num(m, key)));
            let means = ProtocolMeans {
                num_episodes: scored.len(),
                success: get("success"),
                spl: get("spl"),
                oracle_success: get("oracle_success"),
                ne: get("ne"),
            };
            (name, means)
        })
        .collect()
}

#[derive(Debug, Clone, Serialize)]
pub struct FamilySummary {
    pub num_episodes: usize,
    pub mean: MeanMetrics,
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub skipped: BTreeMap<String, usize>,
    /// OSR - SR: episodes that reached the goal but did not stop there.
    pub gap: f64,
    pub failures: BTreeMap<String, usize>,
    /// Means per benchmark scoring protocol, for episodes scored by one.
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub protocols: BTreeMap<String, ProtocolMeans>,
    /// 95 % intervals of SR, OSR, SPL, NE, nDTW and SDTW.
    pub ci95: RowIntervals,
}

/// Observation rotations over all environment steps, pooled over episodes (paper appendix
/// "Step budget and observation overhead").
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct RotationShare {
    pub rotation_steps: f64,
    pub steps: f64,
    pub share_pct: f64,
    /// Episodes that reported rotation_steps.
    pub episodes: usize,
}

/// Wall time split, summed over episodes (seconds) and as shares of the total.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct TimingSplit {
    pub render_s: f64,
    /// Python tool time other than rendering.
    pub python_s: f64,
    pub planner_s: f64,
    pub harness_s: f64,
    pub total_s: f64,
    pub render_pct: f64,
    pub python_pct: f64,
    pub planner_pct: f64,
    pub harness_pct: f64,
    pub episodes: usize,
    /// Mean frames rendered per episode, by kind (episodes that reported them).
    pub frames_per_episode: FramesPerEpisode,
    /// Episodes by the renderer that drew their observation frames.
    pub renderers: BTreeMap<String, usize>,
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FramesPerEpisode {
    /// Full RGB + depth + segmentation frames.
    pub observation: f64,
    /// Reduced depth frames for the occupancy map.
    pub map_depth: f64,
    pub episodes: usize,
}

#[derive(Debug, Clone, Serialize)]
pub struct EvalSummary {
    #[serde(flatten)]
    pub summary: Summary,
    pub episodes: Vec<EpisodeMetrics>,
    pub families: BTreeMap<String, FamilySummary>,
    pub failures: BTreeMap<String, usize>,
    pub rotation: RotationShare,
    pub timing: TimingSplit,
    /// Every benchmark scoring protocol the episodes were scored by: its name, parameters and
    /// means. Absent when no episode names one.
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub protocols: BTreeMap<String, ProtocolSummary>,
    /// Stop requests, rejections by reason, verifier calls, backtracks, stop precision.
    pub stops: super::stops::StopsSummary,
    /// What the planner's calls used and cost; absent when no episode made or replayed one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub usage: Option<EvalUsage>,
    /// 95 % intervals over all episodes.
    pub ci95: RowIntervals,
    pub ci95_method: Method,
    pub provenance: Provenance,
}

/// One episode's planner usage and cost.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct EpisodeUsage {
    pub episode_id: String,
    #[serde(flatten)]
    pub usage: Usage,
    pub replayed_calls: u64,
    /// Calls answered from the evaluation `--reuse` named.
    #[serde(skip_serializing_if = "is_zero")]
    pub reused_calls: u64,
    /// None when the calls' models have no price.
    pub cost_usd: Option<f64>,
}

fn is_zero(n: &u64) -> bool {
    *n == 0
}

/// The planner usage of an evaluation: totals (the sum of the episodes', which are the
/// sums of their calls'), per role and model, per episode, and the money at the price
/// table of the provenance.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct EvalUsage {
    #[serde(flatten)]
    pub total: UsageReport,
    /// Episodes that reported usage.
    pub num_episodes: usize,
    /// USD; 0 when every call was replayed; None without prices for the models used.
    pub cost_usd: Option<f64>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub unpriced_models: Vec<String>,
    /// Every call was answered from recordings: nothing was sent, nothing is owed.
    pub replay_only: bool,
    /// With `--reuse`: what the reused calls cost when recorded, at the price table (None
    /// without prices for their models).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub saved_usd: Option<f64>,
    pub episodes: Vec<EpisodeUsage>,
}

/// The cost of `u` at `prices`: 0 without network calls, None when calls have no price.
pub fn usage_cost(u: &UsageReport, prices: Option<&PriceTable>) -> (Option<f64>, Vec<String>) {
    if u.total.calls == 0 {
        return (Some(0.0), Vec::new());
    }
    match prices {
        Some(p) => {
            let c = p.cost(u);
            let usd = c.unpriced_models.is_empty().then_some(c.usd);
            (usd, c.unpriced_models)
        }
        None => (None, Vec::new()),
    }
}

pub fn eval_usage(records: &[EpisodeRecord], prices: Option<&PriceTable>) -> Option<EvalUsage> {
    let mut total = UsageReport::default();
    let mut episodes = Vec::new();
    for r in records {
        let Some(u) = r.usage() else { continue };
        total.add(&u);
        episodes.push(EpisodeUsage {
            episode_id: r.episode_id.clone(),
            cost_usd: usage_cost(&u, prices).0,
            usage: u.total,
            replayed_calls: u.replayed_calls,
            reused_calls: u.reused_calls,
        });
    }
    if episodes.is_empty() || total.is_empty() {
        return None;
    }
    let (cost_usd, unpriced_models) = usage_cost(&total, prices);
    let saved_usd = if total.reused_calls == 0 {
        None
    } else {
        usage_cost(&total.reused_report(), prices).0
    };
    Some(EvalUsage {
        num_episodes: episodes.len(),
        replay_only: total.total.calls == 0 && total.reused_calls == 0,
        saved_usd,
        total,
        cost_usd,
        unpriced_models,
        episodes,
    })
}

fn finite_sum(values: impl Iterator<Item = f64>) -> (f64, usize) {
    values
        .filter(|v| v.is_finite())
        .fold((0.0, 0), |(s, n), v| (s + v, n + 1))
}

fn pct(part: f64, whole: f64) -> f64 {
    if whole > 0.0 {
        100.0 * part / whole
    } else {
        f64::NAN
    }
}

pub fn failure_counts<'a>(
    records: impl Iterator<Item = &'a EpisodeRecord>,
) -> BTreeMap<String, usize> {
    let mut counts = BTreeMap::new();
    for r in records {
        *counts.entry(r.failure_category.clone()).or_insert(0) += 1;
    }
    counts
}

pub fn rotation_share(records: &[EpisodeRecord]) -> RotationShare {
    let both: Vec<(f64, f64)> = records
        .iter()
        .map(|r| (r.rotation_steps(), r.steps()))
        .filter(|(a, b)| a.is_finite() && b.is_finite())
        .collect();
    // Folded from +0.0: an empty f64 `sum()` is -0.0, which would print as "-0".
    let rotation_steps = both.iter().fold(0.0, |s, x| s + x.0);
    let steps = both.iter().fold(0.0, |s, x| s + x.1);
    RotationShare {
        rotation_steps,
        steps,
        share_pct: pct(rotation_steps, steps),
        episodes: both.len(),
    }
}

pub fn timing_split(records: &[EpisodeRecord]) -> TimingSplit {
    let with: Vec<&EpisodeRecord> = records
        .iter()
        .filter(|r| r.timing("total_s").is_finite())
        .collect();
    let sum = |k: &str| finite_sum(with.iter().map(|r| r.timing(k))).0;
    let (render_s, python_s, planner_s, harness_s, total_s) = (
        sum("render_s"),
        sum("python_s"),
        sum("planner_s"),
        sum("harness_s"),
        sum("total_s"),
    );
    let frames: Vec<(f64, f64)> = with
        .iter()
        .map(|r| (r.frames("observation"), r.frames("map_depth")))
        .filter(|(o, n)| o.is_finite() && n.is_finite())
        .collect();
    let mean = |f: fn(&(f64, f64)) -> f64| {
        if frames.is_empty() {
            f64::NAN
        } else {
            frames.iter().map(f).sum::<f64>() / frames.len() as f64
        }
    };
    let mut renderers = BTreeMap::new();
    for r in &with {
        if let Some(name) = r.renderer() {
            *renderers.entry(name).or_insert(0) += 1;
        }
    }
    TimingSplit {
        render_s,
        python_s,
        planner_s,
        harness_s,
        total_s,
        render_pct: pct(render_s, total_s),
        python_pct: pct(python_s, total_s),
        planner_pct: pct(planner_s, total_s),
        harness_pct: pct(harness_s, total_s),
        episodes: with.len(),
        frames_per_episode: FramesPerEpisode {
            observation: mean(|f| f.0),
            map_depth: mean(|f| f.1),
            episodes: frames.len(),
        },
        renderers,
    }
}

fn family_summary(records: &[&EpisodeRecord]) -> FamilySummary {
    let metrics: Vec<EpisodeMetrics> = records.iter().map(|r| r.metrics()).collect();
    let s = summarize(&metrics);
    FamilySummary {
        num_episodes: s.num_episodes,
        gap: s.mean.oracle_success - s.mean.success,
        mean: s.mean,
        skipped: s.skipped,
        failures: failure_counts(records.iter().copied()),
        protocols: protocol_means(records.iter().copied()),
        ci95: RowIntervals::of(&metrics),
    }
}

impl EvalSummary {
    pub fn build(records: &[EpisodeRecord], provenance: Provenance) -> EvalSummary {
        let episodes: Vec<EpisodeMetrics> = records.iter().map(EpisodeRecord::metrics).collect();
        let mut by_family: BTreeMap<&str, Vec<&EpisodeRecord>> = BTreeMap::new();
        for r in records {
            by_family.entry(r.family.as_str()).or_default().push(r);
        }
        EvalSummary {
            summary: summarize(&episodes),
            ci95: RowIntervals::of(&episodes),
            ci95_method: METHOD,
            episodes,
            families: by_family
                .iter()
                .map(|(k, v)| (k.to_string(), family_summary(v)))
                .collect(),
            failures: failure_counts(records.iter()),
            rotation: rotation_share(records),
            timing: timing_split(records),
            stops: super::stops::stops_summary(records),
            protocols: protocol_means(records.iter())
                .into_iter()
                .map(|(name, mean)| {
                    let known: Option<ProtocolName> =
                        serde_json::from_value(Value::String(name.clone())).ok();
                    let rule = known.map(rule);
                    (name, ProtocolSummary { rule, mean })
                })
                .collect(),
            usage: eval_usage(records, provenance.prices.as_ref()),
            provenance,
        }
    }

    /// The all-episodes row in the shape of a family.
    pub fn overall(&self) -> FamilySummary {
        FamilySummary {
            num_episodes: self.summary.num_episodes,
            mean: self.summary.mean.clone(),
            skipped: self.summary.skipped.clone(),
            gap: self.summary.mean.oracle_success - self.summary.mean.success,
            failures: self.failures.clone(),
            protocols: self
                .protocols
                .iter()
                .map(|(k, v)| (k.clone(), v.mean.clone()))
                .collect(),
            ci95: self.ci95.clone(),
        }
    }
}
