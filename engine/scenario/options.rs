//! The optional run sections: `planner:`, `perception:`, `harness:`, `faults:`, `expect:`.
//! Each has a default so a scenario can omit it.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use crate::planner::{BboxScale, MaxTokensField, ReasoningEffort, ResponseFormat, Role};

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
    /// llm: `none` | `json_object` | `json_schema` (strict, from the role's reply schema).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub response_format: Option<ResponseFormat>,
    /// llm: `reasoning_effort` sent to reasoning models (none | minimal | low | medium | high).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reasoning_effort: Option<ReasoningEffort>,
    /// llm: thinking on or off for Qwen-style servers (`enable_thinking`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub enable_thinking: Option<bool>,
    /// llm: the body field of the reply token cap: `max_tokens` | `max_completion_tokens`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_tokens_field: Option<MaxTokensField>,
    /// llm: how the model writes `bbox_2d`: `normalized_1000` (0..1000) | `pixels` (of the
    /// image sent; scaled to 0..1000 before the reply is checked).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bbox_scale: Option<BboxScale>,
    /// llm: per-role model and settings (init, plan, ground, verify, recover), over the
    /// values above.
    #[serde(default, skip_serializing_if = "PlannerRoles::is_empty")]
    pub roles: PlannerRoles,
}

/// `planner.roles`: the roles that have settings of their own.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct PlannerRoles {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub init: Option<RolePlannerSpec>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plan: Option<RolePlannerSpec>,
    /// Also spelled `grounding`, the paper's word.
    #[serde(alias = "grounding", skip_serializing_if = "Option::is_none")]
    pub ground: Option<RolePlannerSpec>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub verify: Option<RolePlannerSpec>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub recover: Option<RolePlannerSpec>,
}

impl PlannerRoles {
    pub fn get(&self, role: Role) -> Option<&RolePlannerSpec> {
        match role {
            Role::Init => self.init.as_ref(),
            Role::Plan => self.plan.as_ref(),
            Role::Ground => self.ground.as_ref(),
            Role::Verify => self.verify.as_ref(),
            Role::Recover => self.recover.as_ref(),
        }
    }

    pub fn set(&mut self, role: Role, spec: RolePlannerSpec) {
        let slot = match role {
            Role::Init => &mut self.init,
            Role::Plan => &mut self.plan,
            Role::Ground => &mut self.ground,
            Role::Verify => &mut self.verify,
            Role::Recover => &mut self.recover,
        };
        *slot = Some(spec);
    }

    /// The roles with settings, in `Role::ALL` order.
    pub fn iter(&self) -> impl Iterator<Item = (Role, &RolePlannerSpec)> {
        Role::ALL
            .into_iter()
            .filter_map(|r| self.get(r).map(|s| (r, s)))
    }

    pub fn is_empty(&self) -> bool {
        self.iter().next().is_none()
    }
}

/// One planner role's model and settings; each unset one is the planner block's.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct RolePlannerSpec {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub model: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub temperature: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_tokens: Option<u32>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub response_format: Option<ResponseFormat>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reasoning_effort: Option<ReasoningEffort>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub enable_thinking: Option<bool>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_tokens_field: Option<MaxTokensField>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bbox_scale: Option<BboxScale>,
}

impl RolePlannerSpec {
    /// `self` with `top`'s values where `self` has none.
    pub fn or(&self, top: &RolePlannerSpec) -> RolePlannerSpec {
        RolePlannerSpec {
            model: self.model.clone().or_else(|| top.model.clone()),
            temperature: self.temperature.or(top.temperature),
            max_tokens: self.max_tokens.or(top.max_tokens),
            response_format: self.response_format.or(top.response_format),
            reasoning_effort: self.reasoning_effort.or(top.reasoning_effort),
            enable_thinking: self.enable_thinking.or(top.enable_thinking),
            max_tokens_field: self.max_tokens_field.or(top.max_tokens_field),
            bbox_scale: self.bbox_scale.or(top.bbox_scale),
        }
    }
}

impl PlannerSpec {
    /// The block's own model-wide values, in the shape of a role's.
    pub fn model_wide(&self) -> RolePlannerSpec {
        RolePlannerSpec {
            model: None,
            temperature: self.temperature,
            max_tokens: self.max_tokens,
            response_format: self.response_format,
            reasoning_effort: self.reasoning_effort,
            enable_thinking: self.enable_thinking,
            max_tokens_field: self.max_tokens_field,
            bbox_scale: self.bbox_scale,
        }
    }

    /// `role`'s settings: its own, then the block's.
    pub fn role(&self, role: Role) -> RolePlannerSpec {
        let top = self.model_wide();
        self.roles.get(role).map_or(top.clone(), |r| r.or(&top))
    }

    /// `file` over `self` (a `--planner-config` file over the scenario's block): every
    /// value the file sets wins, role by role and field by field. `kind` only when the
    /// file names it (`file_sets_kind`).
    pub fn overlay(&mut self, file: &PlannerSpec, file_sets_kind: bool) {
        if file_sets_kind {
            self.kind = file.kind;
        }
        macro_rules! take {
            ($($f:ident),*) => { $( if file.$f.is_some() { self.$f = file.$f.clone(); } )* };
        }
        take!(
            base_url,
            model,
            api_key_env,
            from,
            script,
            temperature,
            max_tokens,
            timeout_s,
            max_retries,
            call_timeout_s,
            max_consecutive_failures,
            response_format,
            reasoning_effort,
            enable_thinking,
            max_tokens_field,
            bbox_scale
        );
        for (role, spec) in file.roles.iter() {
            let merged = match self.roles.get(role) {
                Some(mine) => spec.or(mine),
                None => spec.clone(),
            };
            self.roles.set(role, merged);
        }
    }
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
    /// How much in 0..1 a hidden or image-cut outline raises the detector's miss chance
    /// (a scenario about something else can take close-up misses out).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub occlusion_miss: Option<f64>,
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

/// A named scoring rule of a benchmark (docs/design.md §12). A scenario lists the ones it is
/// scored by; the first is the one `success`, `spl` and `ne` of metrics.json report.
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
