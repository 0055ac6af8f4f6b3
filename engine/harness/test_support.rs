//! Test support: a harness over the Rust test world (`geometry::test_sensors`), so unit
//! tests of the checks and tools build one without an interpreter. Only compiled for tests.

use super::{FaultPlan, FaultRule, Harness, HarnessInit, Switches, TaskView};
use crate::geometry::test_sensors::BoxSensors;
use crate::geometry::testworld::BoxWorld;
use crate::scenario::FaultKind;
use crate::state::{HarnessConfig, Pose2};

/// The default configuration with a small camera (the checks do not depend on the size;
/// unit tests render many frames).
pub(crate) fn test_config() -> HarnessConfig {
    let mut cfg = HarnessConfig::default();
    cfg.sim.image_width = 160;
    cfg.sim.image_height = 120;
    cfg
}

pub(crate) fn objectnav(target: &str) -> TaskView {
    TaskView {
        kind: "objectnav".into(),
        target: Some(target.into()),
        aliases: Vec::new(),
        instruction: None,
    }
}

pub(crate) fn instruction(text: &str) -> TaskView {
    TaskView {
        kind: "instruction".into(),
        target: None,
        aliases: Vec::new(),
        instruction: Some(text.into()),
    }
}

/// An empty 6 x 4 m room, the agent at (1, 2) facing +x.
pub(crate) fn room() -> BoxSensors {
    BoxSensors::new(
        BoxWorld::room([0.0, 0.0], [6.0, 4.0], 0.1),
        &test_config().sim,
        Pose2::new(1.0, 2.0, 0.0),
    )
}

/// A 10 x 4 m room with a staircase under the body (frames are still rendered from the
/// floor, so no map sees treads): 10 treads of 0.28 m from x = 2.1 to 4.6 m, the upper
/// floor at 2.8 m; the agent at (1, 2) facing +x, whose 0.25 m steps land mid-tread.
pub(crate) fn stair_room() -> BoxSensors {
    BoxSensors::new(
        BoxWorld::room([0.0, 0.0], [10.0, 4.0], 0.1),
        &test_config().sim,
        Pose2::new(1.0, 2.0, 0.0),
    )
    .with_ground(stair_ground)
}

fn stair_ground(xy: [f64; 2]) -> f64 {
    let x = xy[0];
    if x < 2.1 {
        0.0
    } else if x < 4.6 {
        (((x - 2.1) / 0.25).floor() + 1.0) * 0.28
    } else {
        2.8
    }
}

/// Everything on: memory, graph, stop validation with the verifier sensor.
pub(crate) fn harness(sensors: BoxSensors, task: TaskView) -> Harness {
    harness_with(sensors, task, FaultPlan::default())
}

pub(crate) fn harness_with(sensors: BoxSensors, task: TaskView, faults: FaultPlan) -> Harness {
    harness_config(sensors, task, faults, test_config())
}

pub(crate) fn harness_config(
    sensors: BoxSensors,
    task: TaskView,
    faults: FaultPlan,
    cfg: HarnessConfig,
) -> Harness {
    Harness::new(HarnessInit {
        cfg,
        switches: Switches {
            memory: true,
            graph: true,
            stop_validation: true,
        },
        task,
        sensors: Box::new(sensors),
        seed: 7,
        faults,
        run_dir: None,
        stop_verifier: true,
    })
    .expect("a harness over the test world")
}

/// A fault on the first call of `tool`.
pub(crate) fn fault_on_first_call(tool: &str, inject: FaultKind) -> FaultPlan {
    FaultPlan {
        rules: vec![FaultRule {
            tool: Some(tool.into()),
            call: Some(1),
            at_step: None,
            inject,
            magnitude: None,
            fired: false,
        }],
    }
}

/// No interpreter was started in this process: the test ran on Rust sensors alone.
pub(crate) fn assert_no_python() {
    assert!(
        !crate::python::interpreter_started(),
        "a unit test started the Python interpreter"
    );
}
