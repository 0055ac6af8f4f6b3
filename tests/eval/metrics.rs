//! Metrics against hand-computed values (arithmetic in the comments), the docs/design.md §5
//! conventions where implementations differ, and the `metrics FILE.json` format.

use harnessvln::score::metrics::{
    self, EpisodeInput, EpisodeMetrics, GoalDistance, MetricsError, MetricsParams, Point,
};

fn p(x: f64, y: f64) -> Point {
    [x, y, 0.0]
}

fn episode(trajectory: Vec<Point>, goals: Vec<Point>, success_distance: f64) -> EpisodeInput {
    EpisodeInput {
        episode_id: "ep".into(),
        trajectory,
        reference_path: Vec::new(),
        goals,
        shortest_path_length: 0.0,
        success_distance,
        stopped: true,
        steps: None,
    }
}

fn run(input: &EpisodeInput) -> EpisodeMetrics {
    metrics::episode_metrics(input, &MetricsParams::default())
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

#[test]
fn ndtw_of_a_small_2d_example() {
    // R = (0,0) (1,0) (2,0); P = (0,0) (0,1) (1,1) (2,1).
    // Point distances d(P_i, R_j):
    //   P0: 0    1    2
    //   P1: 1    √2   √5
    //   P2: √2   1    √2
    //   P3: √5   √2   1
    // D(i,j) = d + min(D(i-1,j), D(i,j-1), D(i-1,j-1)):
    //   row 0: 0, 1, 3
    //   row 1: 1, √2 + 0 = 1.414, √5 + 1 = 3.236
    //   row 2: 1 + √2 = 2.414, 1 + 1 = 2, √2 + √2 = 2.828
    //   row 3: 2.414 + √5, √2 + 2 = 3.414, 1 + 2 = 3
    // DTW = 3; nDTW = exp(-3 / (|R| * 3.0)) = exp(-3 / 9) = exp(-1/3) = 0.716531...
    let reference = vec![p(0.0, 0.0), p(1.0, 0.0), p(2.0, 0.0)];
    let trajectory = vec![p(0.0, 0.0), p(0.0, 1.0), p(1.0, 1.0), p(2.0, 1.0)];
    assert!(close(metrics::dtw(&trajectory, &reference), 3.0));
    let mut input = episode(trajectory, vec![p(2.0, 0.0)], 3.0);
    input.reference_path = reference;
    let m = run(&input);
    assert!(close(m.ndtw, (-1.0f64 / 3.0).exp()), "ndtw {}", m.ndtw);
    assert!(close(m.ndtw, 0.716_531_310_573_789_2));
    // Ends 1 m from the goal with STOP: success, so SDTW = nDTW.
    assert!(m.success);
    assert!(close(m.sdtw, m.ndtw));
    // The normaliser is a parameter: with d = 1.0, exp(-3 / 3) = exp(-1).
    let m1 = metrics::episode_metrics(
        &input,
        &MetricsParams {
            ndtw_distance_m: 1.0,
        },
    );
    assert!(close(m1.ndtw, (-1.0f64).exp()));
}

#[test]
fn consecutive_duplicates_are_dropped_from_both_paths() {
    // The example above with the agent pausing twice and a repeated reference node. After
    // dropping consecutive duplicates it is the same problem: DTW 3, |R| = 3, exp(-1/3).
    // Without dropping, |R| would be 4 and the value exp(-3/12) = 0.7788 instead.
    let reference = vec![p(0.0, 0.0), p(1.0, 0.0), p(1.0, 0.0), p(2.0, 0.0)];
    let trajectory = vec![
        p(0.0, 0.0),
        p(0.0, 0.0),
        p(0.0, 1.0),
        p(1.0, 1.0),
        p(1.0, 1.0),
        p(2.0, 1.0),
    ];
    let ndtw = metrics::ndtw(&trajectory, &reference, 3.0);
    assert!(close(ndtw, (-1.0f64 / 3.0).exp()), "ndtw {ndtw}");
}

#[test]
fn spl_uses_shortest_length_over_the_longer_of_both() {
    // Walk (0,0) -> (3,0) -> (3,4): PL = 3 + 4 = 7. The straight line is l = 5.
    // Ends on the goal and stops: S = 1, SPL = 1 * 5 / max(5, 7) = 5/7 = 0.714285...
    let mut input = episode(
        vec![p(0.0, 0.0), p(3.0, 0.0), p(3.0, 4.0)],
        vec![p(3.0, 4.0)],
        1.0,
    );
    input.shortest_path_length = 5.0;
    let m = run(&input);
    assert!(close(m.path_length, 7.0));
    assert!(close(m.ne, 0.0));
    assert!(close(m.spl, 5.0 / 7.0), "spl {}", m.spl);
    assert_eq!(m.steps, 2, "steps default to trajectory moves");
    // Without a reference path nDTW is undefined, not zero.
    assert!(m.ndtw.is_nan() && m.sdtw.is_nan());
    // Failure scores zero whatever the efficiency: no STOP, S = 0, SPL = 0.
    input.stopped = false;
    let m = run(&input);
    assert!(!m.success);
    assert_eq!(m.spl, 0.0);
}

#[test]
fn oracle_success_counts_the_start() {
    // Start (0,0) is 0.5 m from the goal (0.5,0), inside the 1.0 m radius; the agent walks
    // to (2,0) and (3,0) and stops there, 2.5 m away.
    // NE = 2.5 -> success 0. Oracle NE = min(0.5, 1.5, 2.5) = 0.5 at the start -> OSR 1.
    // (Without the start, oracle NE would be 1.5 and OSR 0.)
    let m = run(&episode(
        vec![p(0.0, 0.0), p(2.0, 0.0), p(3.0, 0.0)],
        vec![p(0.5, 0.0)],
        1.0,
    ));
    assert!(close(m.ne, 2.5));
    assert!(close(m.oracle_ne, 0.5));
    assert!(!m.success);
    assert!(m.oracle_success);
}

#[test]
fn success_threshold_is_strict() {
    // Stopped exactly 3.0 m from the goal (sqrt(9) is exact): 3.0 < 3.0 is false.
    let at_threshold = run(&episode(vec![p(0.0, 0.0)], vec![p(3.0, 0.0)], 3.0));
    assert_eq!(at_threshold.ne, 3.0);
    assert!(!at_threshold.success);
    assert!(!at_threshold.oracle_success);
    // Just inside succeeds.
    let inside = run(&episode(vec![p(0.0, 0.0)], vec![p(2.999, 0.0)], 3.0));
    assert!(inside.success && inside.oracle_success);
}

#[test]
fn success_needs_stop() {
    let mut input = episode(vec![p(0.0, 0.0), p(1.0, 0.0)], vec![p(1.0, 0.0)], 1.0);
    input.stopped = false;
    let m = run(&input);
    assert!(!m.success);
    assert!(m.oracle_success);
}

#[test]
fn objectnav_measures_to_the_nearest_instance() {
    // Instances at (5,0) and (0,1.5); the agent ends at (0,0): NE = min(5, 1.5) = 1.5.
    let m = run(&episode(
        vec![p(0.0, 0.0)],
        vec![p(5.0, 0.0), p(0.0, 1.5)],
        1.0,
    ));
    assert!(close(m.ne, 1.5));
}

#[test]
fn goal_distance_is_pluggable() {
    /// Manhattan distance to (2,2), standing in for a geodesic around an obstacle.
    struct AroundTheWall;
    impl GoalDistance for AroundTheWall {
        fn distance(&self, q: Point) -> f64 {
            (q[0] - 2.0).abs() + (q[1] - 2.0).abs()
        }
    }
    // End (1,1): Euclidean √2 = 1.414 < 1.5 would succeed; the plugged distance 2 does not.
    let input = episode(vec![p(0.0, 0.0), p(1.0, 1.0)], vec![p(2.0, 2.0)], 1.5);
    assert!(run(&input).success);
    let m = metrics::episode_metrics_with(&input, &AroundTheWall, &MetricsParams::default());
    assert!(close(m.ne, 2.0));
    assert!(close(m.oracle_ne, 2.0));
    assert!(!m.success);
}

#[test]
fn means_skip_non_finite_values_and_say_how_many() {
    // Episode a: success with nDTW exp(-1/3) (the 2-D example); b: failure, no reference
    // path (nDTW, SDTW NaN) and no goal (NE infinite).
    let mut a = episode(
        vec![p(0.0, 0.0), p(0.0, 1.0), p(1.0, 1.0), p(2.0, 1.0)],
        vec![p(2.0, 0.0)],
        3.0,
    );
    a.reference_path = vec![p(0.0, 0.0), p(1.0, 0.0), p(2.0, 0.0)];
    a.episode_id = "a".into();
    let mut b = episode(vec![p(0.0, 0.0), p(0.0, 2.0)], vec![], 3.0);
    b.episode_id = "b".into();
    let episodes = [run(&a), run(&b)];
    let s = metrics::summarize(&episodes);
    assert_eq!(s.num_episodes, 2);
    // Success: (1 + 0) / 2. Path length: (3 + 2) / 2 = 2.5. Steps: (3 + 1) / 2 = 2.
    assert!(close(s.mean.success, 0.5));
    assert!(close(s.mean.path_length, 2.5));
    assert!(close(s.mean.steps, 2.0));
    // nDTW and SDTW: only a counts -> exp(-1/3). NE: only a counts -> 1.0.
    assert!(close(s.mean.ndtw, (-1.0f64 / 3.0).exp()));
    assert!(close(s.mean.sdtw, (-1.0f64 / 3.0).exp()));
    assert!(close(s.mean.ne, 1.0));
    let skipped: Vec<(&str, usize)> = s.skipped.iter().map(|(k, v)| (k.as_str(), *v)).collect();
    assert_eq!(
        skipped,
        vec![("ndtw", 1), ("ne", 1), ("oracle_ne", 1), ("sdtw", 1)]
    );
    // No episodes: every mean is NaN, nothing panics.
    let empty = metrics::summarize(&[]);
    assert_eq!(empty.num_episodes, 0);
    assert!(empty.mean.success.is_nan());
}

fn write_input(name: &str, text: &str) -> std::path::PathBuf {
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::write(&path, text).expect("write test input");
    path
}

#[test]
fn metrics_file_report_has_exactly_the_documented_shape() {
    // Episode 1: `goal` form; (0,0,0) -> (3,0,0) -> (3,4,0), goal (3,4,0), l = 5: SPL 5/7.
    // Episode 2: `goals` form, 2-D points, numeric id, not stopped: success 0, OSR 1 (start).
    let path = write_input(
        "metrics-ok.json",
        r#"[
  {"episode_id": "e1", "trajectory": [[0,0,0],[3,0,0],[3,4,0]], "reference_path": [[0,0,0],[3,4,0]],
   "goal": [3,4,0], "shortest_path_length": 5.0, "success_distance": 3.0, "stopped": true},
  {"episode_id": 2, "trajectory": [[0,0],[2,0]], "goals": [[0.5,0],[9,9]],
   "shortest_path_length": 0.5, "success_distance": 1.0, "stopped": false, "steps": 14,
   "task_kind": "objectnav"}
]"#,
    );
    let report = metrics::metrics_file_json(&path).expect("valid input");
    let keys: Vec<&String> = report.as_object().expect("object").keys().collect();
    assert_eq!(keys.len(), 3, "{report}");
    assert_eq!(report["num_episodes"], 2);
    let episode_keys = [
        "episode_id",
        "path_length",
        "ne",
        "oracle_ne",
        "success",
        "oracle_success",
        "spl",
        "steps",
        "ndtw",
        "sdtw",
    ];
    for e in report["episodes"].as_array().expect("episodes list") {
        let mut got: Vec<&str> = e
            .as_object()
            .expect("episode")
            .keys()
            .map(String::as_str)
            .collect();
        got.sort_unstable();
        let mut want = episode_keys.to_vec();
        want.sort_unstable();
        assert_eq!(got, want);
    }
    let e1 = &report["episodes"][0];
    assert_eq!(e1["success"], 1);
    assert!(close(e1["spl"].as_f64().expect("number"), 5.0 / 7.0));
    // nDTW of e1: d(P_i, R_j) rows P0: 0, 5; P1: 3, 4; P2: 5, 0. D rows: (0, 5), (3, 4 + 0),
    // (8, 0 + 3): DTW 3, |R| = 2, exp(-3 / (2 * 3)) = exp(-0.5) = 0.6065.
    assert!(close(e1["ndtw"].as_f64().expect("number"), (-0.5f64).exp()));
    let e2 = &report["episodes"][1];
    assert_eq!(e2["episode_id"], "2");
    assert_eq!(
        (e2["success"].as_u64(), e2["oracle_success"].as_u64()),
        (Some(0), Some(1))
    );
    assert_eq!(e2["steps"], 14);
    assert!(e2["ndtw"].is_null(), "undefined nDTW is null in JSON");
    // Means: success (1 + 0) / 2 = 0.5; steps (2 + 14) / 2 = 8.
    assert_eq!(report["mean"]["success"], 0.5);
    assert_eq!(report["mean"]["steps"], 8.0);
    for key in episode_keys.iter().filter(|k| **k != "episode_id") {
        assert!(report["mean"].get(*key).is_some(), "mean.{key} missing");
    }
}

#[test]
fn bad_metrics_files_name_file_position_and_path() {
    let path = write_input(
        "metrics-bad-type.json",
        "[\n {\"episode_id\": \"e1\", \"trajectory\": [[0,0,0]], \"goal\": [1,0,0],\n  \"shortest_path_length\": 1, \"success_distance\": 1, \"stopped\": \"yes\"}\n]",
    );
    let err = metrics::metrics_file_json(&path).expect_err("stopped must be a bool");
    let text = err.to_string();
    // serde_json points at the last character of the offending token: the closing quote of
    // "yes", which spans columns 64..68 of line 3.
    let want = format!(
        "{}:3:68: [0].stopped: invalid type: string \"yes\", expected a boolean",
        path.display()
    );
    assert_eq!(text, want);

    let path = write_input(
        "metrics-both-goals.json",
        r#"[{"episode_id": "e1", "trajectory": [[0,0,0]], "goal": [1,0,0], "goals": [[1,0,0]],
  "shortest_path_length": 1, "success_distance": 1, "stopped": true}]"#,
    );
    let err = metrics::metrics_file_json(&path).expect_err("goal and goals");
    assert!(matches!(err, MetricsError::Invalid { .. }));
    assert_eq!(
        err.to_string(),
        format!(
            "{}: [0].goals: give `goal` or `goals`, not both",
            path.display()
        )
    );

    let path = write_input(
        "metrics-bad-point.json",
        r#"[{"episode_id": "e1", "trajectory": [[0,0,0],[1]], "goal": [1,0,0],
  "shortest_path_length": 1, "success_distance": 1, "stopped": true}]"#,
    );
    let text = metrics::metrics_file_json(&path)
        .expect_err("one-number point")
        .to_string();
    assert!(
        text.contains("[0].trajectory[1]: a position is [x, y] or [x, y, z], got 1 numbers"),
        "{text}"
    );

    let missing = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("no-such-metrics.json");
    let text = metrics::metrics_file_json(&missing)
        .expect_err("missing file")
        .to_string();
    assert!(
        text.starts_with("cannot read metrics input ") && text.contains("no-such-metrics.json"),
        "{text}"
    );
}

#[test]
fn parse_rejects_duplicate_ids_and_empty_trajectories() {
    let dup = r#"[{"episode_id": "e", "trajectory": [[0,0]], "goal": [1,0], "shortest_path_length": 1, "success_distance": 1, "stopped": true},
                  {"episode_id": "e", "trajectory": [[0,0]], "goal": [1,0], "shortest_path_length": 1, "success_distance": 1, "stopped": true}]"#;
    let text = metrics::parse_episodes(dup, "f.json")
        .expect_err("duplicate")
        .to_string();
    assert_eq!(text, "f.json: [1].episode_id: episode id `e` appears twice");
    let empty = r#"{"episode_id": "e", "trajectory": [], "goal": [1,0], "shortest_path_length": 1, "success_distance": 1, "stopped": true}"#;
    let text = metrics::parse_episodes(empty, "f.json")
        .expect_err("empty")
        .to_string();
    assert_eq!(
        text,
        "f.json: trajectory: needs at least the start position"
    );
}

mod never_panics {
    use super::*;
    use proptest::prelude::*;

    fn number() -> impl Strategy<Value = f64> {
        prop_oneof![
            -1e3..1e3f64,
            Just(0.0),
            Just(f64::NAN),
            Just(f64::INFINITY),
            any::<f64>()
        ]
    }

    fn point() -> impl Strategy<Value = Point> {
        [number(), number(), number()]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

        #[test]
        fn arbitrary_episodes(
            trajectory in prop::collection::vec(point(), 0..12),
            reference in prop::collection::vec(point(), 0..6),
            goals in prop::collection::vec(point(), 0..3),
            l in number(), d in number(), stopped in any::<bool>(),
        ) {
            let input = EpisodeInput {
                episode_id: "p".into(), trajectory, reference_path: reference, goals,
                shortest_path_length: l, success_distance: d, stopped, steps: None,
            };
            let m = run(&input);
            // SR implies OSR; finite SPL and nDTW stay within [0, 1].
            prop_assert!(!m.success || m.oracle_success);
            if m.spl.is_finite() { prop_assert!((0.0..=1.0).contains(&m.spl) || l < 0.0, "spl {}", m.spl); }
            if m.ndtw.is_finite() { prop_assert!((0.0..=1.0).contains(&m.ndtw), "ndtw {}", m.ndtw); }
            let s = metrics::summarize(&[m]);
            prop_assert_eq!(s.num_episodes, 1);
        }

        #[test]
        fn arbitrary_json_text(text in ".{0,300}") {
            let _ = metrics::parse_episodes(&text, "fuzz.json");
        }
    }
}
