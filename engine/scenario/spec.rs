//! The whole scenario document and the derived values the rest of the engine asks for
//! (success distance, budget, ground-truth goals, the dicts handed to Python).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

use super::options::{
    ExpectSpec, FaultSpec, HarnessSwitches, PerceptionSpec, PlannerSpec, ProtocolName,
};
use super::task::{AgentSpec, LimitsSpec, TaskKind, TaskSpec};
use super::world::{MeshLabel, ObjectSpec, WorldSpec};
use crate::state::{HarnessConfig, Pose2};

/// One episode: a world, a start, a task, and how to run and check it (docs/design.md §9).
/// Only `world`, `agent` and `task` are required.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Defaults to the file name without extension.
    #[serde(default)]
    pub name: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    pub world: WorldSpec,
    pub agent: AgentSpec,
    pub task: TaskSpec,
    #[serde(default)]
    pub limits: LimitsSpec,
    #[serde(default)]
    pub planner: PlannerSpec,
    #[serde(default)]
    pub perception: PerceptionSpec,
    #[serde(default)]
    pub harness: HarnessSwitches,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub faults: Vec<FaultSpec>,
    /// User tool files registered next to the built-ins: `.py` (Python, `SPEC` + `run`) or
    /// `.rhai` (Rhai, `spec()` + `run(h, args)`); paths relative to this scenario file.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub tools: Vec<String>,
    #[serde(default)]
    pub expect: ExpectSpec,
    /// Seeds everything stochastic in the episode (perception noise unless it has its own).
    #[serde(default)]
    pub seed: u64,
    /// Overrides of the harness configuration; absent keys keep the paper's defaults.
    #[serde(default)]
    pub config: HarnessConfig,
    /// Benchmark scoring rules this episode is also scored by, the first being the one
    /// metrics.json's `success`, `spl` and `ne` report (imported benchmarks set these).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub protocols: Vec<ProtocolName>,
}

impl Scenario {
    /// The `world:` section as the dict `python_tools/world.py` expects (degrees kept).
    pub fn world_json(&self) -> Result<Value, serde_json::Error> {
        let mut world = serde_json::to_value(&self.world)?;
        if self.world.furniture == super::world::Furniture::Library {
            // The library models standing in for boxes and cylinders are drawn by this seed.
            world["furniture_seed"] = json!(self.seed);
        }
        Ok(world)
    }

    /// The start as `{"at": [x, y], "yaw": deg}` for `World(spec, start, sim)`.
    pub fn start_json(&self) -> Value {
        let start = &self.agent.start;
        let mut out = json!({ "at": [start.at[0], start.at[1]], "yaw": start.yaw });
        // Only a start upstairs names its floor: one-storey worlds see the same start as ever.
        if start.z != 0.0 {
            out["z"] = json!(start.z);
        }
        out
    }

    /// The start pose inside the engine (radians).
    pub fn start_pose(&self) -> Pose2 {
        let start = &self.agent.start;
        Pose2 {
            x_m: start.at[0],
            y_m: start.at[1],
            yaw_rad: start.yaw.to_radians(),
        }
    }

    /// Make `world.mesh.file` absolute: a relative path is relative to the scenario file, as
    /// `tools:` are.
    pub fn resolve_mesh_file(&mut self, scenario_path: &std::path::Path) {
        if let Some(mesh) = &mut self.world.mesh {
            let file = std::path::Path::new(&mesh.file);
            if file.is_relative() {
                let dir = scenario_path.parent().unwrap_or(std::path::Path::new("."));
                let joined = dir.join(file);
                let absolute = std::path::absolute(&joined).unwrap_or(joined);
                mesh.file = absolute.display().to_string();
            }
        }
    }

    /// The harness configuration of this episode (defaults plus the scenario's overrides).
    pub fn harness_config(&self) -> &HarnessConfig {
        &self.config
    }

    /// Success radius in metres: `limits.success_distance`, else the config default for the
    /// task kind. Combined tasks end at the object, so they use the ObjectNav radius.
    pub fn success_distance_m(&self) -> f64 {
        self.limits
            .success_distance
            .unwrap_or_else(|| default_success_distance_m(self.task.kind, &self.config))
    }

    /// Environment-step budget: `limits.max_steps`, else `config.sim.max_steps`.
    pub fn max_steps(&self) -> u32 {
        self.limits.max_steps.unwrap_or(self.config.sim.max_steps)
    }

    /// The names that count as the target: `task.target` and `task.aliases`.
    pub fn target_names(&self) -> Vec<&str> {
        let mut names: Vec<&str> = self.task.target.iter().map(String::as_str).collect();
        names.extend(self.task.aliases.iter().map(String::as_str));
        names
    }

    /// Objects that satisfy the target (ground truth; evaluation only).
    pub fn goal_objects(&self) -> Vec<&ObjectSpec> {
        let names = self.target_names();
        self.world
            .objects
            .iter()
            .filter(|object| names.iter().any(|name| object.answers_to(name)))
            .collect()
    }

    /// Labelled objects of a scene mesh that satisfy the target (ground truth; evaluation
    /// only).
    pub fn goal_labels(&self) -> Vec<&MeshLabel> {
        let names = self.target_names();
        self.world
            .mesh
            .iter()
            .flat_map(|mesh| &mesh.labels)
            .filter(|label| names.iter().any(|name| label.answers_to(name)))
            .collect()
    }

    /// Where success is measured (ground truth; evaluation only): every instance of the
    /// target for objectnav and combined, the instruction endpoint for instruction.
    pub fn goal_positions(&self) -> Vec<[f64; 2]> {
        match self.task.kind {
            TaskKind::Objectnav | TaskKind::Combined => {
                let objects = self.goal_objects().into_iter().map(|object| object.at);
                objects
                    .chain(self.goal_labels().into_iter().map(|label| label.at))
                    .collect()
            }
            TaskKind::Instruction => self.task.goal.iter().copied().collect(),
        }
    }

    /// The reference route for nDTW when the scenario gives one; `None` means the evaluator
    /// uses the shortest path.
    pub fn reference_path(&self) -> Option<&[[f64; 2]]> {
        self.task.reference_path.as_deref()
    }
}

/// Default success radius for a task kind, from the harness config.
pub fn default_success_distance_m(kind: TaskKind, config: &HarnessConfig) -> f64 {
    match kind {
        TaskKind::Objectnav | TaskKind::Combined => config.sim.success_distance_objectnav_m,
        TaskKind::Instruction => config.sim.success_distance_instruction_m,
    }
}
