//! The optional run sections: `planner:`, `perception:`, `harness:`, `faults:`, `expect:`.
//! Each has a default so a scenario can omit it.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum PlannerKind {
    /// The offline default (`scripts/planners/heuristic.rhai`); needs no API key.
    #[default]
    Heuristic,
    /// An OpenAI-compatible chat-completions endpoint.
    Llm,
    /// Replays a recorded transcript (`from`).
    Replay,
}

/// Which planner proposes the next tool call, and its options.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct PlannerSpec {
    pub kind: PlannerKind,
    /// llm: endpoint, e.g. `https://api.openai.com/v1`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub base_url: Option<String>,
    /// llm: model name.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub model: Option<String>,
    /// llm: name of the environment variable holding the key (never the key itself).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub api_key_env: Option<String>,
    /// replay: a recorded `transcripts.jsonl` or run folder.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub from: Option<String>,
    /// heuristic: a planner script replacing `scripts/planners/heuristic.rhai`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub script: Option<String>,
    /// llm: sampling temperature.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub temperature: Option<f64>,
    /// llm: reply token budget.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_tokens: Option<u32>,
    /// llm: cap in seconds on one HTTP attempt (each attempt also gets at most its share
    /// of `call_timeout_s`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub timeout_s: Option<f64>,
    /// llm: retries on 429/5xx, connection errors, timeouts and cut bodies.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_retries: Option<u32>,
    /// llm: bound in seconds on one planner call, every attempt and wait included
    /// (default 60; `--llm-timeout`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub call_timeout_s: Option<f64>,
    /// llm: failed calls in a row after which the episode ends as `planner_unavailable`
    /// (default 3; `--llm-max-failures`). 401, 403 and 404 end it at once.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_consecutive_failures: Option<u32>,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum PerceptionProfile {
    /// Detections straight from segmentation; exact depth; an exact verifier.
    #[default]
    Clean,
    /// The default benchmark noise: persistent look-alike confusions, view-dependent false
    /// positives on structure, misses with distance and occlusion, depth noise, an imperfect
    /// verifier (python_tools/perception_profiles.json; python_tools/README.md).
    Noisy,
    /// Noisy with every failure stronger.
    Hard,
}

impl PerceptionProfile {
    /// The name used in scenarios, on the command line and in `perception_profiles.json`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Clean => "clean",
            Self::Noisy => "noisy",
            Self::Hard => "hard",
        }
    }
}

/// Sensor model handed to `python_tools/perception.py`: a profile, with some of its
/// parameters overridden (each unset one keeps the profile's value).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct PerceptionSpec {
    pub profile: PerceptionProfile,
    /// Probability in 0..1 that a close, fully visible target is not reported (misses grow
    /// with distance and occlusion on top of it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub miss_rate: Option<f64>,
    /// Probability in 0..1 that a patch of wall or floor, seen from one view bin, hosts a
    /// hallucinated box.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub false_positive_rate: Option<f64>,
    /// Share in 0..1 of look-alike objects (an armchair for "chair") the detector confuses
    /// with the target, decided once per object and episode.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lookalike_rate: Option<f64>,
    /// Standard deviation of depth noise at 1 m, metres (it grows with range).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub depth_noise_m: Option<f64>,
    /// Detector seed; default the scenario seed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
}

/// Ablation switches for the harness components (paper's ablation table).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct HarnessSwitches {
    pub memory: bool,
    pub graph: bool,
    pub stop_validation: bool,
}

impl Default for HarnessSwitches {
    fn default() -> Self {
        Self {
            memory: true,
            graph: true,
            stop_validation: true,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum FaultKind {
    Collision,
    Unreachable,
    FalsePositive,
    Miss,
    DepthNoise,
    PythonException,
    DepthUnavailable,
}

impl FaultKind {
    pub fn as_str(self) -> &'static str {
        match self {
            FaultKind::Collision => "collision",
            FaultKind::Unreachable => "unreachable",
            FaultKind::FalsePositive => "false_positive",
            FaultKind::Miss => "miss",
            FaultKind::DepthNoise => "depth_noise",
            FaultKind::PythonException => "python_exception",
            FaultKind::DepthUnavailable => "depth_unavailable",
        }
    }
}

/// One injected fault. Trigger: the `call`-th call (1-based) of `tool`, or the first matching
/// tool call at or after environment step `at_step` (any tool when `tool` is absent).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FaultSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tool: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub call: Option<u32>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub at_step: Option<u32>,
    pub inject: FaultKind,
    /// Fault strength where it has one (e.g. depth noise in metres).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub magnitude: Option<f64>,
}

/// What a scenario test checks after the episode.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct ExpectSpec {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub success: Option<bool>,
    /// The episode uses at most this many environment steps.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_steps: Option<u32>,
    /// The episode uses at least this many environment steps.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub min_steps: Option<u32>,
    /// Events that must appear in the event log.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub events: Vec<ExpectEvent>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failure_category: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ExpectEvent {
    /// Event kind, e.g. `stop_rejected`.
    pub kind: String,
    /// Reason code the event must carry, when given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
}

/// A named scoring rule of a benchmark (DESIGN §12). A scenario lists the ones it is scored
/// by; the first is the one `success`, `spl` and `ne` of metrics.json report.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, JsonSchema,
)]
#[serde(rename_all = "kebab-case")]
pub enum ProtocolName {
    /// VLN-CE: STOP required, geodesic distance to the goal < 3.0 m, nDTW normalised by 3.0 m.
    Vlnce,
    /// As `vlnce` without requiring STOP (how the HarnessVLN authors' code scores).
    VlnceNostop,
    /// The paper's ObjectNav rule: STOP within 1.0 m (geodesic) of a view point of a goal.
    ObjectnavPaper,
    /// habitat's HM3D ObjectNav rule: STOP within 0.1 m of a view point, distances on free
    /// space for a 0.18 m agent, no sliding.
    ObjectnavHabitat,
}

impl ProtocolName {
    pub const ALL: [ProtocolName; 4] = [
        ProtocolName::Vlnce,
        ProtocolName::VlnceNostop,
        ProtocolName::ObjectnavPaper,
        ProtocolName::ObjectnavHabitat,
    ];

    pub fn as_str(self) -> &'static str {
        match self {
            ProtocolName::Vlnce => "vlnce",
            ProtocolName::VlnceNostop => "vlnce-nostop",
            ProtocolName::ObjectnavPaper => "objectnav-paper",
            ProtocolName::ObjectnavHabitat => "objectnav-habitat",
        }
    }

    /// Whether the rule scores instruction following (else object search).
    pub fn is_instruction(self) -> bool {
        matches!(self, ProtocolName::Vlnce | ProtocolName::VlnceNostop)
    }
}
