//! The `agent:`, `task:` and `limits:` sections: where the episode starts, what counts as
//! done, and its budget.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AgentSpec {
    pub start: StartSpec,
}

/// The agent's start pose at the YAML edge (degrees).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StartSpec {
    /// `[x, y]`, metres.
    pub at: [f64; 2],
    /// Degrees, CCW from +x.
    #[serde(default)]
    pub yaw: f64,
    /// Height of the floor the agent starts on, metres (a storey's `z`; 0 when absent).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub z: f64,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum TaskKind {
    /// Find an instance of `target`.
    Objectnav,
    /// Follow `instruction` to `goal`.
    Instruction,
    /// Follow `instruction` along the route to `goal`, then find `target`.
    Combined,
}

impl TaskKind {
    pub fn as_str(self) -> &'static str {
        match self {
            TaskKind::Objectnav => "objectnav",
            TaskKind::Instruction => "instruction",
            TaskKind::Combined => "combined",
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TaskSpec {
    pub kind: TaskKind,
    /// Object category to find (objectnav, combined); open vocabulary allowed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target: Option<String>,
    /// Natural-language route instruction (instruction, combined).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub instruction: Option<String>,
    /// Endpoint of the instruction `[x, y]`, metres (instruction, combined).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal: Option<[f64; 2]>,
    /// Height of the floor under `goal`, metres (a storey's `z`); absent: the start's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal_z: Option<f64>,
    /// Reference route for nDTW; when absent the evaluator uses the shortest path.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reference_path: Option<Vec<[f64; 2]>>,
    /// Height of the floor under each `reference_path` point above the start's, metres, one
    /// per point (a route across floors); absent: a dense route climbs with the walkable
    /// surfaces, a route on one floor stays on it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reference_path_z: Option<Vec<f64>>,
    /// Other categories that also count as the target (e.g. `sofa` for `couch`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub aliases: Vec<String>,
}

/// Episode budget. Absent values come from the harness config and the task kind.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct LimitsSpec {
    /// Environment steps (every rotation counts); default `config.sim.max_steps` (500).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_steps: Option<u32>,
    /// Metres; default by task kind: 1.0 objectnav, 3.0 instruction and combined.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub success_distance: Option<f64>,
}
