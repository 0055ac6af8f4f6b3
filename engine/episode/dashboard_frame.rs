use serde_json::Value;

use crate::harness::Harness;
use crate::record::RunDir;
use crate::report::{
    CheckResult, DashboardInput, HarnessView, MapGrid, NavMapView, RgbView, RunStatus,
    StopCheckView, TaskView, TodoView, action_line, render_dashboard,
};
use crate::score::Oracle;

/// Poses within this height of the active floor are drawn on its map (the flight's lower or
/// upper half), metres.
const TRAJECTORY_BAND_M: f64 = 0.9;

fn check(name: &str, v: Option<&Value>, value: String) -> StopCheckView {
    let result = match v.and_then(Value::as_bool) {
        Some(true) => CheckResult::Pass,
        Some(false) => CheckResult::Fail,
        None => CheckResult::NotRun,
    };
    StopCheckView {
        name: name.into(),
        result,
        value,
    }
}

fn fmt_m(v: Option<&Value>) -> String {
    v.and_then(Value::as_f64)
        .map(|d| format!("{d:.2} m"))
        .unwrap_or_else(|| "-".into())
}

/// The agent's map as the dashboard (and the planner's map image) draws it: its own
/// occupancy grid, trajectory, targets, planned path, frontiers and pose. After several
/// floors it is the active floor's map, titled with the floor, with the trajectory on it.
pub(super) fn nav_map_view(h: &Harness) -> NavMapView {
    let spec = h.map().spec();
    let grid = MapGrid {
        width: spec.width as u32,
        height: spec.height as u32,
        cell_m: spec.cell_m,
        origin: spec.min_xy(),
        cells: h.map().cells().iter().map(|c| *c as u8).collect(),
    };
    let floors = h.floors();
    let several = h.map().climbs_steps() && floors.several();
    // Poses on another floor would be drawn over this floor's rooms.
    let on_this_floor = |p: &&[f64; 3]| !several || (p[2] - floors.z_m()).abs() < TRAJECTORY_BAND_M;
    NavMapView {
        grid,
        trajectory: h
            .body()
            .trajectory()
            .iter()
            .filter(on_this_floor)
            .map(|p| [p[0], p[1]])
            .collect(),
        floor: several.then(|| floors.label()),
        current_target: h.targets().nav_target(),
        past_targets: h.targets().past_targets().to_vec(),
        path: h.targets().planned_path().to_vec(),
        frontiers: h.frontiers().into_iter().map(|f| f.xy).collect(),
        agent: Some(h.pose()),
    }
}

/// Fill the dashboard from the harness after a decision (the goal distance comes from the
/// evaluator and is drawn as a diagnostic).
pub fn dashboard_input(h: &Harness, oracle: &Oracle) -> DashboardInput {
    let line = h.last_line();
    let tool = line
        .and_then(|l| l.tool.clone())
        .unwrap_or_else(|| "-".into());
    let no_args = Value::Null;
    let action = action_line(
        &tool,
        line.and_then(|l| l.args.as_ref()).unwrap_or(&no_args),
    );
    // The view the grounding box was found on, when it is among the latest views: the box
    // belongs to that frame, not to the first view of the set.
    let latest = h.views().latest();
    let grounded = h
        .targets()
        .grounding()
        .map(|g| &g.observation_id)
        .filter(|id| latest.contains(id));
    let frame_id = grounded.or(latest.first()).cloned();
    let rgb = frame_id
        .as_ref()
        .and_then(|id| h.views().frame(id))
        .map(|f| RgbView {
            width: f.width,
            height: f.height,
            rgb: f.rgb.clone(),
            box_px: h
                .targets()
                .grounding()
                .filter(|g| Some(&g.observation_id) == frame_id.as_ref())
                .map(|g| g.box_px),
            box_label: h
                .targets()
                .grounding()
                .map(|g| g.query.clone())
                .unwrap_or_default(),
        });
    let stop = line.and_then(|l| l.stop_checks.as_ref());
    let stop_checks = match stop {
        Some(s) if s.is_object() => vec![
            check("semantic", s.get("semantic"), String::new()),
            check(
                "geometric",
                s.get("geometric"),
                format!(
                    "{}: {} (std {}), proj {}",
                    s.get("mode").and_then(Value::as_str).unwrap_or("-"),
                    fmt_m(s.get("depth_median_m")),
                    fmt_m(s.get("depth_std_m")),
                    fmt_m(s.get("projected_dist_m"))
                ),
            ),
            check("progress", s.get("progress"), String::new()),
        ],
        _ => Vec::new(),
    };
    let counts = h.graph().counts();
    let validation = line
        .and_then(|l| l.validation.as_ref())
        .map(|v| format!("{} {}", v.reason, v.detail))
        .unwrap_or_default();
    let feedback = line
        .and_then(|l| l.feedback.as_ref())
        .map(|f| f.status.as_str())
        .unwrap_or("-");
    DashboardInput {
        status: RunStatus {
            planner: line
                .and_then(|l| l.planner.as_ref())
                .and_then(|p| p.get("kind"))
                .and_then(Value::as_str)
                .unwrap_or("heuristic")
                .to_string(),
            episode_id: h
                .run_dir()
                .and_then(|d| d.root.file_name())
                .map(|n| n.to_string_lossy().to_string())
                .unwrap_or_default(),
            decision: h.decision(),
            step: h.steps(),
            max_steps: h.max_steps(),
            action: action.clone(),
            goal_distance_m: Some(oracle.goal_distance(h.pose())),
        },
        rgb: rgb.unwrap_or_default(),
        map: nav_map_view(h),
        harness: HarnessView {
            decision: format!("{tool} -> {feedback}"),
            validation,
            stop_checks,
            places: counts.places as u32,
            entities: counts.entities as u32,
            edges: counts.edges as u32,
            failure_annotations: counts.failure_annotations as u32,
            executor_actions: h.executor_counters().actions,
            executor_replans: h.executor_counters().replans,
            executor_collisions: h.executor_counters().collisions,
        },
        task: TaskView {
            kind: h.task().kind.clone(),
            text: h.task().summary(),
            action,
        },
        todos: h
            .progress()
            .items()
            .iter()
            .map(|t| TodoView {
                id: t.todo_id.clone(),
                text: t.text.clone(),
                status: t.status.as_str().to_string(),
                evidence_ids: t.evidence_ids.clone(),
            })
            .collect(),
    }
}

/// Why a dashboard frame was not written.
#[derive(Debug, thiserror::Error)]
pub enum DashboardError {
    #[error("{0}")]
    Folder(std::io::Error),
    #[error("{}: {cause}", .path.display())]
    Save {
        path: std::path::PathBuf,
        cause: image::ImageError,
    },
}

/// Write `dashboard/step-NNNN.png` for the decision just recorded.
pub fn write_dashboard(
    h: &Harness,
    oracle: &Oracle,
    run_dir: &RunDir,
) -> Result<(), DashboardError> {
    let img = render_dashboard(&dashboard_input(h, oracle));
    let path = run_dir.file(&format!("dashboard/step-{:04}.png", h.decision()));
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).map_err(DashboardError::Folder)?;
    }
    img.save(&path)
        .map_err(|cause| DashboardError::Save { path, cause })
}

#[cfg(test)]
mod tests {
    use super::nav_map_view;
    use crate::harness::FaultPlan;
    use crate::harness::test_support::{harness_config, objectnav, stair_room, test_config};
    use crate::state::Action;

    #[test]
    fn upstairs_the_map_panel_names_the_floor_and_draws_only_its_poses() {
        let mut cfg = test_config();
        cfg.map.climb_steps = true;
        let mut h = harness_config(stair_room(), objectnav("bed"), FaultPlan::default(), cfg);
        assert_eq!(
            nav_map_view(&h).floor,
            None,
            "one floor: the title as before"
        );
        // Up the flight and five flat moves on (floor_tests.rs walks it move by move).
        for _ in 0..19 {
            h.env_step(Action::MoveForward, false).expect("step");
        }
        assert_eq!(h.floors().label(), "floor 1 (z 2.80 m)");
        let view = nav_map_view(&h);
        assert_eq!(view.floor.as_deref(), Some("floor 1 (z 2.80 m)"));
        // The ground floor's poses (x below 2.1 m) and the flight's lower half are left out.
        assert!(!view.trajectory.is_empty());
        assert!(
            view.trajectory.iter().all(|p| p[0] > 3.5),
            "{:?}",
            view.trajectory
        );
    }
}
