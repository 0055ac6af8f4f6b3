//! The habitat frame round trip: start poses and goals go in as a habitat file has them
//! (y up, quaternions [x, y, z, w]), the real pybullet world is built from the imported
//! scenario, a trajectory is scored by the real oracle, and the metrics come out as computed
//! by hand.

use std::f64::consts::FRAC_PI_2;
use std::path::{Path, PathBuf};

use harnessvln::python::{PyGroundTruth, PyWorld};
use harnessvln::scenario::{self, Scenario};
use harnessvln::score::{EpisodeTrace, Oracle};
use harnessvln::state::Pose2;
use harnessvln::state::SensorTimers;
use serde_json::Value;

use crate::fixtures::*;

fn imported(d: &Path, kind: &str, episodes: &Path, gt: Option<&Path>) -> PathBuf {
    let out = d.join(format!("suite-{kind}"));
    let mut args = vec!["import", kind, "--episodes", p(episodes)];
    if let Some(gt) = gt {
        args.extend(["--gt", p(gt)]);
    }
    let scenes = d.join("scenes");
    args.extend(["--scenes", p(&scenes), "--out", p(&out)]);
    let o = harnessvln(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    out
}

fn world_of(path: &Path) -> (Scenario, PyWorld, PyGroundTruth) {
    let mut s = scenario::load(path).unwrap();
    s.resolve_mesh_file(path);
    let sim = serde_json::to_value(&s.config.sim).unwrap();
    let (world, truth) = PyWorld::open(&s.world_json().unwrap(), &s.start_json(), &sim).unwrap();
    (s, world, truth)
}

fn trace(points: &[[f64; 2]], stopped: bool) -> EpisodeTrace {
    let last = points[points.len() - 1];
    EpisodeTrace {
        trajectory: points.iter().map(|p| [p[0], p[1], 0.0]).collect(),
        final_pose: Pose2::new(last[0], last[1], 0.0),
        stopped,
        terminal_reason: Some(if stopped { "stopped" } else { "step_budget" }.into()),
        steps: 40,
        max_steps: 500,
        rotation_steps: 0,
        collisions: 0,
        decisions: 10,
        stop_rejections: 0,
        stop_counts: serde_json::Value::Null,
        py_timers: SensorTimers::default(),
        planner_s: 0.0,
        renderer: "tiny".into(),
    }
}

fn num(v: &Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("{key} in {v}"))
}

fn near(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn vlnce_start_goal_and_metrics_by_hand() {
    let d = tempdir("roundtrip-vln");
    build_scene(&d.join("scenes"));
    let [r2r, r2r_gt, ..] = write_all(&d);
    let suite = imported(&d, "vlnce", &r2r, Some(&r2r_gt));

    // Episode 2: habitat [1.5, 0.32, -4.0] with the identity rotation is our (1.5, 4.0)
    // facing +y.
    let (_, mut w2, _) = world_of(&suite.join("r2r-2.yaml"));
    let pose = w2.pose().unwrap();
    assert!(
        near(pose.x_m, 1.5, 1e-9)
            && near(pose.y_m, 4.0, 1e-9)
            && near(pose.yaw_rad, FRAC_PI_2, 1e-9),
        "{pose:?}"
    );

    // Episode 1: habitat [1.5, 0.32, -2.5], rotation [0, -sin 45, 0, cos 45] (turned right
    // from -z to +x): our (1.5, 2.5) facing +x. Goal habitat [7.0, 0.32, -2.5] = our (7.0, 2.5).
    let (s, mut world, truth) = world_of(&suite.join("r2r-1.yaml"));
    let pose = world.pose().unwrap();
    assert!(
        near(pose.x_m, 1.5, 1e-9) && near(pose.y_m, 2.5, 1e-9) && near(pose.yaw_rad, 0.0, 1e-9),
        "{pose:?}"
    );
    let oracle = Oracle::new(&truth, &s, s.harness_config()).unwrap();

    // A detour up to y = 4 and back, stopping 2 m short of the goal:
    // PL = 1.5 + 2.5 + 1.5 + 1.0 = 6.5 m; the shortest path l is the straight 5.5 m through
    // the door; NE = 2.0 m (straight, nothing in between) < 3 m with STOP: success;
    // SPL = 5.5 / 6.5 = 0.8462.
    // nDTW against the ground truth's locations R = (1.5,2.5) (4,2.5) (7,2.5): the best
    // warping pairs P0-R0 0, P1-R0 1.5, P2-R1 1.5, P3-R1 0, P4-R2 2.0, DTW = 5.0;
    // nDTW = exp(-5 / (3 * 3.0)) = 0.5738.
    let path = [[1.5, 2.5], [1.5, 4.0], [4.0, 4.0], [4.0, 2.5], [5.0, 2.5]];
    let m = oracle.episode_metrics(&trace(&path, true), &s, 1.0);
    assert_eq!(m["protocol"], "vlnce");
    assert_eq!(num(&m, "success"), 1.0);
    assert!(near(num(&m, "ne"), 2.0, 0.05), "{}", m["ne"]);
    assert!(near(num(&m, "path_length"), 6.5, 1e-9));
    assert!(
        near(num(&m, "shortest_path_length"), 5.5, 0.05),
        "{}",
        m["shortest_path_length"]
    );
    assert!(near(num(&m, "spl"), 5.5 / 6.5, 0.01), "{}", m["spl"]);
    let ndtw = (-5.0f64 / 9.0).exp();
    assert!(near(num(&m, "ndtw"), ndtw, 1e-9), "{}", m["ndtw"]);
    assert!(near(num(&m, "sdtw"), ndtw, 1e-9));
    let nostop = &m["protocols"]["vlnce-nostop"];
    assert_eq!(num(nostop, "success"), 1.0);

    // Not stopping: VLN-CE fails it, the authors' no-STOP rule still counts it.
    let m = oracle.episode_metrics(&trace(&path, false), &s, 1.0);
    assert_eq!(num(&m, "success"), 0.0);
    assert_eq!(num(&m["protocols"]["vlnce"], "success"), 0.0);
    assert_eq!(num(&m["protocols"]["vlnce-nostop"], "success"), 1.0);
    assert!(near(
        num(&m["protocols"]["vlnce-nostop"], "spl"),
        5.5 / 6.5,
        0.01
    ));
}

#[test]
fn objectnav_view_point_rules_by_hand() {
    let d = tempdir("roundtrip-objnav");
    build_scene(&d.join("scenes"));
    let [.., objnav, _] = write_all(&d);
    let suite = imported(&d, "objectnav", &objnav, None);
    let (s, mut world, truth) = world_of(&suite.join("objnav-House-0.yaml"));
    let pose = world.pose().unwrap();
    assert!(
        near(pose.x_m, 1.5, 1e-9) && near(pose.y_m, 2.5, 1e-9) && near(pose.yaw_rad, 0.0, 1e-9),
        "{pose:?}"
    );
    let oracle = Oracle::new(&truth, &s, s.harness_config()).unwrap();

    // Stopping 0.03 m from the view point (7.4, 1.5) of the chair at (8.0, 1.5): within 1.0 m
    // (paper) and 0.1 m (habitat).
    let close = [[1.5, 2.5], [6.5, 2.5], [7.42, 1.52]];
    let m = oracle.episode_metrics(&trace(&close, true), &s, 1.0);
    assert_eq!(m["protocol"], "objectnav-paper");
    let (paper, habitat) = (
        &m["protocols"]["objectnav-paper"],
        &m["protocols"]["objectnav-habitat"],
    );
    assert_eq!(
        (num(paper, "success"), num(habitat, "success")),
        (1.0, 1.0),
        "{m}"
    );
    assert!(num(paper, "ne") < 0.1 && num(habitat, "ne") < 0.1, "{m}");

    // 0.4 m short of it: the paper's 1.0 m counts it, habitat's 0.1 m does not.
    let short = [[1.5, 2.5], [6.5, 2.5], [7.0, 1.5]];
    let m = oracle.episode_metrics(&trace(&short, true), &s, 1.0);
    let (paper, habitat) = (
        &m["protocols"]["objectnav-paper"],
        &m["protocols"]["objectnav-habitat"],
    );
    assert_eq!(
        (num(paper, "success"), num(habitat, "success")),
        (1.0, 0.0),
        "{m}"
    );
    assert!(
        near(num(paper, "ne"), 0.4, 0.05) && near(num(habitat, "ne"), 0.4, 0.05),
        "{m}"
    );
    assert_eq!(
        num(&m, "success"),
        1.0,
        "the first protocol is what `success` reports"
    );
    assert_eq!(m["success_distance"], 1.0);
    // The start-goal distance is at least the straight 5.99 m and, around the door jamb at
    // (6, 2.05), at most the two legs through the door's middle (1.5,2.5)-(6,2.5)-(7.4,1.5).
    let l = num(paper, "shortest_path_length");
    let legs = 4.5 + (1.4f64.powi(2) + 1.0).sqrt();
    assert!((5.99..=legs).contains(&l), "{l}");
    // habitat's 0.18 m agent needs a wider berth around the jamb, never a shorter path.
    assert!(num(habitat, "shortest_path_length") >= l - 0.01);
    // Not stopping fails both.
    let m = oracle.episode_metrics(&trace(&close, false), &s, 1.0);
    assert_eq!(num(&m["protocols"]["objectnav-paper"], "success"), 0.0);
    assert_eq!(num(&m["protocols"]["objectnav-habitat"], "success"), 0.0);
}
