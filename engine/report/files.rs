//! File names shared by the dashboard writer, the GIF option and the viewer, and
//! the `report` entry point that picks the page for a folder.

use std::path::{Path, PathBuf};

use super::ablation_report::is_ablation_dir;
use super::dashboard::render_dashboard;
use super::dashboard_input::DashboardInput;
use super::{ReportError, write_ablation_report, write_episode_viewer, write_eval_report};

/// `<run_dir>/dashboard/step-NNNN.png` for a decision number (the viewer looks here).
pub fn dashboard_path(run_dir: &Path, decision: u32) -> PathBuf {
    run_dir
        .join("dashboard")
        .join(format!("step-{decision:04}.png"))
}

/// Render and save the dashboard of one decision; returns the PNG path.
pub fn save_dashboard(
    run_dir: &Path,
    decision: u32,
    input: &DashboardInput,
) -> Result<PathBuf, ReportError> {
    let path = dashboard_path(run_dir, decision);
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|cause| ReportError::Write {
            what: "dashboard folder",
            path: dir.to_path_buf(),
            cause,
        })?;
    }
    render_dashboard(input)
        .save(&path)
        .map_err(|cause| ReportError::Image {
            what: "dashboard PNG",
            path: path.clone(),
            cause,
        })?;
    Ok(path)
}

/// The run's dashboard PNGs in decision order (input for `write_gif`).
pub fn dashboard_frames(run_dir: &Path) -> Result<Vec<PathBuf>, ReportError> {
    let dir = run_dir.join("dashboard");
    let entries = std::fs::read_dir(&dir).map_err(|cause| ReportError::Read {
        what: "dashboard folder",
        path: dir.clone(),
        cause,
    })?;
    let mut frames: Vec<(u32, PathBuf)> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter_map(|p| {
            let name = p.file_name()?.to_str()?;
            let n = name
                .strip_prefix("step-")?
                .strip_suffix(".png")?
                .parse()
                .ok()?;
            Some((n, p))
        })
        .collect();
    frames.sort();
    Ok(frames.into_iter().map(|(_, p)| p).collect())
}

/// `harnessvln report DIR`: the episode viewer for a run folder (has `events.jsonl`),
/// the evaluation report for an eval folder (has `episodes/`), the ablation report for an
/// `eval --ablate` folder (has `base/`, `mem/`, ... eval folders).
pub fn write_report(dir: &Path) -> Result<PathBuf, ReportError> {
    // A folder that is not there says so, rather than "neither a run nor an eval folder".
    std::fs::read_dir(dir).map_err(|cause| ReportError::Read {
        what: "report folder",
        path: dir.to_path_buf(),
        cause,
    })?;
    if dir.join("events.jsonl").is_file() {
        write_episode_viewer(dir)
    } else if dir.join("episodes").is_dir() {
        write_eval_report(dir)
    } else if is_ablation_dir(dir) {
        write_ablation_report(dir)
    } else {
        Err(ReportError::Invalid {
            what: "report",
            detail: "neither a run folder (events.jsonl), an eval folder (episodes/) nor an ablation folder (base/, mem/, mem-graph/, full/)".into(),
            path: dir.to_path_buf(),
        })
    }
}
