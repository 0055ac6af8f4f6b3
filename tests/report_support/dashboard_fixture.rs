//! A realistic dashboard input: a two-room map at 5 cm cells, a camera frame with a
//! chair-like box, a trajectory through the door, TODOs in every status.

use harnessvln::report::{
    CELL_FREE, CELL_OCCUPIED, CheckResult, DashboardInput, HarnessView, MapGrid, NavMapView,
    RgbView, RunStatus, StopCheckView, TaskView, TodoView,
};
use harnessvln::state::Pose2;

pub fn camera_frame(w: u32, h: u32, shade: u8) -> Vec<u8> {
    let mut rgb = Vec::with_capacity((w * h * 3) as usize);
    for v in 0..h {
        for u in 0..w {
            let floor = v > h / 2;
            let chair = u > w / 2 && u < w / 2 + w / 6 && v > h / 3 && v < h * 3 / 4;
            let px = if chair {
                [150, 75, 25]
            } else if floor {
                [120 + (v * 60 / h) as u8, 110, 95]
            } else {
                [shade, 215u8.saturating_sub((u * 40 / w) as u8), 200]
            };
            rgb.extend_from_slice(&px);
        }
    }
    rgb
}

pub fn two_room_grid() -> MapGrid {
    let (w, h, cell_m) = (180u32, 80u32, 0.05);
    let mut cells = vec![0u8; (w * h) as usize];
    for j in 0..h {
        for i in 0..w {
            let x = f64::from(i) * cell_m;
            let y = f64::from(j) * cell_m;
            let wall = j < 2
                || j >= h - 2
                || i < 2
                || i >= w - 2
                || ((99..101).contains(&i) && !(36..54).contains(&j));
            // Explored: the first room fully, the second partly.
            let explored = x < 5.6 || (x < 7.5 && y < 2.6);
            let c = if wall && (explored || x < 7.6) {
                CELL_OCCUPIED
            } else if explored {
                CELL_FREE
            } else {
                0
            };
            cells[(j * w + i) as usize] = c;
        }
    }
    MapGrid {
        width: w,
        height: h,
        cell_m,
        origin: [0.0, 0.0],
        cells,
    }
}

pub fn dashboard_input() -> DashboardInput {
    let (w, h) = (640, 480);
    let trajectory: Vec<[f64; 2]> = (0..=40)
        .map(|k| {
            let t = f64::from(k) / 40.0;
            [1.0 + 5.5 * t, 1.0 + 1.0 * (t * 3.0).min(1.0)]
        })
        .collect();
    DashboardInput {
        status: RunStatus {
            planner: "heuristic (offline)".into(),
            episode_id: "smoke-objectnav-next-room".into(),
            decision: 7,
            step: 36,
            max_steps: 500,
            action: "navigate_to pl-0003".into(),
            goal_distance_m: Some(1.84),
        },
        rgb: RgbView {
            width: w,
            height: h,
            rgb: camera_frame(w, h, 190),
            box_px: Some([330.0, 165.0, 428.0, 355.0]),
            box_label: "chair 0.91".into(),
        },
        map: NavMapView {
            grid: two_room_grid(),
            trajectory,
            current_target: Some([7.5, 3.0]),
            past_targets: vec![[3.0, 1.5], [5.0, 2.2]],
            path: vec![[6.5, 2.0], [7.0, 2.5], [7.4, 2.9]],
            frontiers: vec![[7.6, 2.8], [8.2, 1.2], [4.8, 3.6]],
            agent: Some(Pose2::new(6.5, 2.0, 0.6)),
        },
        harness: HarnessView {
            decision: "planner proposed navigate_to the chair seen in ob-000031; accepted".into(),
            validation: "accepted (ok)".into(),
            stop_checks: vec![
                StopCheckView {
                    name: "semantic".into(),
                    result: CheckResult::Pass,
                    value: "chair, score 0.91".into(),
                },
                StopCheckView {
                    name: "geometric".into(),
                    result: CheckResult::Fail,
                    value: "depth median 2.91 m > 2.5 m (std 0.04 m)".into(),
                },
                StopCheckView {
                    name: "progress".into(),
                    result: CheckResult::NotRun,
                    value: "-".into(),
                },
            ],
            places: 6,
            entities: 4,
            edges: 11,
            failure_annotations: 1,
            executor_actions: 29,
            executor_replans: 2,
            executor_collisions: 1,
        },
        task: TaskView {
            kind: "objectnav".into(),
            text: "chair".into(),
            action: "navigate_to {\"target\": \"en-0002\", \"evidence\": [\"ob-000031\"]}".into(),
        },
        todos: vec![
            TodoView {
                id: "todo-1".into(),
                text: "Leave the living room through the door on the right".into(),
                status: "completed".into(),
                evidence_ids: vec!["ob-000012".into(), "ev-000009".into()],
            },
            TodoView {
                id: "todo-2".into(),
                text: "Find the chair in the kitchen and approach it".into(),
                status: "active".into(),
                evidence_ids: vec!["ob-000031".into()],
            },
            TodoView {
                id: "todo-3".into(),
                text: "Verify the chair with fresh depth, then request stop".into(),
                status: "pending".into(),
                evidence_ids: vec![],
            },
            TodoView {
                id: "todo-4".into(),
                text: "Check the look-alike stool near the plant".into(),
                status: "failed".into(),
                evidence_ids: vec!["ev-000004".into()],
            },
        ],
    }
}
