//! Command-line flags shared by several subcommands, declared once.

use clap::builder::PossibleValue;
use clap::{Args, ValueEnum};

use crate::eval::RunOverrides;
use crate::planner::{Price, PriceTable};
use crate::scenario::{DetectorKind, Furniture, PerceptionProfile, PlannerKind};
use crate::state::Renderer;

/// Per-episode overrides of the scenario: harness switches, perception, step cap, seed
/// (`run` applies them to one episode, `eval` to every episode of a suite).
#[derive(Args, Clone, Debug, Default)]
pub struct EpisodeFlags {
    /// Event memory on | off.
    #[arg(long, value_parser = parse_on_off)]
    pub memory: Option<bool>,
    /// ST graph on | off.
    #[arg(long, value_parser = parse_on_off)]
    pub graph: Option<bool>,
    /// Stop validation on | off.
    #[arg(long, value_parser = parse_on_off)]
    pub stop_validation: Option<bool>,
    /// Perception profile: clean | noisy | hard | calibrated.
    #[arg(long, hide_possible_values = true)]
    pub profile: Option<PerceptionProfile>,
    /// What detects objects: sensor-model (over the segmentation) | nanodet (a real
    /// COCO detector on the pixels).
    #[arg(long)]
    pub detector: Option<DetectorKind>,
    /// Step cap.
    #[arg(long)]
    pub max_steps: Option<u32>,
    /// Seed.
    #[arg(long)]
    pub seed: Option<u64>,
    /// What draws observation frames: auto | tiny | egl (default: the scenario's sim.renderer).
    #[arg(long, value_parser = Renderer::parse)]
    pub renderer: Option<Renderer>,
}

/// Where an LLM planner is reached (`run --planner llm`, `prompt --send`).
#[derive(Args, Clone, Debug, Default)]
pub struct EndpointFlags {
    /// OpenAI-compatible endpoint (default: the scenario's or the run's).
    #[arg(long)]
    pub base_url: Option<String>,
    /// Model name (default: the scenario's or the run's).
    #[arg(long)]
    pub model: Option<String>,
    /// Name of the environment variable holding the API key (never the key itself).
    #[arg(long)]
    pub api_key_env: Option<String>,
    /// A YAML file of planner settings (the keys of a scenario's `planner:` block: per-role
    /// models, response_format, reasoning_effort, ...), over the scenario's own.
    #[arg(long, value_name = "FILE.yaml")]
    pub planner_config: Option<std::path::PathBuf>,
    #[command(flatten)]
    pub limits: LlmLimitFlags,
}

/// How long an LLM planner is waited for before the episode ends as `planner_unavailable`
/// (`run`, `eval`, `prompt --send`); absent = the scenario's `planner:` setting.
#[derive(Args, Clone, Debug, Default)]
pub struct LlmLimitFlags {
    /// Seconds one planner call may take, every retry and wait included [default: 60].
    #[arg(long, value_name = "SECONDS", value_parser = parse_seconds)]
    pub llm_timeout: Option<f64>,
    /// Failed planner calls in a row that end the episode as planner_unavailable [default: 3].
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    pub llm_max_failures: Option<u32>,
}

/// Limits on LLM requests shared by every episode worker of an `eval` (with `run`, by every
/// process given the same `--llm-gate` folder).
#[derive(Args, Clone, Debug, Default)]
pub struct LlmRateFlags {
    /// Planner requests in flight at once, over all workers.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    pub llm_concurrency: Option<u32>,
    /// Planner requests started per minute, over all workers.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    pub llm_rpm: Option<u32>,
}

/// What planner tokens cost (`eval`: the cost in summary.json; `run`: the cost and, with
/// `--reuse`, the money saved, in the end-of-run summary).
#[derive(Args, Clone, Debug, Default)]
pub struct PriceFlags {
    /// USD per million input (prompt) tokens, for every model; with --price-out.
    #[arg(long, value_name = "USD", requires = "price_out", value_parser = parse_price)]
    pub price_in: Option<f64>,
    /// USD per million output (completion) tokens, for every model; with --price-in.
    #[arg(long, value_name = "USD", requires = "price_in", value_parser = parse_price)]
    pub price_out: Option<f64>,
    /// USD per million cached prompt tokens (default: --price-in); with --price-in.
    #[arg(long, value_name = "USD", requires = "price_in", value_parser = parse_price)]
    pub price_cached: Option<f64>,
    /// A YAML price table: `input_usd_per_million`, `output_usd_per_million` and/or
    /// `models: {NAME: {input_usd_per_million, output_usd_per_million}}`.
    #[arg(long, value_name = "FILE", conflicts_with = "price_in")]
    pub prices: Option<std::path::PathBuf>,
}

impl PriceFlags {
    /// The price table the flags give, if any.
    pub fn table(&self) -> Result<Option<PriceTable>, crate::planner::PriceError> {
        if let Some(path) = &self.prices {
            return Ok(Some(PriceTable::load(path)?));
        }
        Ok(self.price_in.zip(self.price_out).map(|(i, o)| {
            PriceTable::flat(Price {
                input_usd_per_million: i,
                output_usd_per_million: o,
                cached_input_usd_per_million: self.price_cached,
            })
        }))
    }
}

/// A price in USD per million tokens: finite, not negative.
fn parse_price(s: &str) -> Result<f64, FlagValueError> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
        _ => Err(FlagValueError::new("USD per million tokens (>= 0)", s)),
    }
}

/// The overrides the flag groups of `run` and `eval` set (`--planner`, `--from` and
/// `--reuse` are each command's own flags).
pub fn run_overrides(
    episode: &EpisodeFlags,
    planner: Option<PlannerKind>,
    endpoint: &EndpointFlags,
    rate: &LlmRateFlags,
    replay_from: Option<&std::path::Path>,
    reuse_from: Option<&std::path::Path>,
) -> RunOverrides {
    RunOverrides {
        memory: episode.memory,
        graph: episode.graph,
        stop_validation: episode.stop_validation,
        profile: episode.profile,
        detector: episode.detector,
        max_steps: episode.max_steps,
        seed: episode.seed,
        renderer: episode.renderer,
        planner,
        base_url: endpoint.base_url.clone(),
        model: endpoint.model.clone(),
        api_key_env: endpoint.api_key_env.clone(),
        planner_config: endpoint.planner_config.clone(),
        llm_timeout_s: endpoint.limits.llm_timeout,
        llm_max_failures: endpoint.limits.llm_max_failures,
        llm_concurrency: rate.llm_concurrency,
        llm_rpm: rate.llm_rpm,
        replay_from: replay_from.map(std::path::Path::to_path_buf),
        reuse_from: reuse_from.map(std::path::Path::to_path_buf),
    }
}

/// `--profile` takes the scenario names of the profiles.
impl ValueEnum for PerceptionProfile {
    fn value_variants<'a>() -> &'a [Self] {
        &[Self::Clean, Self::Noisy, Self::Hard, Self::Calibrated]
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.as_str()))
    }
}

/// `--detector` takes the scenario names of the detectors.
impl ValueEnum for DetectorKind {
    fn value_variants<'a>() -> &'a [Self] {
        &DetectorKind::ALL
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.as_str()))
    }
}

/// `--furniture` takes the scenario names of the furniture choices.
impl ValueEnum for Furniture {
    fn value_variants<'a>() -> &'a [Self] {
        &[Furniture::Primitives, Furniture::Library]
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(match self {
            Furniture::Primitives => "primitives",
            Furniture::Library => "library",
        }))
    }
}

/// `--planner` takes the scenario names of the planner kinds.
impl ValueEnum for PlannerKind {
    fn value_variants<'a>() -> &'a [Self] {
        &PlannerKind::ALL
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.as_str()))
    }
}

/// A flag value of the wrong form or out of range; clap prints it after the flag.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("expected {expected}, got `{got}`")]
pub struct FlagValueError {
    pub expected: &'static str,
    pub got: String,
}

impl FlagValueError {
    pub fn new(expected: &'static str, got: &str) -> Self {
        Self {
            expected,
            got: got.to_string(),
        }
    }
}

/// A positive, finite number of seconds, at most a day.
pub fn parse_seconds(s: &str) -> Result<f64, FlagValueError> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| FlagValueError::new("seconds", s))?;
    if v.is_finite() && v > 0.0 && v <= 86_400.0 {
        Ok(v)
    } else {
        Err(FlagValueError::new("seconds in (0, 86400]", s))
    }
}

pub fn parse_on_off(s: &str) -> Result<bool, FlagValueError> {
    match s {
        "on" | "true" | "1" | "yes" => Ok(true),
        "off" | "false" | "0" | "no" => Ok(false),
        other => Err(FlagValueError::new("on or off", other)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn on_off_words_parse_and_others_are_refused() {
        assert_eq!(parse_on_off("on"), Ok(true));
        assert_eq!(parse_on_off("no"), Ok(false));
        let err = parse_on_off("maybe").unwrap_err().to_string();
        assert_eq!(err, "expected on or off, got `maybe`");
    }

    #[test]
    fn seconds_must_be_positive_and_finite() {
        assert_eq!(parse_seconds("2.5"), Ok(2.5));
        for bad in ["0", "-1", "nan", "inf", "1e9", "soon"] {
            assert!(
                parse_seconds(bad).unwrap_err().to_string().contains(bad),
                "{bad}"
            );
        }
    }
}
