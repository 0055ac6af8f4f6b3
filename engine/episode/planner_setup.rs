//! The planner a run's scenario asks for: the offline heuristic, an MLLM client (behind the
//! request gate when limits are shared), that client answering first from a recorded run
//! (`--reuse`), or a replay of a recorded transcript.

use std::path::Path;

use super::error::RunError;
use super::planner_host::PlannerBackend;
use super::reuse_source::{ReuseError, read_recorded_run};
use crate::planner::{
    Availability, ChatBackend, GateConfig, LlmClient, LlmConfig, ReplayPlanner, RequestGate,
    ReusePlanner,
};
use crate::scenario::{PlannerKind, Scenario};

/// The MLLM client settings of a scenario's `planner:` section (after overrides).
pub fn llm_config(s: &Scenario) -> LlmConfig {
    LlmConfig::from(&s.planner)
}

/// The backend of `s`'s planner and the model it names (for a replay, the recording);
/// `reuse`: the recorded run whose calls answer this one's while the requests match.
pub(super) fn planner_backend(
    s: &Scenario,
    gate: Option<&GateConfig>,
    reuse: Option<&Path>,
) -> Result<(PlannerBackend, Option<String>), RunError> {
    if let Some(from) = reuse
        && s.planner.kind != PlannerKind::Llm
    {
        let kind = s.planner.kind.as_str().to_string();
        return Err(reuse_error(from, ReuseError::NotLlm { kind }));
    }
    match s.planner.kind {
        PlannerKind::Heuristic => Ok((PlannerBackend::Heuristic, None)),
        PlannerKind::Llm => {
            let cfg = llm_config(s);
            let model = cfg.model.clone();
            let (reask_limit, native_tools, roles) =
                (cfg.reask_limit, cfg.native_tools, cfg.roles.clone());
            let availability = Availability::new(cfg.max_consecutive_failures);
            let mut client = LlmClient::new(cfg).map_err(RunError::Llm)?;
            if let Some(g) = gate {
                let gate = RequestGate::new(g.clone()).map_err(RunError::Gate)?;
                client = client.with_gate(gate);
            }
            let backend: Box<dyn ChatBackend> = match reuse {
                Some(from) => {
                    let recorded = read_recorded_run(from).map_err(|e| reuse_error(from, e))?;
                    let from = from.display().to_string();
                    Box::new(ReusePlanner::new(client, from, recorded))
                }
                None => Box::new(client),
            };
            let backend = PlannerBackend::Chat {
                backend,
                reask_limit,
                native_tools,
                roles,
                availability,
            };
            Ok((backend, Some(model)))
        }
        PlannerKind::Replay => {
            let from = s
                .planner
                .from
                .clone()
                .ok_or(RunError::ReplayWithoutSource)?;
            let replay = ReplayPlanner::from_run_dir(Path::new(&from)).map_err(|cause| {
                RunError::Replay {
                    from: from.clone(),
                    cause,
                }
            })?;
            // The run's sampling settings, so the requests hash as the recorded ones did.
            let cfg = llm_config(s);
            let backend = PlannerBackend::Chat {
                backend: Box::new(replay),
                reask_limit: cfg.reask_limit,
                native_tools: false,
                // The recorded run's limit, so a replay gives up where the run did.
                availability: Availability::new(cfg.max_consecutive_failures),
                roles: cfg.roles,
            };
            Ok((backend, Some(from)))
        }
    }
}

fn reuse_error(from: &Path, cause: ReuseError) -> RunError {
    RunError::Reuse {
        from: from.to_path_buf(),
        cause,
    }
}

/// `--from` and `--out` naming one folder would have the run overwrite what it replays.
pub fn check_replay_target(from: Option<&Path>, out: Option<&Path>) -> Result<(), RunError> {
    let (Some(from), Some(out)) = (from, out) else {
        return Ok(());
    };
    if crate::record::same_folder(from, out) {
        return Err(RunError::ReplayIntoSource {
            from: from.to_path_buf(),
        });
    }
    Ok(())
}
