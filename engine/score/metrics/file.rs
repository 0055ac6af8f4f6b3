//! `harnessvln metrics FILE.json`: episodes in, `{num_episodes, mean, episodes}` out.
//!
//! Input: a JSON list of episodes (or one episode object), each
//! `{episode_id, trajectory: [[x,y,z]...], reference_path?, goal | goals, shortest_path_length,
//! success_distance, stopped, steps?}`. Positions may be `[x, y]` (z = 0). Other keys are
//! allowed and ignored, so a run's `metrics.json` (a superset) can be re-scored as is.
//! With positions only, the goal distance is Euclidean.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Deserializer, Serialize, de};
use serde_json::Value;

use super::{
    EpisodeInput, EpisodeMetrics, MeanMetrics, MetricsParams, Point, Summary, episode_metrics,
    summarize,
};

#[derive(Debug, thiserror::Error)]
pub enum MetricsError {
    #[error("cannot read metrics input {}: {cause}", .path.display())]
    Read {
        path: PathBuf,
        cause: std::io::Error,
    },
    /// Malformed JSON or a field of the wrong type; printed `file:line:col: json.path: message`.
    #[error("{file}:{line}:{column}: {}{message}", if .field.is_empty() { String::new() } else { format!("{}: ", .field) })]
    Parse {
        file: String,
        line: usize,
        column: usize,
        field: String,
        message: String,
    },
    /// Well-formed but unusable (no goal, empty trajectory, duplicate id, ...).
    #[error("{file}: {field}: {message}")]
    Invalid {
        file: String,
        field: String,
        message: String,
    },
    #[error("cannot serialize metrics: {0}")]
    Serialize(serde_json::Error),
}

/// Reads an episode file and returns the metrics report as JSON:
/// exactly `{num_episodes, mean, episodes}` (see [`report_json`]).
pub fn metrics_file_json(path: impl AsRef<Path>) -> Result<Value, MetricsError> {
    let (summary, episodes) = metrics_file(path)?;
    report_json(&summary, &episodes)
}

/// Reads an episode file and scores it; the summary also says which means skipped
/// non-finite values, for the CLI to mention.
pub fn metrics_file(
    path: impl AsRef<Path>,
) -> Result<(Summary, Vec<EpisodeMetrics>), MetricsError> {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).map_err(|cause| MetricsError::Read {
        path: path.to_path_buf(),
        cause,
    })?;
    let inputs = parse_episodes(&text, &path.display().to_string())?;
    let params = MetricsParams::default();
    let episodes: Vec<EpisodeMetrics> =
        inputs.iter().map(|e| episode_metrics(e, &params)).collect();
    Ok((summarize(&episodes), episodes))
}

/// `{num_episodes, mean, episodes}`. Non-finite values (undefined nDTW, infinite NE) are
/// JSON `null`; the counts of skipped values stay in [`Summary::skipped`].
pub fn report_json(summary: &Summary, episodes: &[EpisodeMetrics]) -> Result<Value, MetricsError> {
    #[derive(Serialize)]
    struct Report<'a> {
        num_episodes: usize,
        mean: &'a MeanMetrics,
        episodes: &'a [EpisodeMetrics],
    }
    serde_json::to_value(Report {
        num_episodes: summary.num_episodes,
        mean: &summary.mean,
        episodes,
    })
    .map_err(MetricsError::Serialize)
}

/// Parses and checks episode inputs; `file` names the source in errors.
pub fn parse_episodes(text: &str, file: &str) -> Result<Vec<EpisodeInput>, MetricsError> {
    // A list and a single object are told apart by the first character so that parse errors
    // keep their exact line, column and path (an untagged enum would lose them).
    let single = text.trim_start().starts_with('{');
    let raw: Vec<RawEpisode> = if single {
        vec![parse(text, file)?]
    } else {
        parse(text, file)?
    };
    let mut seen = HashSet::new();
    raw.into_iter()
        .enumerate()
        .map(|(i, r)| {
            let prefix = if single {
                String::new()
            } else {
                format!("[{i}]")
            };
            let invalid = |field: &str, message: String| MetricsError::Invalid {
                file: file.to_string(),
                field: format!(
                    "{prefix}{}{field}",
                    if prefix.is_empty() { "" } else { "." }
                ),
                message,
            };
            if !seen.insert(r.episode_id.0.clone()) {
                return Err(invalid(
                    "episode_id",
                    format!("episode id `{}` appears twice", r.episode_id.0),
                ));
            }
            r.into_input()
                .map_err(|(field, message)| invalid(field, message))
        })
        .collect()
}

fn parse<T: de::DeserializeOwned>(text: &str, file: &str) -> Result<T, MetricsError> {
    let mut deserializer = serde_json::Deserializer::from_str(text);
    let value = serde_path_to_error::deserialize(&mut deserializer).map_err(|err| {
        let field = err.path().to_string();
        parse_error(file, field, err.into_inner())
    })?;
    // Trailing text after the document (a second list, a stray bracket) is an error too.
    deserializer
        .end()
        .map_err(|err| parse_error(file, String::new(), err))?;
    Ok(value)
}

fn parse_error(file: &str, field: String, err: serde_json::Error) -> MetricsError {
    let message = err.to_string();
    let suffix = format!(" at line {} column {}", err.line(), err.column());
    MetricsError::Parse {
        file: file.to_string(),
        line: err.line(),
        column: err.column(),
        field: if field == "." { String::new() } else { field },
        message: message
            .strip_suffix(&suffix)
            .unwrap_or(&message)
            .to_string(),
    }
}

#[derive(Deserialize)]
struct RawEpisode {
    episode_id: EpisodeId,
    trajectory: Vec<RawPoint>,
    #[serde(default)]
    reference_path: Option<Vec<RawPoint>>,
    #[serde(default)]
    goal: Option<RawPoint>,
    #[serde(default)]
    goals: Option<Vec<RawPoint>>,
    shortest_path_length: f64,
    success_distance: f64,
    stopped: bool,
    #[serde(default)]
    steps: Option<u64>,
}

impl RawEpisode {
    fn into_input(self) -> Result<EpisodeInput, (&'static str, String)> {
        let goals: Vec<Point> = match (self.goal, self.goals) {
            (Some(_), Some(_)) => return Err(("goals", "give `goal` or `goals`, not both".into())),
            (Some(goal), None) => vec![goal.0],
            (None, Some(goals)) => goals.into_iter().map(|p| p.0).collect(),
            (None, None) => {
                return Err((
                    "goal",
                    "missing `goal` ([x, y, z]) or `goals` ([[x, y, z], ...])".into(),
                ));
            }
        };
        if goals.is_empty() {
            return Err(("goals", "needs at least one goal position".into()));
        }
        if self.trajectory.is_empty() {
            return Err(("trajectory", "needs at least the start position".into()));
        }
        if !(self.success_distance.is_finite() && self.success_distance > 0.0) {
            return Err((
                "success_distance",
                format!("must be positive metres, got {}", self.success_distance),
            ));
        }
        if !(self.shortest_path_length.is_finite() && self.shortest_path_length >= 0.0) {
            return Err((
                "shortest_path_length",
                format!(
                    "must be non-negative metres, got {}",
                    self.shortest_path_length
                ),
            ));
        }
        Ok(EpisodeInput {
            episode_id: self.episode_id.0,
            trajectory: self.trajectory.into_iter().map(|p| p.0).collect(),
            reference_path: self
                .reference_path
                .unwrap_or_default()
                .into_iter()
                .map(|p| p.0)
                .collect(),
            goals,
            shortest_path_length: self.shortest_path_length,
            success_distance: self.success_distance,
            stopped: self.stopped,
            steps: self.steps,
        })
    }
}

/// Episode ids are strings; habitat datasets often use numbers, which are taken as text.
struct EpisodeId(String);

impl<'de> Deserialize<'de> for EpisodeId {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Id {
            Text(String),
            Number(u64),
        }
        match Id::deserialize(d) {
            Ok(Id::Text(s)) => Ok(EpisodeId(s)),
            Ok(Id::Number(n)) => Ok(EpisodeId(n.to_string())),
            Err(_) => Err(de::Error::custom(
                "episode_id must be a string or a non-negative integer",
            )),
        }
    }
}

/// `[x, y]` (z = 0) or `[x, y, z]`, metres.
struct RawPoint(Point);

impl<'de> Deserialize<'de> for RawPoint {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        match v[..] {
            [x, y] => Ok(RawPoint([x, y, 0.0])),
            [x, y, z] => Ok(RawPoint([x, y, z])),
            _ => Err(de::Error::custom(format!(
                "a position is [x, y] or [x, y, z], got {} numbers",
                v.len()
            ))),
        }
    }
}
