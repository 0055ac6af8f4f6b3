//! `harnessvln rescore RUN --max-steps N`: re-score recorded trajectories as if the episodes
//! had been capped at N environment steps (paper appendix "Step budget and observation
//! overhead"): the position after N steps ends the episode, and it succeeds only if the agent
//! stopped within N steps. Rescoring uses the `harnessvln metrics` definitions (Euclidean
//! distance to the nearest goal), and reports the full-length rescore alongside so the two
//! budgets are compared under one criterion.

use std::path::{Path, PathBuf};

use serde::Serialize;
use serde_json::Value;

use super::error::{EvalError, Result, io};
use super::lenient::{flag, num};
use super::options::EPISODES_DIR;
use super::record::{METRICS_FILE, read_metrics};
use crate::record::DecisionLine;
use crate::record::untrusted::{is_real_dir, read_record_text, write_replacing};
use crate::score::metrics::{
    EpisodeInput, EpisodeMetrics, MetricsParams, Point, Summary, episode_metrics, summarize,
};

#[derive(Debug, Clone, Serialize)]
pub struct RescoreReport {
    pub run: PathBuf,
    pub max_steps: u64,
    /// Rescored at the recorded length.
    pub full: Summary,
    /// Rescored with the cap.
    pub truncated: Summary,
    /// Observation rotations over all recorded steps, pooled.
    pub rotation_steps: f64,
    pub steps: f64,
    pub rotation_share_pct: f64,
    /// Episodes whose recorded run was longer than the cap.
    pub episodes_cut: usize,
    pub episodes: Vec<EpisodeMetrics>,
    /// Episode folders left out, each with why (no metrics.json, no trajectory, a symlink).
    pub skipped: Vec<Skipped>,
    /// One line saying what was left out, empty when nothing was.
    pub notes: Vec<String>,
}

/// An episode folder `rescore` did not score.
#[derive(Debug, Clone, Serialize)]
pub struct Skipped {
    /// Its folder name under `episodes/`.
    pub folder: String,
    pub reason: String,
}

fn point(v: &Value) -> Option<Point> {
    let a = v.as_array()?;
    let c = |i: usize| a.get(i).and_then(Value::as_f64);
    match a.len() {
        2 => Some([c(0)?, c(1)?, 0.0]),
        3 => Some([c(0)?, c(1)?, c(2)?]),
        _ => None,
    }
}

fn points(v: Option<&Value>) -> Option<Vec<Point>> {
    match v {
        None | Some(Value::Null) => Some(Vec::new()),
        Some(Value::Array(items)) => items.iter().map(point).collect(),
        Some(_) => None,
    }
}

/// Positions after each step: `trajectory` when it has one point per step (start first),
/// else the decision poses of events.jsonl at their step counters.
fn per_step(dir: &Path, m: &Value, steps: u64) -> Result<Vec<(u64, Point)>> {
    let bad = |detail: String| EvalError::RunFolder {
        path: dir.join(METRICS_FILE),
        detail,
    };
    let traj = points(m.get("trajectory"))
        .ok_or_else(|| bad("trajectory is not a list of [x, y(, z)]".into()))?;
    if traj.is_empty() {
        return Err(bad("empty trajectory".into()));
    }
    if traj.len() as u64 == steps + 1 {
        return Ok(traj
            .into_iter()
            .enumerate()
            .map(|(i, p)| (i as u64, p))
            .collect());
    }
    let events = dir.join("events.jsonl");
    let text = read_record_text(&events).map_err(|_| {
        bad(format!(
            "trajectory has {} points for {steps} steps and there is no events.jsonl to map it",
            traj.len()
        ))
    })?;
    let mut out = vec![(0, traj[0])];
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        // A line cut by a crash is not a decision line and is skipped.
        let Ok(ev) = serde_json::from_str::<DecisionLine>(line) else {
            continue;
        };
        let (x, y) = (ev.pose.x_m, ev.pose.y_m);
        if x.is_finite() && y.is_finite() {
            out.push((u64::from(ev.step), [x, y, traj[0][2]]));
        }
    }
    if let Some(last) = traj.last() {
        out.push((steps, *last));
    }
    out.sort_by_key(|p| p.0);
    Ok(out)
}

fn input(dir: &Path, m: &Value, cap: Option<u64>) -> Result<EpisodeInput> {
    let bad = |detail: String| EvalError::RunFolder {
        path: dir.join(METRICS_FILE),
        detail,
    };
    let steps = num(m, "steps");
    if !(steps.is_finite() && steps >= 0.0) {
        return Err(bad("steps is missing".into()));
    }
    let steps = steps as u64;
    let samples = per_step(dir, m, steps)?;
    let limit = cap.unwrap_or(u64::MAX);
    let trajectory: Vec<Point> = samples
        .iter()
        .filter(|(s, _)| *s <= limit)
        .map(|(_, p)| *p)
        .collect();
    let goals =
        points(m.get("goals")).ok_or_else(|| bad("goals is not a list of points".into()))?;
    Ok(EpisodeInput {
        episode_id: m
            .get("episode_id")
            .and_then(Value::as_str)
            .unwrap_or_default()
            .to_string(),
        trajectory,
        reference_path: points(m.get("reference_path")).unwrap_or_default(),
        goals,
        shortest_path_length: num(m, "shortest_path_length"),
        success_distance: num(m, "success_distance"),
        // STOP is the last step, so it happened within the cap iff the whole run did.
        stopped: flag(m, "stopped") && steps <= limit,
        steps: Some(steps.min(limit)),
    })
}

/// The episode folders of RUN: RUN itself when it is one run folder, else RUN/episodes/*
/// (real folders with a metrics.json; the others are returned as skipped, with why).
pub fn episode_dirs(run: &Path) -> Result<(Vec<PathBuf>, Vec<Skipped>)> {
    if std::fs::symlink_metadata(run.join(METRICS_FILE)).is_ok() {
        return Ok((vec![run.to_path_buf()], Vec::new()));
    }
    let dir = run.join(EPISODES_DIR);
    let (mut dirs, mut skipped) = (Vec::new(), Vec::new());
    for item in std::fs::read_dir(&dir).map_err(io("list episodes", &dir))? {
        let p = item.map_err(io("list episodes", &dir))?.path();
        let folder = p
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        if folder.starts_with('.') {
            continue;
        }
        let reason = if p.is_symlink() {
            "a symlink, not followed"
        } else if !is_real_dir(&p) {
            continue;
        } else if std::fs::symlink_metadata(p.join(METRICS_FILE)).is_err() {
            "no metrics.json (unfinished?)"
        } else {
            dirs.push(p);
            continue;
        };
        skipped.push(Skipped {
            folder,
            reason: reason.into(),
        });
    }
    dirs.sort();
    skipped.sort_by(|a, b| a.folder.cmp(&b.folder));
    Ok((dirs, skipped))
}

pub fn rescore(run: &Path, max_steps: u64) -> Result<RescoreReport> {
    let params = MetricsParams::default();
    let (mut full, mut cut, mut episodes_cut) = (Vec::new(), Vec::new(), 0);
    let (mut rot, mut steps) = (0.0, 0.0);
    let (dirs, mut skipped) = episode_dirs(run)?;
    for dir in dirs {
        let m = read_metrics(&dir)?;
        // Episodes the runner could not run have no trajectory to rescore.
        if m.get("trajectory").is_none() {
            skipped.push(Skipped {
                folder: dir
                    .file_name()
                    .map(|n| n.to_string_lossy().into_owned())
                    .unwrap_or_default(),
                reason: "no trajectory in metrics.json (the runner could not run it?)".into(),
            });
            continue;
        }
        let (r, s) = (num(&m, "rotation_steps"), num(&m, "steps"));
        if r.is_finite() && s.is_finite() {
            rot += r;
            steps += s;
        }
        if s > max_steps as f64 {
            episodes_cut += 1;
        }
        full.push(episode_metrics(&input(&dir, &m, None)?, &params));
        cut.push(episode_metrics(&input(&dir, &m, Some(max_steps))?, &params));
    }
    if full.is_empty() {
        return Err(EvalError::RunFolder {
            path: run.to_path_buf(),
            detail: "no episode with a recorded trajectory".into(),
        });
    }
    let notes = if skipped.is_empty() {
        Vec::new()
    } else {
        let list: Vec<String> = skipped
            .iter()
            .map(|s| format!("{} ({})", s.folder, s.reason))
            .collect();
        vec![format!(
            "{} episode folder(s) left out of the rescore: {}",
            skipped.len(),
            list.join(", ")
        )]
    };
    let report = RescoreReport {
        run: run.to_path_buf(),
        max_steps,
        full: summarize(&full),
        truncated: summarize(&cut),
        rotation_steps: rot,
        steps,
        rotation_share_pct: if steps > 0.0 {
            100.0 * rot / steps
        } else {
            f64::NAN
        },
        episodes_cut,
        episodes: cut,
        skipped,
        notes,
    };
    let path = run.join(format!("rescore-{max_steps}.json"));
    let text = serde_json::to_string_pretty(&report).map_err(|cause| EvalError::Json {
        path: path.clone(),
        cause,
    })?;
    // Renamed over the target, from a temp file created afresh: nothing planted in the
    // folder (a symlink named like the output or its temp file) is written through.
    write_replacing(&path, format!("{text}\n").as_bytes())?;
    Ok(report)
}
