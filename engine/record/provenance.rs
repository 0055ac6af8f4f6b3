//! run.json: what a run was. The scenario and script files (hashed), the user tools, the
//! planner and where it was reached, the switches, the sensor model and, once the world is
//! open, the renderer that drew the frames.

use std::collections::BTreeMap;
use std::path::Path;

use serde::Serialize;
use serde_json::{Map, Value};

use super::run_dir::sha256_hex;
use crate::planner::{GateConfig, LlmConfig, RequestOptions, Role};
use crate::python::RendererStatus;

/// The content of run.json.
#[derive(Debug, Clone, Serialize)]
pub struct RunProvenance {
    pub run_id: Option<String>,
    pub created_unix: u64,
    pub git_rev: String,
    pub scenario_path: String,
    pub scenario_name: String,
    pub task_kind: String,
    pub scenario_sha256: String,
    pub script_sha256: BTreeMap<String, String>,
    /// The names of the scenario's user tools.
    pub tools: Vec<String>,
    pub tool_sha256: BTreeMap<String, String>,
    /// See [`planner_provenance`].
    pub planner: Value,
    pub seed: u64,
    pub success_distance_m: f64,
    pub max_steps: u32,
    /// The harness switches (memory, graph, stop validation).
    pub harness: Value,
    /// Every sensor-model parameter handed to the Python sensors.
    pub perception: Value,
    /// Known once the world is open (run.json is written before and again after).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub renderer: Option<RendererStatus>,
}

impl RunProvenance {
    /// As JSON, keys sorted like every JSON record of a run.
    pub fn to_json(&self) -> serde_json::Result<Value> {
        serde_json::to_value(self)
    }
}

/// Seconds since the Unix epoch, 0 on a clock before it.
pub fn unix_now() -> u64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0)
}

/// sha256 of each file, by its path as given (empty when it cannot be read).
pub fn file_hashes(paths: &[std::path::PathBuf]) -> BTreeMap<String, String> {
    paths
        .iter()
        .map(|path| {
            let hash = std::fs::read(path)
                .map(|b| sha256_hex(&b))
                .unwrap_or_default();
            (path.display().to_string(), hash)
        })
        .collect()
}

/// One role of run.json's `planner.roles`: its model, sampling and request options as sent.
#[derive(Serialize)]
struct RoleProvenance<'a> {
    model: &'a str,
    temperature: f64,
    max_tokens: u32,
    options: RequestOptions,
}

/// run.json `planner`: kind and model, and for an MLLM (`llm` given) where it was reached
/// (the key's variable name, never the key) and the request limits it ran under; the
/// `--planner-config` file's path and hash when there was one.
pub fn planner_provenance(
    kind: &str,
    model: Option<&str>,
    llm: Option<&LlmConfig>,
    gate: Option<&GateConfig>,
    planner_config: Option<&Path>,
) -> serde_json::Result<Value> {
    let mut p = Map::new();
    p.insert("kind".into(), kind.into());
    p.insert("model".into(), model.into());
    if let Some(cfg) = llm {
        let endpoint = crate::planner::wire::chat_endpoint(&cfg.base_url)
            .map(|e| crate::planner::wire::display_endpoint(&e))
            .unwrap_or_default();
        p.insert("endpoint".into(), endpoint.into());
        p.insert("api_key_env".into(), cfg.api_key_env.clone().into());
        p.insert("call_timeout_s".into(), cfg.call_timeout_s.into());
        p.insert(
            "max_consecutive_failures".into(),
            cfg.max_consecutive_failures.into(),
        );
        p.insert("user_agent".into(), crate::planner::USER_AGENT.into());
        let roles: BTreeMap<String, RoleProvenance<'_>> = Role::ALL
            .iter()
            .map(|&r| {
                let sampling = cfg.roles.get(r);
                let role = RoleProvenance {
                    model: cfg.model_for(r),
                    temperature: sampling.temperature,
                    max_tokens: sampling.max_tokens,
                    options: cfg.options_for(r),
                };
                (r.to_string(), role)
            })
            .collect();
        p.insert("roles".into(), serde_json::to_value(roles)?);
        if let Some(g) = gate {
            p.insert("llm_concurrency".into(), g.concurrency.into());
            p.insert("llm_rpm".into(), g.rpm.into());
        }
    }
    if let Some(path) = planner_config {
        let sha = std::fs::read(path)
            .map(|b| sha256_hex(&b))
            .unwrap_or_default();
        let file = serde_json::json!({"path": path.display().to_string(), "sha256": sha});
        p.insert("planner_config".into(), file);
    }
    Ok(Value::Object(p))
}
