//! Command-line flags shared by several subcommands, declared once.

use clap::Args;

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
    /// Perception profile: clean | noisy | hard.
    #[arg(long)]
    pub profile: Option<String>,
    /// Step cap.
    #[arg(long)]
    pub max_steps: Option<u32>,
    /// Seed.
    #[arg(long)]
    pub seed: Option<u64>,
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
}

pub fn parse_on_off(s: &str) -> Result<bool, String> {
    match s {
        "on" | "true" | "1" | "yes" => Ok(true),
        "off" | "false" | "0" | "no" => Ok(false),
        other => Err(format!("expected on or off, got `{other}`")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn on_off_words_parse_and_others_are_refused() {
        assert_eq!(parse_on_off("on"), Ok(true));
        assert_eq!(parse_on_off("no"), Ok(false));
        assert!(parse_on_off("maybe").unwrap_err().contains("maybe"));
    }
}
