//! Start-up of an episode's simulation: the Python world (and, apart from it, its ground
//! truth), the oracle that alone reads that truth, and the harness over the sensors (the
//! world and its detector).

use serde_json::{Value, json};

use super::error::RunError;
use crate::harness::{FaultPlan, FaultRule, Harness, HarnessInit, Switches, TaskView};
use crate::python::{PyGroundTruth, PySensors, PyWorld, RendererStatus};
use crate::record::RunDir;
use crate::scenario::Scenario;
use crate::score::Oracle;
use crate::state::HarnessConfig;

/// Every sensor-model parameter of the episode: its profile's row of
/// `python_tools/perception_profiles.json` with the scenario's `perception:` overrides on top
/// (not on `clean`, which the scenario checks refuse to override). Recorded in run.json and handed to the
/// Python sensors.
pub fn perception_json(s: &Scenario) -> Result<Value, RunError> {
    let p = &s.perception;
    let name = p.profile.as_str();
    let mut out = crate::python::perception_profile(name)?;
    let overrides = [
        ("miss_rate", p.miss_rate),
        ("false_positive_rate", p.false_positive_rate),
        ("lookalike_rate", p.lookalike_rate),
        ("occlusion_miss", p.occlusion_miss),
        ("depth_noise_m", p.depth_noise_m),
    ];
    // Clean is exact whatever a scenario carries along (the Python side ignores them too).
    for (key, value) in overrides.into_iter().filter(|_| name != "clean") {
        if let Some(v) = value {
            out.insert(key.to_string(), json!(v));
        }
    }
    out.insert("profile".to_string(), json!(name));
    out.insert("detector".to_string(), json!(p.detector.as_str()));
    Ok(Value::Object(out))
}

/// What run.json records of perception: the parameters and, for a real detector, where its
/// weights came from (package, licences, sha256).
pub fn perception_record(perception: &Value, s: &Scenario) -> Result<Value, RunError> {
    let mut record = perception.clone();
    if s.perception.detector != crate::scenario::DetectorKind::SensorModel {
        record["detector_provenance"] =
            crate::python::detector_provenance(s.perception.detector.as_str())?;
    }
    Ok(record)
}

/// The scenario's world, opened in Python, and its ground truth (for the oracle only); the
/// renderer that draws it, with a notice when it is not the one asked for.
pub(super) fn open_world(
    scenario: &Scenario,
    cfg: &HarnessConfig,
) -> Result<(PyWorld, PyGroundTruth, RendererStatus), RunError> {
    let sim = serde_json::to_value(&cfg.sim).map_err(RunError::serialize("the sim config"))?;
    let world_json = scenario
        .world_json()
        .map_err(RunError::serialize("the world"))?;
    let (world, truth) = PyWorld::open(&world_json, &scenario.start_json(), &sim)?;
    let renderer = world.renderer_status().clone();
    if renderer.requested != renderer.active {
        eprintln!("harnessvln: notice: {}", renderer.reason);
    }
    Ok((world, truth, renderer))
}

/// The oracle over the ground truth (dropped here), and the harness over the sensors: the
/// world and a detector built on it. `stop_verifier`: stops are verified by the detector's
/// verifier (the offline planner) rather than by the verify prompt.
pub(super) fn start_harness(
    world: PyWorld,
    truth: PyGroundTruth,
    scenario: &Scenario,
    cfg: &HarnessConfig,
    perception: &Value,
    run_dir: &RunDir,
    stop_verifier: bool,
) -> Result<(Harness, Oracle), RunError> {
    // Ground truth goes to the oracle and is dropped here; the harness gets only the sensors.
    let oracle = Oracle::new(&truth, scenario, cfg)?;
    drop(truth);
    let sensors = PySensors::open(
        world,
        perception,
        scenario.perception.seed.unwrap_or(scenario.seed),
    )?;
    let mut harness = Harness::new(HarnessInit {
        cfg: cfg.clone(),
        switches: Switches {
            memory: scenario.harness.memory,
            graph: scenario.harness.graph,
            stop_validation: scenario.harness.stop_validation,
        },
        task: task_view(scenario),
        sensors: Box::new(sensors),
        seed: scenario.seed,
        faults: fault_plan(scenario),
        run_dir: Some(run_dir.clone()),
        stop_verifier,
    })?;
    harness.set_map_image_mode(scenario.planner.map_image_mode());
    Ok((harness, oracle))
}

fn task_view(s: &Scenario) -> TaskView {
    TaskView {
        kind: s.task.kind.as_str().to_string(),
        target: s.task.target.clone(),
        aliases: s.task.aliases.clone(),
        instruction: s.task.instruction.clone(),
    }
}

fn fault_plan(s: &Scenario) -> FaultPlan {
    FaultPlan {
        rules: s
            .faults
            .iter()
            .map(|f| FaultRule {
                tool: f.tool.clone(),
                call: f.call,
                at_step: f.at_step,
                inject: f.inject,
                magnitude: f.magnitude,
                fired: false,
            })
            .collect(),
    }
}
