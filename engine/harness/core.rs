use std::cell::RefCell;
use std::collections::{BTreeMap, BTreeSet};
use std::time::{Duration, Instant};

use super::body::Body;
use super::decision_record::DecisionRecord;
use super::faults::{FaultPlan, FaultRule};
use super::history::HistoryStore;
use super::stop_ledger::StopLedger;
use super::targets::Targets;
use super::task::TaskView;
use super::views::{Views, same_pose};
use crate::executor::{ExecutorCounters, FmmExecutor, NavigationExecutor};
use crate::geometry::{AgentMap, disk_free, frontiers};
use crate::graph::{EntityObservation, StGraph};
use crate::memory::{ProgressMemory, ReflectionMemory, SubgoalRef, WorkingMemory};
use crate::record::{DecisionLine, JsonlWriter, RunDir};
use crate::state::{HarnessConfig, IdGen, Pose2, SensorError, SensorTimers, Sensors};

/// Harness component switches, for the paper's cumulative ablation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct Switches {
    pub memory: bool,
    pub graph: bool,
    pub stop_validation: bool,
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

/// A frontier as the planner sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrontierSummary {
    pub xy: [f64; 2],
    pub cells: usize,
    /// With `map.climb_steps`: how far above (+) or below (-) the floor the surfaces at the
    /// frontier are, metres (a staircase's last seen tread); None otherwise.
    pub rise_m: Option<f64>,
}

/// Smallest frontier worth offering, in cells (5 cm cells: 8 cells = 40 cm of boundary).
pub(super) const MIN_FRONTIER_CELLS: usize = 8;

/// What the reachable frontiers depend on: the map's revision and the agent's map cell.
pub(super) type FrontierKey = (u64, [i64; 2]);

/// S_t of the paper: task, observation, pose, progress, event memory, ST graph — plus the
/// sensors, the agent's map and the run's records. It holds state; the tools (engine/tools)
/// and the checks (engine/validate) act on it through its methods; its fields are
/// visible to the harness's own files only. Ground truth is not in
/// here (it lives in `score::Oracle`), and scripts reach it only through the script API.
pub struct Harness {
    pub(super) cfg: HarnessConfig,
    pub(super) switches: Switches,
    pub(super) task: TaskView,
    pub(super) seed: u64,
    /// The world and perception, behind the one boundary (pybullet, or a Rust test world).
    pub(super) sensors: Box<dyn Sensors>,
    pub(super) ids: IdGen,
    pub(super) body: Body,
    pub(super) views: Views,
    pub(super) targets: Targets,
    pub(super) working: WorkingMemory,
    pub(super) progress: ProgressMemory,
    /// The TODO ops the planner's last reply had refused, told back in the next prompt.
    pub(super) todo_rejections: Vec<crate::memory::Rejection>,
    pub(super) reflection: ReflectionMemory,
    /// Ids a TODO completion may cite: observations and successful tool results.
    pub(super) evidence: BTreeSet<String>,
    pub(super) graph: StGraph,
    pub(super) pending_entities: Vec<EntityObservation>,
    pub(super) current_place: Option<String>,
    pub(super) last_subgoal_key: Option<String>,
    pub(super) map: AgentMap,
    /// The cells observation frames have reached (what perception has looked at), as
    /// opposed to `map`, which navigation depth frames update too.
    pub(super) coverage: AgentMap,
    /// The maps of the floors the agent is not on (with `map` and `coverage` of the one it
    /// is on).
    pub(super) floors: super::floors::Floors,
    /// Frontiers keyed by (map revision, the agent's map cell): asked several times per
    /// decision, while the map changes once per step, and reachability depends on both.
    pub(super) frontier_cache: RefCell<Option<(FrontierKey, Vec<FrontierSummary>)>>,
    /// Staircase ends, keyed and asked like the frontiers (stairs_view.rs).
    pub(super) stairs_cache: RefCell<Option<(FrontierKey, Vec<crate::geometry::StairEnd>)>>,
    pub(super) tool_calls: BTreeMap<String, u32>,
    pub(super) faults: FaultPlan,
    pub(super) terminal: Option<Terminal>,
    pub(super) decision: u32,
    pub(super) record: DecisionRecord,
    pub(super) run_dir: Option<RunDir>,
    pub(super) events_log: Option<JsonlWriter>,
    /// The last events.jsonl line, for the dashboard and progress display.
    pub(super) last_line: Option<DecisionLine>,
    pub(super) started: Instant,
    pub(super) timing: Timing,
    pub(super) executor_counters: ExecutorCounters,
    /// F_semantic asks the verifier sensor (the offline planner); an MLLM's verify prompt
    /// is its own double-check.
    pub(super) stop_verifier: bool,
    pub(super) stops: StopLedger,
    /// The map image and recalled views the next plan prompt carries.
    pub(super) planner_images: super::planner_images::PlannerImages,
}

pub struct HarnessInit {
    pub cfg: HarnessConfig,
    pub switches: Switches,
    pub task: TaskView,
    pub sensors: Box<dyn Sensors>,
    pub seed: u64,
    pub faults: FaultPlan,
    pub run_dir: Option<RunDir>,
    pub stop_verifier: bool,
}

#[derive(Debug, thiserror::Error)]
pub enum HarnessError {
    #[error("{0}")]
    Sensor(#[from] SensorError),
    #[error("agent map: {0}")]
    Geometry(#[from] crate::geometry::GeometryError),
    #[error("graph: {0}")]
    Graph(#[from] crate::graph::GraphError),
    #[error("run folder: {0}")]
    Io(#[from] std::io::Error),
    #[error("history image: {0}")]
    Image(#[from] crate::jpeg::ImageError),
    /// A value for the event log or a script did not serialise.
    #[error("serialise: {0}")]
    Json(#[from] serde_json::Error),
}

impl Harness {
    pub fn new(init: HarnessInit) -> Result<Self, HarnessError> {
        let HarnessInit {
            cfg,
            switches,
            task,
            mut sensors,
            seed,
            faults,
            run_dir,
            stop_verifier,
        } = init;
        let pose = sensors.pose()?;
        let z_m = sensors.height()?;
        let map = AgentMap::on_floor(&cfg.map, &cfg.sim, pose.xy(), z_m, z_m)?;
        let coverage = map.clone();
        let graph = StGraph::new(&cfg.graph)?;
        let events_log = match &run_dir {
            Some(dir) => Some(JsonlWriter::open(&dir.file("events.jsonl"))?),
            None => None,
        };
        let mut h = Self {
            body: Body::new(pose, z_m, cfg.sim.max_steps),
            working: WorkingMemory::new(&cfg.memory),
            cfg,
            switches,
            task,
            seed,
            sensors,
            ids: IdGen::default(),
            views: Views::default(),
            targets: Targets::default(),
            progress: ProgressMemory::new(),
            todo_rejections: Vec::new(),
            reflection: ReflectionMemory::new(),
            evidence: BTreeSet::new(),
            graph,
            pending_entities: Vec::new(),
            current_place: None,
            last_subgoal_key: None,
            map,
            coverage,
            floors: super::floors::Floors::new(z_m),
            frontier_cache: RefCell::new(None),
            stairs_cache: RefCell::new(None),
            tool_calls: BTreeMap::new(),
            faults,
            terminal: None,
            decision: 0,
            record: DecisionRecord::default(),
            run_dir,
            events_log,
            last_line: None,
            started: Instant::now(),
            timing: Timing::default(),
            executor_counters: ExecutorCounters::default(),
            stop_verifier,
            stops: StopLedger::default(),
            planner_images: Default::default(),
        };
        h.map.clear_footprint(pose)?;
        Ok(h)
    }

    /// Keep forward-view history for an MLLM planner (the heuristic reads state instead).
    pub fn keep_history(&mut self, store: HistoryStore) {
        self.views.keep_history(store);
    }

    // --- configuration and task -------------------------------------------------------

    pub fn cfg(&self) -> &HarnessConfig {
        &self.cfg
    }
    pub fn stop_verifier(&self) -> bool {
        self.stop_verifier
    }
    pub fn stops(&self) -> &StopLedger {
        &self.stops
    }
    pub fn stops_mut(&mut self) -> &mut StopLedger {
        &mut self.stops
    }
    pub fn switches(&self) -> Switches {
        self.switches
    }
    pub fn task(&self) -> &TaskView {
        &self.task
    }
    /// The episode seed (sensor noise is drawn from it).
    pub fn seed(&self) -> u64 {
        self.seed
    }

    // --- the body ---------------------------------------------------------------------

    pub fn body(&self) -> &Body {
        &self.body
    }
    pub fn pose(&self) -> Pose2 {
        self.body.pose()
    }
    pub fn steps(&self) -> u32 {
        self.body.steps()
    }
    pub fn max_steps(&self) -> u32 {
        self.body.max_steps()
    }
    pub fn budget_left(&self) -> u32 {
        self.body.budget_left()
    }

    // --- observations -----------------------------------------------------------------

    /// Near the step cap the loop asks for a stop itself so a target already reached is not
    /// lost to the budget; the request is checked like any other (only with stop validation,
    /// never inside the cooldown after a rejection). Counted and noted when due.
    pub fn budget_auto_stop_due(&mut self) -> bool {
        let cfg = &self.cfg.stop;
        let left = self.budget_left();
        let steps = self.steps();
        let within =
            |s: Option<u32>| s.is_some_and(|s| steps.saturating_sub(s) < cfg.cooldown_steps);
        // Not inside the cooldown of a rejected stop, nor right after the last auto-stop
        // (the planner's verification may have turned it into another action).
        let cooling =
            within(self.stops.last_rejection_step()) || within(self.stops.last_auto_stop_step());
        let due = self.switches.stop_validation
            && left > 0
            && left <= cfg.budget_auto_stop_steps
            && !cooling
            && self.terminal.is_none();
        if due {
            self.stops.budget_auto_stop(steps);
            self.record.note(
                crate::record::EventNote::new("budget_auto_stop").detail(format!(
                    "{left} steps left: the stop is requested and checked"
                )),
            );
        }
        due
    }
    pub fn views(&self) -> &Views {
        &self.views
    }

    /// The observation is pose-aligned with the agent now: taken here, relative to the
    /// heading the current views are labelled from.
    pub fn is_fresh(&self, observation_id: &str) -> bool {
        self.views
            .meta(observation_id)
            .is_some_and(|o| same_pose(o.agent_pose, self.reference_pose()))
    }

    /// The pose the current views' labels (forward, left, ...) and the planner's directions
    /// are relative to: where the agent stood and faced when the latest views began, while
    /// it has not moved since; else where it is now. The same as the pose unless a novel
    /// observation left the agent facing its last view.
    pub fn reference_pose(&self) -> Pose2 {
        match self.views.latest_reference() {
            Some(r) if !self.observation_stale() => r,
            _ => self.pose(),
        }
    }

    pub fn observation_stale(&self) -> bool {
        match self.views.latest_pose() {
            Some(p) => !same_pose(p, self.pose()) || self.views.latest().is_empty(),
            None => true,
        }
    }

    // --- targets, memory, graph, map ----------------------------------------------------

    pub fn targets(&self) -> &Targets {
        &self.targets
    }
    pub fn targets_mut(&mut self) -> &mut Targets {
        &mut self.targets
    }
    pub fn working(&self) -> &WorkingMemory {
        &self.working
    }
    pub fn working_mut(&mut self) -> &mut WorkingMemory {
        &mut self.working
    }
    pub fn progress(&self) -> &ProgressMemory {
        &self.progress
    }
    /// The TODO ops refused in the planner's last reply (empty once a reply had none).
    pub fn todo_rejections(&self) -> &[crate::memory::Rejection] {
        &self.todo_rejections
    }
    pub fn reflection(&self) -> &ReflectionMemory {
        &self.reflection
    }
    pub fn graph(&self) -> &StGraph {
        &self.graph
    }
    pub fn graph_mut(&mut self) -> &mut StGraph {
        &mut self.graph
    }
    pub fn current_place(&self) -> Option<&str> {
        self.current_place.as_deref()
    }
    /// What observation frames have reached (engine/tools/view_plan.rs asks it).
    pub fn coverage(&self) -> &AgentMap {
        &self.coverage
    }
    pub fn map(&self) -> &AgentMap {
        &self.map
    }

    /// A citable id: an observation or a successful tool result.
    pub fn is_evidence(&self, id: &str) -> bool {
        self.evidence.contains(id)
    }

    /// Frontiers of the agent's own map the executor can reach from here: (centroid, size
    /// in cells), largest first. One the map says cannot be reached is not offered: a
    /// proposal of it would only be refused as `unreachable_on_map`, decision after decision
    /// (furniture leaves unseen pockets behind and under it that stay frontiers).
    pub fn frontiers(&self) -> Vec<FrontierSummary> {
        let pose = self.pose();
        let key = (self.map.revision(), self.map.spec().global_cell(pose.xy()));
        if let Some((k, list)) = self.frontier_cache.borrow().as_ref()
            && *k == key
        {
            return list.clone();
        }
        let list: Vec<FrontierSummary> = frontiers(&self.map, MIN_FRONTIER_CELLS)
            .into_iter()
            .filter(|f| self.reachable_on_map(pose, f.centroid_xy))
            .map(|f| FrontierSummary {
                xy: f.centroid_xy,
                cells: f.size_cells,
                rise_m: self.map.surface_rise_m(&f.cells),
            })
            .collect();
        *self.frontier_cache.borrow_mut() = Some((key, list.clone()));
        list
    }

    /// Would the executor plan from `pose` to `xy`, and does the agent fit where it ends?
    /// (What the validator's reachability check asks of a navigation target.)
    pub(super) fn reachable_on_map(&self, pose: Pose2, xy: [f64; 2]) -> bool {
        let mut executor = FmmExecutor::new(&self.cfg);
        executor
            .begin(&self.map, pose, xy)
            .is_ok_and(|plan| disk_free(&self.map, plan.target_xy, self.cfg.sim.agent_radius_m))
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

    // --- calls, faults, episode end --------------------------------------------------

    /// Count a dispatched call of `tool`; returns its 1-based call number.
    pub fn count_call(&mut self, tool: &str) -> u32 {
        let n = self.tool_calls.entry(tool.to_string()).or_insert(0);
        *n += 1;
        *n
    }

    pub fn tool_calls(&self, tool: &str) -> u32 {
        self.tool_calls.get(tool).copied().unwrap_or(0)
    }

    /// Faults the scenario injects into this call of `tool` (the current call number).
    pub fn take_faults(&mut self, tool: &str) -> Vec<FaultRule> {
        let call = self.tool_calls(tool);
        self.faults.take(tool, call, self.steps())
    }

    /// Faults armed by step only (`call` never matches): the stop tool's own depth read.
    pub fn take_step_faults(&mut self, tool: &str) -> Vec<FaultRule> {
        self.faults.take(tool, u32::MAX, self.steps())
    }

    pub fn terminal(&self) -> Option<&Terminal> {
        self.terminal.as_ref()
    }

    pub fn is_terminal(&self) -> bool {
        self.terminal.is_some()
    }

    /// The agent sent STOP: that ends the episode whatever ended it before in this decision.
    pub fn stopped(&mut self, reason: &str) {
        self.terminal = Some(Terminal {
            stopped: true,
            reason: reason.to_string(),
        });
    }

    /// End the episode (the first reason wins).
    pub fn end(&mut self, stopped: bool, reason: &str) {
        if self.terminal.is_none() {
            self.terminal = Some(Terminal {
                stopped,
                reason: reason.to_string(),
            });
        }
    }

    // --- the decision record and timing --------------------------------------------------

    pub fn decision(&self) -> u32 {
        self.decision
    }
    pub fn record(&self) -> &DecisionRecord {
        &self.record
    }
    pub fn record_mut(&mut self) -> &mut DecisionRecord {
        &mut self.record
    }
    pub fn last_line(&self) -> Option<&DecisionLine> {
        self.last_line.as_ref()
    }
    pub fn executor_counters(&self) -> ExecutorCounters {
        self.executor_counters
    }
    pub fn add_executor_call(&mut self, c: crate::executor::ExecCounters) {
        self.executor_counters.add_call(c);
    }
    pub fn timing(&self) -> Timing {
        self.timing
    }
    pub fn add_planner_time(&mut self, d: Duration) {
        self.timing.planner += d;
    }
    pub fn add_script_time(&mut self, d: Duration) {
        self.timing.script += d;
    }
    pub fn elapsed_s(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }
    pub fn sensor_timers(&self) -> SensorTimers {
        self.sensors.timers()
    }
    pub fn run_dir(&self) -> Option<&RunDir> {
        self.run_dir.as_ref()
    }
}
