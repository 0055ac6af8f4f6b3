use std::collections::{BTreeMap, BTreeSet, VecDeque};
use std::sync::Arc;
use std::time::{Duration, Instant};

use serde_json::{Value, json};

use super::faults::FaultPlan;
use super::task::TaskView;
use crate::geometry::AgentMap;
use crate::graph::{EntityObservation, StGraph};
use crate::memory::{
    FailureKind, NewFailure, ProgressMemory, ReflectionMemory, SubgoalRef, WorkingMemory,
};
use crate::python::{PyDetector, PyTimers, PyToolError, PyWorld};
use crate::record::{JsonlWriter, RunDir};
use crate::state::{Action, Frame, HarnessConfig, IdGen, Observation, Pose2, ViewLabel};
use crate::tools::{Feedback, ToolRegistry};

/// Harness component switches, for the paper's cumulative ablation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct Switches {
    pub memory: bool,
    pub graph: bool,
    pub stop_validation: bool,
}

/// Metadata of an observation kept for the whole episode (frames are kept only for the
/// most recent ones).
#[derive(Debug, Clone, serde::Serialize)]
pub struct ObservationMeta {
    pub id: String,
    pub view: String,
    pub camera_pose: Pose2,
    pub agent_pose: Pose2,
    pub step: u32,
    pub frame_file: Option<String>,
}

/// The last grounding result: a target on a view, with its projected world point.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Grounding {
    pub query: String,
    pub observation_id: String,
    pub view: String,
    pub box_px: [f64; 4],
    pub bbox_2d: [f64; 4],
    pub anchor_px: [u32; 2],
    pub score: f64,
    pub depth_m: Option<f64>,
    pub projected_xy: Option<[f64; 2]>,
    pub entity_id: Option<String>,
    pub step: u32,
}

/// How the episode ended, as far as the agent knows.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Terminal {
    pub stopped: bool,
    pub reason: String,
}

/// Wall time the harness spends waiting on others, so its own share can be reported.
#[derive(Debug, Clone, Copy, Default)]
pub struct Timing {
    pub planner: Duration,
    pub script: Duration,
}

/// The per-decision record being assembled until `update` writes it to events.jsonl.
#[derive(Debug, Clone, Default)]
pub struct DecisionRecord {
    pub observation_ids: Vec<String>,
    pub retrieval: Option<Value>,
    pub planner: Option<Value>,
    pub proposal: Option<Value>,
    pub validation: Option<Value>,
    pub tool: Option<String>,
    pub args: Option<Value>,
    pub feedback: Option<Value>,
    pub stop_checks: Option<Value>,
    pub events: Vec<Value>,
    pub todo_updates: Vec<Value>,
    pub box_px: Option<[f64; 4]>,
    pub script_error: Option<String>,
}

/// S_t of the paper: task, observation, pose, progress, event memory, ST graph — plus the
/// sensors, the agent's map and the run's records. Scripts reach it only through the
/// script API; ground truth is not in here (it lives in `score::Oracle`).
pub struct Harness {
    pub cfg: HarnessConfig,
    pub switches: Switches,
    pub task: TaskView,
    pub(crate) world: PyWorld,
    pub(crate) detector: PyDetector,
    pub seed: u64,
    pub ids: IdGen,
    pub pose: Pose2,
    pub steps: u32,
    pub max_steps: u32,
    pub trajectory: Vec<[f64; 3]>,
    pub rotation_steps: u32,
    pub collisions: u32,
    pub observations: BTreeMap<String, ObservationMeta>,
    frames: VecDeque<(String, Arc<Frame>)>,
    pub latest_views: Vec<String>,
    pub latest_views_pose: Option<Pose2>,
    pub last_grounding: Option<Grounding>,
    pub nav_target: Option<[f64; 2]>,
    /// The point the last navigation was aimed at (e.g. the grounded object), before standoff.
    pub nav_requested: Option<[f64; 2]>,
    pub past_targets: Vec<[f64; 2]>,
    pub planned_path: Vec<[f64; 2]>,
    pub working: WorkingMemory,
    pub progress: ProgressMemory,
    pub reflection: ReflectionMemory,
    pub graph: StGraph,
    pub pending_entities: Vec<EntityObservation>,
    pub current_place: Option<String>,
    pub map: AgentMap,
    pub registry: ToolRegistry,
    pub tool_calls: BTreeMap<String, u32>,
    pub faults: FaultPlan,
    /// Ids a TODO completion may cite: observations and successful tool results.
    pub evidence: BTreeSet<String>,
    pub terminal: Option<Terminal>,
    pub decision: u32,
    pub record: DecisionRecord,
    pub run_dir: Option<RunDir>,
    pub events_log: Option<JsonlWriter>,
    pub started: Instant,
    pub timing: Timing,
    pub executor_counters: ExecutorCounters,
    pub last_subgoal_key: Option<String>,
    /// The last events.jsonl line, for the dashboard and progress display.
    pub last_line: Option<Value>,
    /// Forward-view history for an MLLM planner (None for the heuristic, which reads state).
    pub history: Option<super::history::HistoryStore>,
    /// The plan validation just made for a navigation proposal, reused by dispatch when
    /// nothing changed in between, so one proposal costs one fast march, not two.
    pub validated_plan: std::cell::RefCell<Option<ValidatedPlan>>,
    /// Frontiers keyed by the map revision they were computed for (asked several times per
    /// decision, the map changes once per step).
    pub frontier_cache: std::cell::RefCell<Option<(u64, Vec<FrontierSummary>)>>,
}

/// A frontier as the planner sees it: centroid and size in cells.
pub type FrontierSummary = ([f64; 2], usize);

/// A navigation plan made during validation, valid for one pose, goal and map revision.
#[derive(Debug, Clone)]
pub struct ValidatedPlan {
    pub pose: Pose2,
    pub goal_xy: [f64; 2],
    pub map_revision: u64,
    pub executor: crate::executor::FmmExecutor,
    pub plan: crate::executor::PlanInfo,
}

#[derive(Debug, Clone, Copy, Default, serde::Serialize)]
pub struct ExecutorCounters {
    pub actions: u32,
    pub replans: u32,
    pub collisions: u32,
    pub calls: u32,
}

/// Frames kept in memory for perception; older ones are dropped (their JPEGs stay on disk).
const FRAME_CACHE: usize = 48;

pub struct HarnessInit {
    pub cfg: HarnessConfig,
    pub switches: Switches,
    pub task: TaskView,
    pub world: PyWorld,
    pub detector: PyDetector,
    pub seed: u64,
    pub faults: FaultPlan,
    pub registry: ToolRegistry,
    pub run_dir: Option<RunDir>,
}

#[derive(Debug, thiserror::Error)]
pub enum HarnessError {
    #[error("{0}")]
    Python(#[from] PyToolError),
    #[error("agent map: {0}")]
    Geometry(#[from] crate::geometry::GeometryError),
    #[error("graph: {0}")]
    Graph(#[from] crate::graph::GraphError),
    #[error("run folder: {0}")]
    Io(#[from] std::io::Error),
    #[error("history image: {0}")]
    Image(#[from] crate::jpeg::ImageError),
}

impl Harness {
    pub fn new(init: HarnessInit) -> Result<Self, HarnessError> {
        let HarnessInit {
            cfg,
            switches,
            task,
            mut world,
            detector,
            seed,
            faults,
            registry,
            run_dir,
        } = init;
        let pose = world.pose()?;
        let map = AgentMap::new(&cfg.map, &cfg.sim, pose.xy())?;
        let graph = StGraph::new(&cfg.graph)?;
        let events_log = match &run_dir {
            Some(dir) => Some(JsonlWriter::open(&dir.file("events.jsonl"))?),
            None => None,
        };
        let mut h = Self {
            max_steps: cfg.sim.max_steps,
            working: WorkingMemory::new(&cfg.memory),
            cfg,
            switches,
            task,
            world,
            detector,
            seed,
            ids: IdGen::default(),
            pose,
            steps: 0,
            trajectory: vec![[pose.x_m, pose.y_m, 0.0]],
            rotation_steps: 0,
            collisions: 0,
            observations: BTreeMap::new(),
            frames: VecDeque::new(),
            latest_views: Vec::new(),
            latest_views_pose: None,
            last_grounding: None,
            nav_target: None,
            nav_requested: None,
            past_targets: Vec::new(),
            planned_path: Vec::new(),
            progress: ProgressMemory::new(),
            reflection: ReflectionMemory::new(),
            graph,
            pending_entities: Vec::new(),
            current_place: None,
            map,
            registry,
            tool_calls: BTreeMap::new(),
            faults,
            evidence: BTreeSet::new(),
            terminal: None,
            decision: 0,
            record: DecisionRecord::default(),
            run_dir,
            events_log,
            started: Instant::now(),
            timing: Timing::default(),
            executor_counters: ExecutorCounters::default(),
            last_subgoal_key: None,
            last_line: None,
            history: None,
            validated_plan: std::cell::RefCell::new(None),
            frontier_cache: std::cell::RefCell::new(None),
        };
        h.map.clear_footprint(pose)?;
        Ok(h)
    }

    pub fn elapsed_s(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }

    pub fn py_timers(&self) -> PyTimers {
        self.world.timers
    }

    pub fn budget_left(&self) -> u32 {
        self.max_steps.saturating_sub(self.steps)
    }

    /// Send one action to the world, count it, track the trajectory. `rotation` marks
    /// observation turns so the summary can report their share of steps.
    pub fn env_step(&mut self, action: Action, rotation: bool) -> Result<bool, PyToolError> {
        let result = self.world.step(action)?;
        self.steps += 1;
        if rotation {
            self.rotation_steps += 1;
        }
        if result.collided {
            self.collisions += 1;
        }
        self.pose = result.pose;
        self.trajectory.push([self.pose.x_m, self.pose.y_m, 0.0]);
        if self.steps >= self.max_steps && self.terminal.is_none() && action != Action::Stop {
            self.terminal = Some(Terminal {
                stopped: false,
                reason: "step_budget".into(),
            });
        }
        Ok(result.collided)
    }

    /// Render at the current pose and register it as an observation.
    pub fn capture(
        &mut self,
        view: ViewLabel,
        agent_pose: Pose2,
        save_frame: bool,
    ) -> Result<Observation, HarnessError> {
        let frame = Arc::new(self.world.render()?);
        let id = self.ids.observation();
        let obs = Observation {
            id: id.clone(),
            view,
            camera_pose: self.pose,
            agent_pose,
            step: self.steps,
            frame: frame.clone(),
        };
        self.map.integrate_observation(&obs)?;
        let frame_file = match (&self.run_dir, save_frame) {
            (Some(dir), true) => {
                Some(dir.write_frame_jpeg(&id, frame.width, frame.height, &frame.rgb)?)
            }
            _ => None,
        };
        self.observations.insert(
            id.clone(),
            ObservationMeta {
                id: id.clone(),
                view: view.name(),
                camera_pose: self.pose,
                agent_pose,
                step: self.steps,
                frame_file,
            },
        );
        self.evidence.insert(id.clone());
        if view == ViewLabel::Forward
            && let Some(history) = self.history.as_mut()
        {
            history.offer(self.steps, &id, &frame)?;
        }
        self.frames.push_back((id, frame));
        while self.frames.len() > FRAME_CACHE {
            self.frames.pop_front();
        }
        Ok(obs)
    }

    pub fn frame(&self, id: &str) -> Option<Arc<Frame>> {
        self.frames
            .iter()
            .rev()
            .find(|(fid, _)| fid == id)
            .map(|(_, f)| f.clone())
    }

    /// The observation is pose-aligned with the agent now (same place, same heading).
    pub fn is_fresh(&self, observation_id: &str) -> bool {
        self.observations
            .get(observation_id)
            .is_some_and(|o| same_pose(o.agent_pose, self.pose))
    }

    pub fn observation_stale(&self) -> bool {
        match self.latest_views_pose {
            Some(p) => !same_pose(p, self.pose) || self.latest_views.is_empty(),
            None => true,
        }
    }

    pub fn active_subgoal_ref(&self) -> Option<SubgoalRef> {
        self.progress.active_or_next().map(|t| SubgoalRef {
            todo_id: t.todo_id.clone(),
            text: t.text.clone(),
        })
    }

    /// Subgoal text for retrieval and failure annotations (the task when there are no TODOs).
    pub fn subgoal_text(&self) -> String {
        self.active_subgoal_ref()
            .map(|s| s.text)
            .unwrap_or_else(|| self.task.summary())
    }

    pub fn subgoal_key(&self) -> String {
        self.active_subgoal_ref()
            .map(|s| s.todo_id)
            .unwrap_or_else(|| "task".into())
    }

    /// Record a failure in reflection memory (always: it is the authoritative trace) and
    /// note it in this decision's events.
    pub fn record_failure(
        &mut self,
        kind: FailureKind,
        feedback: Value,
        observation_id: Option<String>,
        detail: &str,
    ) -> String {
        let failure = NewFailure {
            kind,
            subgoal: self.active_subgoal_ref(),
            location: self.pose,
            step: self.steps,
            t_s: self.elapsed_s(),
            feedback,
            observation_id,
            detail: detail.to_string(),
        };
        let event_id = self
            .reflection
            .record(&mut self.ids, failure)
            .event_id
            .clone();
        self.record
            .events
            .push(json!({"kind": kind.as_str(), "event_id": event_id, "detail": detail}));
        event_id
    }

    /// A successful tool result becomes citable evidence under a fresh event id.
    pub fn register_result(&mut self, feedback: &mut Feedback) {
        if feedback.is_ok() {
            let id = self.ids.event();
            self.evidence.insert(id.clone());
            feedback.evidence_ids.push(id);
        }
    }

    pub fn count_call(&mut self, tool: &str) -> u32 {
        let n = self.tool_calls.entry(tool.to_string()).or_insert(0);
        *n += 1;
        *n
    }
}

/// Same place and heading, within what one action cannot produce.
pub fn same_pose(a: Pose2, b: Pose2) -> bool {
    let dyaw = crate::state::normalize_angle(a.yaw_rad - b.yaw_rad).abs();
    a.dist_to(b.xy()) < 0.05 && dyaw < 1f64.to_radians()
}
