//! What a finished episode reports in metrics.json: the oracle's scores of the trajectory
//! and counters read off the harness, the planner's error and token usage.

use std::path::Path;
use std::time::Instant;

use serde_json::{Value, json};

use super::error::RunError;
use super::script_api::HarnessHandle;
use crate::harness::Harness;
use crate::planner::{UsageReport, transcript::TRANSCRIPT_FILE};
use crate::python::RendererStatus;
use crate::scenario::{PlannerKind, Scenario};
use crate::score::{EpisodeTrace, Oracle};

/// metrics.json of the episode that `handle` ran (`started` at its start, its run folder at
/// `run_root`).
pub(super) fn episode_metrics(
    handle: &HarnessHandle,
    oracle: &Oracle,
    scenario: &Scenario,
    renderer: &RendererStatus,
    started: Instant,
    run_root: &Path,
) -> Result<Value, RunError> {
    let h = handle.harness.borrow();
    let mut metrics = oracle.episode_metrics(
        &episode_trace(&h, &renderer.active)?,
        scenario,
        started.elapsed().as_secs_f64(),
    );
    // An episode the loop script ended in error says why, as a crashed worker's record does
    // (`error`), so `run` can print it and `eval`'s record carries it.
    if let Some(error) = script_error(&h) {
        metrics["error"] = json!(error);
    }
    let planner = handle.planner.borrow();
    if let Some(u) = &planner.unavailable {
        metrics["planner_error"] = json!(u.error);
    }
    if planner.kind != PlannerKind::Heuristic {
        // Every call is in the transcript (flushed as made), replayed ones marked so.
        let entries = crate::planner::transcript::read_transcript(&run_root.join(TRANSCRIPT_FILE))
            .unwrap_or_default();
        metrics["usage"] = json!(UsageReport::from_transcript(&entries));
        if let super::PlannerBackend::Chat { backend, .. } = &planner.backend
            && let Some(from) = backend.reuse_source()
        {
            metrics["reuse"] = json!(crate::planner::ReuseReport::of_transcript(from, &entries));
        }
    }
    Ok(metrics)
}

/// The script error that ended the episode (the last decision line's), if one did.
fn script_error(h: &Harness) -> Option<String> {
    if h.terminal().is_none_or(|t| t.reason != "script_error") {
        return None;
    }
    h.last_line().and_then(|l| l.script_error.clone())
}

/// What the oracle scores: the trajectory and the counters, read off the harness once.
fn episode_trace(h: &Harness, renderer: &str) -> Result<EpisodeTrace, RunError> {
    let stop_counts =
        serde_json::to_value(h.stops().counts()).map_err(RunError::serialize("the stop counts"))?;
    Ok(EpisodeTrace {
        renderer: renderer.to_string(),
        trajectory: h.body().trajectory().to_vec(),
        final_pose: h.pose(),
        stopped: h.terminal().is_some_and(|t| t.stopped),
        terminal_reason: h.terminal().map(|t| t.reason.clone()),
        steps: h.steps(),
        max_steps: h.max_steps(),
        rotation_steps: h.body().rotation_steps(),
        collisions: h.body().collisions(),
        decisions: h.decision(),
        stop_rejections: h
            .reflection()
            .by_kind(crate::memory::FailureKind::StopRejected)
            .count(),
        stop_counts,
        py_timers: h.sensor_timers(),
        planner_s: h.timing().planner.as_secs_f64(),
    })
}
