//! The optional run sections: `planner:`, `perception:`, `harness:`, `faults:`, `expect:`.
//! Each has a default so a scenario can omit it.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use crate::planner::{LlmConfig, MapImageMode, RequestOptions, Role};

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

impl PlannerKind {
    pub const ALL: [PlannerKind; 3] = [Self::Heuristic, Self::Llm, Self::Replay];

    /// The name used in scenarios, on the command line and in run.json.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Heuristic => "heuristic",
            Self::Llm => "llm",
            Self::Replay => "replay",
        }
    }
}

/// Which planner proposes the next tool call, and its options.
#[derive(Debug, Clone, Default, PartialEq, Serialize, JsonSchema)]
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
    /// The map image in the plan prompt: `off` | `every_decision` | `on_request` (the
    /// planner's `show_map` asks for it). Default: `off` for the heuristic planner, which
    /// reads no image; `on_request` for an MLLM, so a request grows by the map only when
    /// the model wants it (see `map_image_mode`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub map_image: Option<MapImageMode>,
    // llm: the request options of every role (`response_format`, `reasoning_effort`,
    // `enable_thinking`, `max_tokens_field`, `bbox_scale`), keys of this block.
    #[serde(flatten)]
    pub options: RequestOptions,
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
#[derive(Debug, Clone, Default, PartialEq, Serialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct RolePlannerSpec {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub model: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub temperature: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_tokens: Option<u32>,
    #[serde(flatten)]
    pub options: RequestOptions,
}

impl RolePlannerSpec {
    /// `self` with `top`'s values where `self` has none.
    pub fn or(&self, top: &RolePlannerSpec) -> RolePlannerSpec {
        RolePlannerSpec {
            model: self.model.clone().or_else(|| top.model.clone()),
            temperature: self.temperature.or(top.temperature),
            max_tokens: self.max_tokens.or(top.max_tokens),
            options: self.options.or(top.options),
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
            options: self.options,
        }
    }

    /// The map image mode the run uses: the block's, else by planner kind. An MLLM gets
    /// `on_request`: one more image in every call costs about as much as a current view,
    /// and the model can ask for the map when it needs its bearings (`every_decision` is
    /// one line away). A replay uses the recorded run's default, so its requests match.
    pub fn map_image_mode(&self) -> MapImageMode {
        self.map_image.unwrap_or(match self.kind {
            PlannerKind::Heuristic => MapImageMode::Off,
            PlannerKind::Llm | PlannerKind::Replay => MapImageMode::OnRequest,
        })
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
            map_image
        );
        self.options = file.options.or(self.options);
        for (role, spec) in file.roles.iter() {
            let merged = match self.roles.get(role) {
                Some(mine) => spec.or(mine),
                None => spec.clone(),
            };
            self.roles.set(role, merged);
        }
    }
}

/// The MLLM client settings of a `planner:` block (after overrides): the block's endpoint
/// and limits, and per role its sampling, model and request options (its own, then the
/// block's). What the block leaves unset keeps the client's default.
impl From<&PlannerSpec> for LlmConfig {
    fn from(p: &PlannerSpec) -> LlmConfig {
        let mut cfg = LlmConfig::default();
        if let Some(u) = &p.base_url {
            cfg.base_url = u.clone();
        }
        if let Some(m) = &p.model {
            cfg.model = m.clone();
        }
        if p.api_key_env.is_some() {
            cfg.api_key_env = p.api_key_env.clone();
        }
        if let Some(t) = p.timeout_s {
            cfg.timeout_s = t;
        }
        if let Some(r) = p.max_retries {
            cfg.max_retries = r;
        }
        if let Some(t) = p.call_timeout_s {
            cfg.call_timeout_s = t;
        }
        if let Some(n) = p.max_consecutive_failures {
            cfg.max_consecutive_failures = n;
        }
        for role in Role::ALL {
            let r = p.role(role);
            let mut sampling = cfg.roles.get(role);
            if let Some(t) = r.temperature {
                sampling.temperature = t;
            }
            if let Some(n) = r.max_tokens {
                sampling.max_tokens = n;
            }
            cfg.roles.set(role, sampling);
            if let Some(m) = r.model {
                cfg.role_models.insert(role, m);
            }
            if r.options != RequestOptions::default() {
                cfg.role_options.insert(role, r.options);
            }
        }
        cfg
    }
}

/// `PlannerSpec` and `RolePlannerSpec` are read key by key rather than by serde's derive:
/// a derived `flatten` buffers the flattened keys, and their errors would lose the line,
/// column and field path a scenario diagnostic gives. Errors are serde's own, raised
/// where the derive raises them (an unknown key at the key, a bad value at the value).
mod read {
    use std::marker::PhantomData;

    use serde::de::{self, DeserializeSeed, Deserializer, MapAccess, Visitor};

    use super::{PlannerSpec, RolePlannerSpec};

    /// A struct read one key at a time from a map.
    pub(super) trait Fields: Default {
        /// As a derive names it in "expected struct ...".
        const EXPECTING: &'static str;
        /// Every key, in declaration order (the "expected one of" list).
        const FIELDS: &'static [&'static str];
        fn read<'de, A: MapAccess<'de>>(
            &mut self,
            field: &'static str,
            map: &mut A,
        ) -> Result<(), A::Error>;
    }

    pub(super) fn deserialize<'de, T: Fields, D: Deserializer<'de>>(
        d: D,
        name: &'static str,
    ) -> Result<T, D::Error> {
        d.deserialize_struct(name, T::FIELDS, StructVisitor(PhantomData))
    }

    struct StructVisitor<T>(PhantomData<T>);

    impl<'de, T: Fields> Visitor<'de> for StructVisitor<T> {
        type Value = T;

        fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str(T::EXPECTING)
        }

        fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<T, A::Error> {
            let mut out = T::default();
            let mut seen: Vec<&'static str> = Vec::new();
            while let Some(field) = map.next_key_seed(FieldName(T::FIELDS))? {
                if seen.contains(&field) {
                    return Err(de::Error::duplicate_field(field));
                }
                seen.push(field);
                out.read(field, &mut map)?;
            }
            Ok(out)
        }
    }

    /// A key that must be one of the fields (else serde's "unknown field" error).
    struct FieldName(&'static [&'static str]);

    impl<'de> DeserializeSeed<'de> for FieldName {
        type Value = &'static str;

        fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<&'static str, D::Error> {
            d.deserialize_identifier(self)
        }
    }

    impl<'de> Visitor<'de> for FieldName {
        type Value = &'static str;

        fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str("field identifier")
        }

        fn visit_str<E: de::Error>(self, v: &str) -> Result<&'static str, E> {
            self.0
                .iter()
                .find(|f| **f == v)
                .copied()
                .ok_or_else(|| E::unknown_field(v, self.0))
        }
    }

    impl Fields for PlannerSpec {
        const EXPECTING: &'static str = "struct PlannerSpec";
        const FIELDS: &'static [&'static str] = &[
            "kind",
            "base_url",
            "model",
            "api_key_env",
            "from",
            "script",
            "temperature",
            "max_tokens",
            "timeout_s",
            "max_retries",
            "call_timeout_s",
            "max_consecutive_failures",
            "map_image",
            // RequestOptions::FIELDS
            "response_format",
            "reasoning_effort",
            "enable_thinking",
            "max_tokens_field",
            "bbox_scale",
            "roles",
        ];

        fn read<'de, A: MapAccess<'de>>(
            &mut self,
            field: &'static str,
            map: &mut A,
        ) -> Result<(), A::Error> {
            match field {
                "kind" => self.kind = map.next_value()?,
                "base_url" => self.base_url = map.next_value()?,
                "model" => self.model = map.next_value()?,
                "api_key_env" => self.api_key_env = map.next_value()?,
                "from" => self.from = map.next_value()?,
                "script" => self.script = map.next_value()?,
                "temperature" => self.temperature = map.next_value()?,
                "max_tokens" => self.max_tokens = map.next_value()?,
                "timeout_s" => self.timeout_s = map.next_value()?,
                "max_retries" => self.max_retries = map.next_value()?,
                "call_timeout_s" => self.call_timeout_s = map.next_value()?,
                "max_consecutive_failures" => self.max_consecutive_failures = map.next_value()?,
                "map_image" => self.map_image = map.next_value()?,
                "roles" => self.roles = map.next_value()?,
                other => {
                    self.options.read_field(other, map)?;
                }
            }
            Ok(())
        }
    }

    impl Fields for RolePlannerSpec {
        const EXPECTING: &'static str = "struct RolePlannerSpec";
        const FIELDS: &'static [&'static str] = &[
            "model",
            "temperature",
            "max_tokens",
            // RequestOptions::FIELDS
            "response_format",
            "reasoning_effort",
            "enable_thinking",
            "max_tokens_field",
            "bbox_scale",
        ];

        fn read<'de, A: MapAccess<'de>>(
            &mut self,
            field: &'static str,
            map: &mut A,
        ) -> Result<(), A::Error> {
            match field {
                "model" => self.model = map.next_value()?,
                "temperature" => self.temperature = map.next_value()?,
                "max_tokens" => self.max_tokens = map.next_value()?,
                other => {
                    self.options.read_field(other, map)?;
                }
            }
            Ok(())
        }
    }

    impl<'de> serde::Deserialize<'de> for PlannerSpec {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            deserialize(d, "PlannerSpec")
        }
    }

    impl<'de> serde::Deserialize<'de> for RolePlannerSpec {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            deserialize(d, "RolePlannerSpec")
        }
    }

    #[cfg(test)]
    mod tests {
        use super::*;
        use crate::planner::RequestOptions;

        #[test]
        fn both_blocks_take_every_request_option() {
            for f in RequestOptions::FIELDS {
                assert!(<PlannerSpec as Fields>::FIELDS.contains(&f), "{f}");
                assert!(<RolePlannerSpec as Fields>::FIELDS.contains(&f), "{f}");
            }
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
    /// Noisy with its miss, look-alike and false-positive rates and score range fitted to the
    /// real detector (NanoDet) on renders of furnished houses (`harnessvln bench detector
    /// --fit`; python_tools/README.md).
    Calibrated,
}

impl PerceptionProfile {
    /// The name used in scenarios, on the command line and in `perception_profiles.json`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Clean => "clean",
            Self::Noisy => "noisy",
            Self::Hard => "hard",
            Self::Calibrated => "calibrated",
        }
    }
}

/// Names as the scenario and the command line spell them (a notice quotes them so).
impl std::fmt::Display for PerceptionProfile {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl std::fmt::Display for DetectorKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// What answers `detect` and the offline verifier.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
pub enum DetectorKind {
    /// The statistical model over the segmentation (its errors follow `profile`).
    #[default]
    #[serde(rename = "sensor-model")]
    SensorModel,
    /// NanoDet, a COCO-80 detector run on the rendered pixels (python_tools/detector; its
    /// weights come from an npm package at set-up). A query outside COCO is answered by the
    /// sensor model, and the result says so.
    #[serde(rename = "nanodet")]
    Nanodet,
}

impl DetectorKind {
    pub const ALL: [DetectorKind; 2] = [DetectorKind::SensorModel, DetectorKind::Nanodet];

    /// The name used in scenarios, on the command line and by the Python sensors.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::SensorModel => "sensor-model",
            Self::Nanodet => "nanodet",
        }
    }
}

/// Sensor model handed to `python_tools/perception.py`: a profile, with some of its
/// parameters overridden (each unset one keeps the profile's value), and the detector.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct PerceptionSpec {
    pub profile: PerceptionProfile,
    /// `sensor-model` (default) or `nanodet`.
    pub detector: DetectorKind,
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
