//! The planner state: one typed, serialised view of what a planner decides from — pose,
//! task, TODOs, offered actions, candidates (the retrieval set), refused look-alikes,
//! vanished hypotheses, cooldowns and vocabulary. The prompt flows build their text from it
//! and hand it on as the context's `state`; the offline planner
//! (`scripts/planners/heuristic.rhai`) reads nothing else. The constants a planner needs
//! come from the configuration and the shared vocabulary file, not from copies in scripts.
//!
//! It lives above the harness because it joins the harness's own state with what the layers
//! above it hold: the tool registry's offered actions and the retrieval set the loop
//! fetched. The read-only views of the script API (`h.pose()`, `h.frontiers()`, ...) are
//! the same types, so a getter and the state cannot drift apart. Like the rest of the
//! script API it reads no ground truth.

use std::borrow::Cow;

use serde::Serialize;
use serde_json::Value;

use crate::harness::TaskView;
use crate::harness::{Grounding, Harness, NotTarget, Vanished, stairs_direction};
use crate::memory::{FeedbackRecord, TargetHypothesis, TodoItem};
use crate::tools::{ToolRegistry, offered_actions};
use crate::validate::OfferedAction;

/// `h.state(memory)`: the state the prompt flows and the offline planner share. Key names
/// are the ones scripts read (`s.task`, `s.recent`, `s.cooldowns.stop_steps`, ...).
#[derive(Debug, Serialize)]
pub struct PlannerState<'a> {
    pub task: &'a TaskView,
    pub pose: PoseView,
    pub steps: u32,
    pub budget_left: u32,
    /// The TODO list as events.jsonl records it.
    pub todos: &'a [TodoItem],
    /// The active subgoal, or the task itself without TODOs.
    pub active: ActiveSubgoal<'a>,
    pub offered: Vec<OfferedAction>,
    pub frontiers: Vec<FrontierView>,
    /// Which floor the agent is on; null unless the map climbs steps (`map.climb_steps`).
    pub floor: Option<FloorView>,
    /// Staircases seen, by their far ends (absent when none: maps that climb steps only).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub stairs: Vec<StairsView>,
    pub grounding: Option<GroundingView<'a>>,
    /// The target hypothesis of working memory.
    pub target: Option<&'a TargetHypothesis>,
    /// The last tool feedback (kept without event memory too).
    pub last_feedback: Option<&'a Value>,
    /// Recent tool feedback, oldest first; only the last one without event memory.
    pub recent: Vec<&'a FeedbackRecord>,
    /// The current views.
    pub views: Vec<ViewRef<'a>>,
    /// The retrieval set's place ids (`memory.place_ids`); null without one.
    pub places: Option<&'a Value>,
    /// The retrieval set's places with their entities and failures (`memory.places`): the
    /// candidates to return to; null without one.
    pub retrieved: Option<&'a Value>,
    /// Objects the stop verifier refused as not the target.
    pub not_targets: &'a [NotTarget],
    /// The `pl-` places backtracked to this episode, in order.
    pub backtracked: &'a [String],
    /// Target hypotheses an approach arrived at and did not find again.
    pub vanished: &'a [Vanished],
    pub decision: u32,
    pub cooldowns: Cooldowns,
    pub vocabulary: PlannerVocabulary,
}

/// The harness's cooldowns, in steps (config `stop.cooldown_steps`).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Cooldowns {
    /// After a refused stop, requests within this many steps are refused unmeasured.
    pub stop_steps: u32,
}

/// Words a planner recognises, from `python_tools/vocabulary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct PlannerVocabulary {
    /// The names a route instruction refers to a landmark by (whole words).
    pub landmarks: &'static [&'static str],
}

impl PlannerVocabulary {
    pub fn shared() -> Self {
        Self {
            landmarks: crate::bench::landmark_names(),
        }
    }
}

/// `h.pose()`: metres and degrees.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct PoseView {
    pub x: f64,
    pub y: f64,
    pub yaw_deg: f64,
}

impl PoseView {
    pub fn of(h: &Harness) -> Self {
        let p = h.pose();
        Self {
            x: p.x_m,
            y: p.y_m,
            yaw_deg: p.yaw_rad.to_degrees(),
        }
    }
}

/// `h.active_subgoal()`: the active (or next pending) TODO, or the task as one subgoal.
#[derive(Debug, Clone, Serialize)]
pub struct ActiveSubgoal<'a> {
    pub todo_id: &'a str,
    pub text: Cow<'a, str>,
    pub kind: &'a str,
    pub status: &'a str,
}

impl<'a> ActiveSubgoal<'a> {
    pub fn of(h: &'a Harness) -> Self {
        match h.progress().active_or_next() {
            Some(t) => Self {
                todo_id: &t.todo_id,
                text: Cow::Borrowed(&t.text),
                kind: &t.kind,
                status: t.status.as_str(),
            },
            None => Self {
                todo_id: "task",
                text: Cow::Owned(h.task().summary()),
                kind: "task",
                status: "active",
            },
        }
    }
}

/// One frontier of `h.frontiers()`, largest first.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct FrontierView {
    pub index: usize,
    pub x: f64,
    pub y: f64,
    pub cells: usize,
    pub dist_m: f64,
    /// "up" or "down" on a staircase (maps that climb steps only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stairs: Option<&'static str>,
}

impl FrontierView {
    pub fn list(h: &Harness) -> Vec<Self> {
        let pose = h.pose();
        h.frontiers()
            .iter()
            .enumerate()
            .map(|(index, f)| Self {
                index,
                x: f.xy[0],
                y: f.xy[1],
                cells: f.cells,
                dist_m: pose.dist_to(f.xy),
                stairs: stairs_direction(f.rise_m),
            })
            .collect()
    }
}

/// One staircase of `s.stairs`: `navigate_to {stairs: index}` walks to its far end.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct StairsView {
    pub index: usize,
    pub x: f64,
    pub y: f64,
    /// "up" or "down".
    pub direction: &'static str,
    /// How far the far end seen is above or below this floor, metres (positive).
    pub height_m: f64,
    pub dist_m: f64,
}

impl StairsView {
    pub fn list(h: &Harness) -> Vec<Self> {
        let pose = h.pose();
        h.stairs()
            .iter()
            .enumerate()
            .map(|(index, s)| Self {
                index,
                x: s.xy[0],
                y: s.xy[1],
                direction: if s.rise_m > 0.0 { "up" } else { "down" },
                height_m: s.rise_m.abs(),
                dist_m: pose.dist_to(s.xy),
            })
            .collect()
    }
}

/// `s.floor`: the floor the agent's active map is of, and the floors walked so far.
#[derive(Debug, Clone, Serialize)]
pub struct FloorView {
    /// "floor 1 (z 2.80 m)", or "stairs (z 1.93 m)" on the way between floors.
    pub label: String,
    /// The floor number memory files places under (the start's is 0; on the stairs, the
    /// floor left): `place.floor` of the retrieval set compares with it.
    pub number: usize,
    /// On a provisional map of the stairs, between floors.
    pub on_stairs: bool,
    /// The active map's floor height and the start's, metres.
    pub z_m: f64,
    pub start_z_m: f64,
    /// Heights of the floors walked, lowest first.
    pub known_z_m: Vec<f64>,
    /// Floor changes so far.
    pub changes: u32,
    /// The floors walked that the agent is not on, with the frontier cells each has left
    /// (a search that has used up this floor goes back to one).
    pub parked: Vec<ParkedFloorView>,
}

/// One entry of `s.floor.parked`.
#[derive(Debug, Clone, Serialize)]
pub struct ParkedFloorView {
    pub z_m: f64,
    pub frontier_cells: usize,
}

impl FloorView {
    pub fn of(h: &Harness) -> Option<Self> {
        if !h.map().climbs_steps() {
            return None;
        }
        let f = h.floors();
        Some(Self {
            label: f.label(),
            number: f.number(),
            on_stairs: f.on_stairs(),
            z_m: f.z_m(),
            start_z_m: f.start_z_m(),
            known_z_m: f.known_z_m(),
            changes: f.changes(),
            parked: f
                .parked()
                .into_iter()
                .map(|p| ParkedFloorView {
                    z_m: p.z_m,
                    frontier_cells: p.frontier_cells,
                })
                .collect(),
        })
    }
}

/// `h.last_grounding()`: the last grounding and whether its view is fresh (taken where
/// the agent stands).
#[derive(Debug, Clone, Serialize)]
pub struct GroundingView<'a> {
    #[serde(flatten)]
    pub grounding: &'a Grounding,
    pub fresh: bool,
}

impl<'a> GroundingView<'a> {
    pub fn of(h: &'a Harness) -> Option<Self> {
        h.targets().grounding().map(|g| Self {
            grounding: g,
            fresh: h.is_fresh(&g.observation_id),
        })
    }
}

/// One current view of `h.latest_views()`.
#[derive(Debug, Clone, Serialize)]
pub struct ViewRef<'a> {
    pub observation_id: &'a str,
    pub view: &'a str,
    pub step: u32,
    pub frame: Option<&'a str>,
}

impl<'a> ViewRef<'a> {
    pub fn latest(h: &'a Harness) -> Vec<Self> {
        h.views()
            .latest()
            .iter()
            .filter_map(|id| h.views().meta(id))
            .map(|o| Self {
                observation_id: &o.id,
                view: &o.view,
                step: o.step,
                frame: o.frame_file.as_deref(),
            })
            .collect()
    }
}

/// One place of `h.places()`.
#[derive(Debug, Clone, Serialize)]
pub struct PlaceView<'a> {
    pub place_id: &'a str,
    pub x: f64,
    pub y: f64,
    pub last_seen: u32,
    pub visits: u32,
}

impl<'a> PlaceView<'a> {
    pub fn list(h: &'a Harness) -> Vec<Self> {
        h.graph()
            .places()
            .map(|p| Self {
                place_id: &p.place_id,
                x: p.position[0],
                y: p.position[1],
                last_seen: p.last_seen,
                visits: p.visits,
            })
            .collect()
    }
}

/// `h.recent_feedback()`: oldest first; without event memory only the last feedback is
/// known.
pub fn recent_feedback(h: &Harness) -> Vec<&FeedbackRecord> {
    let mut list: Vec<&FeedbackRecord> = h.working().feedback().collect();
    if !h.switches().memory {
        list = list.split_off(list.len().saturating_sub(1));
    }
    list
}

/// The retrieval set a prompt flow was given (`h.retrieve(goal)`'s map), as far as the
/// state carries it.
#[derive(Debug, Clone, Copy, Default)]
pub struct Retrieval<'a> {
    pub place_ids: Option<&'a Value>,
    pub places: Option<&'a Value>,
}

impl<'a> Retrieval<'a> {
    /// From the map `h.retrieve` returned; a key it lacks is null in the state, as a
    /// missing property reads `()` in a script.
    pub fn from_map(memory: &'a Value) -> Self {
        Self {
            place_ids: memory.get("place_ids"),
            places: memory.get("places"),
        }
    }
}

impl<'a> PlannerState<'a> {
    pub fn of(h: &'a Harness, tools: &ToolRegistry, retrieval: Retrieval<'a>) -> Self {
        let working = h.working();
        let stops = h.stops();
        PlannerState {
            task: h.task(),
            pose: PoseView::of(h),
            steps: h.steps(),
            budget_left: h.budget_left(),
            todos: h.progress().items(),
            active: ActiveSubgoal::of(h),
            offered: offered_actions(h, tools),
            frontiers: FrontierView::list(h),
            floor: FloorView::of(h),
            stairs: StairsView::list(h),
            grounding: GroundingView::of(h),
            target: working.target(),
            last_feedback: working.last_feedback().map(|f| &f.feedback),
            recent: recent_feedback(h),
            views: ViewRef::latest(h),
            places: retrieval.place_ids,
            retrieved: retrieval.places,
            not_targets: stops.not_targets(),
            backtracked: stops.backtrack_places(),
            vanished: h.targets().vanished(),
            decision: h.decision(),
            cooldowns: Cooldowns {
                stop_steps: h.cfg().stop.cooldown_steps,
            },
            vocabulary: PlannerVocabulary::shared(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_vocabulary_is_the_shared_files_and_names_whole_landmarks() {
        let v = serde_json::to_value(PlannerVocabulary::shared()).unwrap();
        let landmarks = v["landmarks"].as_array().unwrap();
        assert!(landmarks.contains(&serde_json::json!("teddy bear")));
        assert!(landmarks.contains(&serde_json::json!("armchair")));
        assert!(landmarks.iter().all(|w| {
            let w = w.as_str().unwrap();
            !w.is_empty() && w.trim() == w && w == w.to_lowercase()
        }));
    }

    #[test]
    fn views_serialise_to_the_shapes_scripts_read() {
        let pose = PoseView {
            x: 1.0,
            y: 2.5,
            yaw_deg: 90.0,
        };
        assert_eq!(
            serde_json::to_value(pose).unwrap(),
            serde_json::json!({"x": 1.0, "y": 2.5, "yaw_deg": 90.0})
        );
        let active = ActiveSubgoal {
            todo_id: "task",
            text: Cow::Owned("Find a chair.".into()),
            kind: "task",
            status: "active",
        };
        assert_eq!(
            serde_json::to_value(active).unwrap(),
            serde_json::json!({"todo_id": "task", "text": "Find a chair.", "kind": "task", "status": "active"})
        );
        let g = Grounding {
            query: "chair".into(),
            observation_id: "ob-000001".into(),
            view: "forward".into(),
            box_px: [1.0, 2.0, 3.0, 4.0],
            bbox_2d: [10.0, 20.0, 30.0, 40.0],
            anchor_px: [2, 3],
            score: 0.9,
            depth_m: None,
            projected_xy: Some([1.0, 2.0]),
            entity_id: None,
            step: 4,
            vanished_before: false,
        };
        let mut expected = serde_json::to_value(&g).unwrap();
        expected["fresh"] = serde_json::json!(true);
        let view = GroundingView {
            grounding: &g,
            fresh: true,
        };
        assert_eq!(serde_json::to_value(view).unwrap(), expected);
        let v = ViewRef {
            observation_id: "ob-000002",
            view: "left",
            step: 3,
            frame: None,
        };
        assert_eq!(
            serde_json::to_value(v).unwrap(),
            serde_json::json!({"observation_id": "ob-000002", "view": "left", "step": 3, "frame": null})
        );
    }
}
