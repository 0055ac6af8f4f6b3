//! The executor against a kinematic agent in ground-truth box worlds. "Sensed" runs build the
//! agent map only from rendered depth (a four-view look at the start, then the forward view
//! after every action), so they exercise planning through unknown space and replanning.

use super::*;
use crate::geometry::testworld::{BoxWorld, KinematicAgent, render_depth};
use crate::geometry::{AgentMap, CellState};
use crate::state::{Action, HarnessConfig, MapConfig, Pose2, SimConfig};

#[derive(Clone, Copy, PartialEq)]
enum Sensing {
    Known,
    Sensed,
}

fn known_map(world: &BoxWorld) -> AgentMap {
    let cells = world
        .occ
        .iter()
        .map(|&o| {
            if o {
                CellState::Occupied
            } else {
                CellState::Free
            }
        })
        .collect();
    AgentMap::with_cells(
        &MapConfig::default(),
        &SimConfig::default(),
        world.spec,
        cells,
    )
    .unwrap()
}

struct Run {
    outcome: ExecOutcome,
    counters: ExecCounters,
    agent: KinematicAgent,
    plan: PlanInfo,
}

fn run(
    world: &BoxWorld,
    map_world: &BoxWorld,
    sensing: Sensing,
    start: Pose2,
    target: [f64; 2],
    cfg: &HarnessConfig,
) -> Result<Run, ExecOutcome> {
    let mut map = match sensing {
        Sensing::Known => known_map(map_world),
        Sensing::Sensed => AgentMap::new(&cfg.map, &cfg.sim, start.xy()).unwrap(),
    };
    let cam = map.camera().clone();
    let sense = |map: &mut AgentMap, pose: Pose2| {
        map.integrate(&render_depth(map_world, &cam, pose), pose)
            .unwrap();
        map.clear_footprint(pose).unwrap();
    };
    if sensing == Sensing::Sensed {
        for k in 0..4 {
            sense(
                &mut map,
                Pose2::new(
                    start.x_m,
                    start.y_m,
                    start.yaw_rad + k as f64 * std::f64::consts::FRAC_PI_2,
                ),
            );
        }
    }
    let mut agent = KinematicAgent::new(start);
    let mut exec = FmmExecutor::new(cfg);
    let plan = exec.begin(&map, start, target)?;
    let mut bump = Bump::Clear;
    for _ in 0..1000 {
        match exec.next_action(&map, agent.pose, bump) {
            ExecStep::Act(a) => {
                assert_ne!(a, Action::Stop, "the executor never issues STOP");
                bump = if agent.step(world, a) {
                    Bump::Unlocated
                } else {
                    Bump::Clear
                };
                if sensing == Sensing::Sensed {
                    sense(&mut map, agent.pose);
                }
            }
            ExecStep::Done(outcome) => {
                return Ok(Run {
                    outcome,
                    counters: exec.counters(),
                    agent,
                    plan,
                });
            }
        }
    }
    panic!("executor did not finish");
}

/// Corridor 1.2 m wide: east along y in [0, 1.2] to x = 6, then north along x in [4.8, 6].
fn l_corridor() -> BoxWorld {
    BoxWorld::new(0.05, [-1.0, -1.0], [7.0, 7.0])
        .with_box([-1.0, -1.0], [7.0, 0.0])
        .with_box([-1.0, -1.0], [0.0, 7.0])
        .with_box([6.0, -1.0], [7.0, 7.0])
        .with_box([-1.0, 1.2], [4.8, 7.0])
        .with_box([-1.0, 6.0], [7.0, 7.0])
}

/// Two 4x4 m rooms side by side, wall at x = 4 (0.1 m thick) with a 0.9 m door at y in [0.3, 1.2].
fn two_rooms() -> BoxWorld {
    BoxWorld::room([0.0, 0.0], [8.0, 4.0], 0.1)
        .with_box([4.0, 1.2], [4.1, 4.0])
        .with_box([4.0, 0.0], [4.1, 0.3])
}

fn arrived(r: &Run, cfg: &HarnessConfig) {
    assert!(
        r.outcome.is_arrived(),
        "outcome {:?} counters {:?} at {:?}",
        r.outcome,
        r.counters,
        r.agent.pose
    );
    assert!(r.agent.pose.dist_to(r.plan.target_xy) <= cfg.executor.arrive_tolerance_m);
}

#[test]
fn l_corridor_known_map_arrives_without_collisions() {
    let cfg = HarnessConfig::default();
    let w = l_corridor();
    let r = run(
        &w,
        &w,
        Sensing::Known,
        Pose2::new(0.6, 0.6, 0.0),
        [5.4, 5.4],
        &cfg,
    )
    .unwrap();
    arrived(&r, &cfg);
    assert_eq!(r.counters.collisions, 0);
    // Geodesic around the corner: about 4.8 + 4.8 minus the cut corner.
    assert!(
        r.plan.fmm_distance_m > 6.8 && r.plan.fmm_distance_m < 9.6,
        "{}",
        r.plan.fmm_distance_m
    );
    assert!(r.counters.actions > 25);
}

#[test]
fn l_corridor_sensed_map_arrives() {
    let cfg = HarnessConfig::default();
    let w = l_corridor();
    let r = run(
        &w,
        &w,
        Sensing::Sensed,
        Pose2::new(0.6, 0.6, 0.0),
        [5.4, 5.4],
        &cfg,
    )
    .unwrap();
    arrived(&r, &cfg);
    assert_eq!(r.counters.collisions, 0);
}

#[test]
fn door_between_rooms_sensed_map_arrives() {
    let cfg = HarnessConfig::default();
    let w = two_rooms();
    let r = run(
        &w,
        &w,
        Sensing::Sensed,
        Pose2::new(1.0, 3.0, 0.0),
        [6.5, 3.0],
        &cfg,
    )
    .unwrap();
    arrived(&r, &cfg);
    // It went through the door, so at some point it was below y = 1.2 near x = 4.
    assert!(r.counters.actions > 20);
}

#[test]
fn walled_off_target_is_unreachable() {
    let cfg = HarnessConfig::default();
    let w = two_rooms().with_box([4.0, 0.0], [4.1, 1.2]);
    let err = run(
        &w,
        &w,
        Sensing::Known,
        Pose2::new(1.0, 3.0, 0.0),
        [6.5, 3.0],
        &cfg,
    )
    .err()
    .unwrap();
    assert!(
        matches!(
            err,
            ExecOutcome::Unreachable {
                reason: UnreachableReason::NoPath,
                ..
            }
        ),
        "{err:?}"
    );
    assert_eq!(err.failure_type(), Some("unreachable"));
}

#[test]
fn target_inside_an_obstacle_snaps_or_is_unreachable() {
    let cfg = HarnessConfig::default();
    // A 0.4 m pillar: its centre is 0.2 m from free space (+0.15 inflation) -> snaps.
    let w = BoxWorld::room([0.0, 0.0], [4.0, 4.0], 0.1).with_box([2.8, 1.8], [3.2, 2.2]);
    let r = run(
        &w,
        &w,
        Sensing::Known,
        Pose2::new(1.0, 2.0, 0.0),
        [3.0, 2.0],
        &cfg,
    )
    .unwrap();
    arrived(&r, &cfg);
    let snap = r.plan.snapped_m.unwrap();
    assert!(snap > 0.3 && snap <= 0.5, "{snap}");
    // A 2 m block: nothing traversable within 0.5 m of its centre.
    let w = BoxWorld::room([0.0, 0.0], [4.0, 4.0], 0.1).with_box([2.0, 1.0], [4.0, 3.0]);
    let err = run(
        &w,
        &w,
        Sensing::Known,
        Pose2::new(1.0, 2.0, 0.0),
        [3.0, 2.0],
        &cfg,
    )
    .err()
    .unwrap();
    assert!(
        matches!(
            err,
            ExecOutcome::Unreachable {
                reason: UnreachableReason::TargetBlocked,
                ..
            }
        ),
        "{err:?}"
    );
}

#[test]
fn an_unseen_post_causes_a_collision_then_a_replan_around_it() {
    let cfg = HarnessConfig::default();
    let seen = BoxWorld::room([0.0, 0.0], [4.0, 4.0], 0.1);
    let truth = seen.clone().with_box([2.0, 1.95], [2.05, 2.05]);
    let r = run(
        &truth,
        &seen,
        Sensing::Known,
        Pose2::new(0.5, 2.0, 0.0),
        [3.5, 2.0],
        &cfg,
    )
    .unwrap();
    arrived(&r, &cfg);
    assert!(
        r.counters.collisions >= 1 && r.counters.replans >= 1,
        "{:?}",
        r.counters
    );
}

#[test]
fn an_unseen_wall_ends_in_collision() {
    let cfg = HarnessConfig::default();
    let seen = BoxWorld::room([0.0, 0.0], [4.0, 4.0], 0.1);
    let truth = seen.clone().with_box([2.0, 0.0], [2.1, 4.0]);
    let r = run(
        &truth,
        &seen,
        Sensing::Known,
        Pose2::new(0.5, 2.0, 0.0),
        [3.5, 2.0],
        &cfg,
    )
    .unwrap();
    match r.outcome {
        ExecOutcome::Collision { collisions, .. } => {
            assert_eq!(collisions, cfg.executor.max_collisions)
        }
        other => panic!("expected collision, got {other:?}"),
    }
    assert_eq!(r.counters.replans, cfg.executor.max_collisions - 1);
}

#[test]
fn new_obstacle_on_the_path_triggers_a_replan() {
    let cfg = HarnessConfig::default();
    let w = BoxWorld::room([0.0, 0.0], [4.0, 4.0], 0.1);
    let mut map = known_map(&w);
    let mut exec = FmmExecutor::new(&cfg);
    let start = Pose2::new(0.5, 2.0, 0.0);
    exec.begin(&map, start, [3.5, 2.0]).unwrap();
    assert!(matches!(
        exec.next_action(&map, start, Bump::Clear),
        ExecStep::Act(Action::MoveForward)
    ));
    assert_eq!(exec.counters().replans, 0);
    for k in 0..8 {
        map.mark_occupied([2.0, 1.8 + 0.05 * k as f64]).unwrap();
    }
    assert!(matches!(
        exec.next_action(&map, start, Bump::Clear),
        ExecStep::Act(_)
    ));
    assert_eq!(exec.counters().replans, 1);
    assert!(
        exec.path()
            .iter()
            .all(|p| (p[0] - 2.0).abs() > 0.1 || (p[1] - 2.0).abs() > 0.3),
        "path still crosses the block"
    );
}

#[test]
fn turning_in_place_without_getting_closer_is_no_progress() {
    let mut cfg = HarnessConfig::default();
    cfg.executor.no_progress_actions = 3;
    let w = BoxWorld::room([0.0, 0.0], [4.0, 4.0], 0.1);
    // Facing away from the target: six turns are needed before the first forward step.
    let r = run(
        &w,
        &w,
        Sensing::Known,
        Pose2::new(2.0, 2.0, 0.0),
        [0.5, 2.0],
        &cfg,
    )
    .unwrap();
    assert!(
        matches!(
            r.outcome,
            ExecOutcome::NoProgress {
                actions_without_progress: 3,
                ..
            }
        ),
        "{:?}",
        r.outcome
    );
    assert_eq!(r.outcome.failure_type(), Some("no_progress"));
}

#[test]
fn misuse_and_bad_input_are_reported_not_panics() {
    let cfg = HarnessConfig::default();
    let w = BoxWorld::room([0.0, 0.0], [4.0, 4.0], 0.1);
    let map = known_map(&w);
    let mut exec = FmmExecutor::new(&cfg);
    assert!(matches!(
        exec.next_action(&map, Pose2::default(), Bump::Clear),
        ExecStep::Done(ExecOutcome::Unreachable {
            reason: UnreachableReason::NotStarted,
            ..
        })
    ));
    let err = exec
        .begin(&map, Pose2::new(1.0, 1.0, 0.0), [f64::NAN, 1.0])
        .unwrap_err();
    assert!(matches!(
        err,
        ExecOutcome::Unreachable {
            reason: UnreachableReason::InvalidInput,
            ..
        }
    ));
    // Already there: arrives without acting.
    exec.begin(&map, Pose2::new(1.0, 1.0, 0.0), [1.1, 1.0])
        .unwrap();
    assert!(matches!(
        exec.next_action(&map, Pose2::new(1.0, 1.0, 0.0), Bump::Clear),
        ExecStep::Done(ExecOutcome::Arrived { .. })
    ));
    assert_eq!(exec.counters().actions, 0);
}

/// A bump the world located is already in the map: the executor replans on it but adds no
/// mark of its own (a mark ahead of the agent would sit beside the obstacle, in the passage).
/// An unlocated bump (an injected fault) still marks the cell ahead.
#[test]
fn only_an_unlocated_bump_marks_the_cell_ahead() {
    let cfg = HarnessConfig::default();
    let w = BoxWorld::room([0.0, 0.0], [4.0, 4.0], 0.1);
    let map = known_map(&w);
    let start = Pose2::new(0.5, 2.0, 0.0);
    for (bump, marks) in [(Bump::Mapped, 0), (Bump::Unlocated, 1)] {
        let mut exec = FmmExecutor::new(&cfg);
        exec.begin(&map, start, [3.5, 2.0]).unwrap();
        assert!(matches!(
            exec.next_action(&map, start, Bump::Clear),
            ExecStep::Act(_)
        ));
        assert!(matches!(
            exec.next_action(&map, start, bump),
            ExecStep::Act(_)
        ));
        assert_eq!(exec.counters().collisions, 1, "{bump:?}");
        assert_eq!(exec.counters().replans, 1, "{bump:?}");
        assert_eq!(exec.marks().len(), marks, "{bump:?}");
    }
}
