//! Observation rotations are environment steps: a 12-view panorama costs 12 steps, the
//! fixed 4-view observation 12 (four 90-degree turns of three 30-degree steps), and both end
//! facing where they started. A novel observation takes the forward view and the side views
//! the map says hold unexplored space, pays exactly the turns between them, and ends facing
//! the last one; where the agent has already looked it completes the set, then takes all
//! four again, so looking never becomes free.

use std::path::Path;

use harnessvln::record::DecisionLine;
use serde_json::Value;

use crate::common::episode::{assert_ok, events, metrics, run};
use crate::common::scenario_run::{copy_dir, root, temp_dir};

const PLANNER: &str = r#"
fn plan(role, ctx) {
    if role == "init" { return #{ todos: [] }; }
    if ctx.state.decision == 0 { return #{ action: "observe_panorama" }; }
    #{ action: "request_stop", stop: true }
}
"#;

const SCENARIO: &str = r#"
name: observation-cost
world:
  rooms:
    - {name: room, type: living_room, min: [0, 0], max: [6, 5]}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [4.5, 2.5], color: [0.6, 0.3, 0.1]}
agent:
  start: {at: [1.0, 2.5], yaw: 40}
task: {kind: objectnav, target: chair}
limits: {max_steps: 100}
planner: {script: planner.rhai}
config: {observe: {views: four}}
"#;

#[test]
fn a_panorama_and_four_views_cost_twelve_steps_each_and_end_at_the_start_heading() {
    let dir = crate::common::scenario_run::temp_dir("observation-cost");
    std::fs::write(dir.join("planner.rhai"), PLANNER).unwrap();
    std::fs::write(dir.join("cost.yaml"), SCENARIO).unwrap();
    let out_dir = dir.join("run");
    assert_ok(&run(&dir.join("cost.yaml"), &out_dir, &[]));
    let events = harnessvln::score::read_events(&out_dir.join("events.jsonl")).unwrap();
    let first = &events[0];
    assert_eq!(first.tool.as_deref(), Some("observe_panorama"), "{first}");
    let feedback = first.feedback.as_ref().unwrap();
    assert_eq!(feedback.steps_used, 12, "{first}");
    assert_eq!(feedback.measurements["views"].as_array().unwrap().len(), 12);
    // The loop's 4-view observation (config.observe.views: four) came first: 12 steps, then
    // the panorama's 12.
    assert_eq!(first.step, 24, "{first}");
    let yaw = first.pose.yaw_rad;
    assert!(
        (yaw - 40f64.to_radians()).abs() < 1e-6,
        "ends facing the start heading, yaw {yaw}"
    );
    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("metrics.json")).unwrap())
            .unwrap();
    // Every observation turns a full circle, so rotation steps come in twelves.
    let rotations = metrics["rotation_steps"].as_u64().unwrap();
    assert!(rotations >= 24 && rotations.is_multiple_of(12), "{metrics}");
}

/// A loop without a planner: look (novel), walk 2 m forward, look (novel), then look again
/// at the same pose until the step budget is spent (an observe-only planner still spends it).
const NOVEL_LOOP: &str = r#"
fn decide(h) {
    let d = h.decision();
    let p = if d == 1 {
        #{ action: #{ tool: "navigate_to", args: #{ direction: "forward", distance_m: 2.0 } } }
    } else {
        #{ action: #{ tool: "observe", args: #{ views: "novel" } } }
    };
    h.update(h.dispatch(h.validate(p)));
}
"#;

/// A hallway 8 m x 2 m; `extra` adds rooms and doors.
fn hallway(name: &str, extra: &str) -> String {
    format!(
        r#"
name: {name}
world:
  rooms:
    - {{name: hall, type: hallway, min: [0, 0], max: [8, 2]}}
{extra}  objects:
    - {{category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [7.4, 1.0], color: [0.6, 0.3, 0.1]}}
agent:
  start: {{at: [1.0, 1.0], yaw: 0}}
task: {{kind: objectnav, target: chair}}
limits: {{max_steps: 52}}
"#
    )
}

/// Run `scenario` with NOVEL_LOOP as the loop script; returns the run folder.
fn run_novel(tag: &str, scenario: &str) -> std::path::PathBuf {
    let dir = temp_dir(tag);
    let scripts = dir.join("scripts");
    copy_dir(&root().join("scripts"), &scripts);
    std::fs::write(scripts.join("loop.rhai"), NOVEL_LOOP).unwrap();
    let path = dir.join("scenario.yaml");
    std::fs::write(&path, scenario).unwrap();
    let out_dir = dir.join("run");
    let scripts = scripts.to_str().expect("a UTF-8 temp path");
    assert_ok(&run(&path, &out_dir, &["--scripts", scripts]));
    out_dir
}

fn views(e: &DecisionLine) -> Vec<String> {
    let fb = e.feedback.as_ref().expect("feedback");
    fb.measurements["views"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect()
}

fn side(e: &DecisionLine, label: &str) -> Value {
    e.feedback.as_ref().unwrap().measurements["side_views"][label].clone()
}

/// The fewest 30-degree turns that visit these views from the forward heading without
/// turning back: a quarter is 3 turns, on a circle of 12.
fn tour_turns(views: &[String]) -> u32 {
    let at = |v: &str| match v {
        "forward" => 0i32,
        "left" => 3,
        "behind" => 6,
        "right" => 9,
        other => panic!("view {other}"),
    };
    let headings: Vec<i32> = views.iter().map(|v| at(v)).collect();
    tour(0, &headings)
}

fn tour(from: i32, rest: &[i32]) -> u32 {
    (0..rest.len())
        .map(|i| {
            let mut others = rest.to_vec();
            let to = others.remove(i);
            let d = (to - from).rem_euclid(12);
            d.min(12 - d) as u32 + tour(to, &others)
        })
        .min()
        .unwrap_or(0)
}

fn observe_steps(events: &[DecisionLine]) -> u64 {
    events
        .iter()
        .filter(|e| e.tool.as_deref() == Some("observe"))
        .map(|e| u64::from(e.feedback.as_ref().unwrap().steps_used))
        .sum()
}

fn assert_novel_run(run: &Path) -> Vec<DecisionLine> {
    let ev = events(run);
    // At the start nothing has been seen: all four views, 9 turns, ending facing right.
    let first = &ev[0];
    assert_eq!(
        views(first),
        ["forward", "left", "behind", "right"],
        "{first}"
    );
    assert_eq!(first.feedback.as_ref().unwrap().steps_used, 9, "{first}");
    assert!(
        (first.pose.yaw_rad + std::f64::consts::FRAC_PI_2).abs() < 1e-6,
        "ends facing its last view (right), yaw {}",
        first.pose.yaw_rad
    );
    // "forward" is still the reference heading: the walk goes along the hallway.
    let walk = &ev[1];
    assert_eq!(walk.tool.as_deref(), Some("navigate_to"), "{walk}");
    assert!(
        walk.pose.x_m > 2.0 && (walk.pose.y_m - 1.0).abs() < 0.1,
        "{walk}"
    );
    // Every view taken pays its turns, and only those.
    let second = &ev[2];
    assert_eq!(
        second.feedback.as_ref().unwrap().steps_used,
        tour_turns(&views(second)),
        "{second}"
    );
    // Looking again where the agent already looked first takes the views the set lacks (the
    // set is then complete), then all four again: never free.
    let complete = &ev[3];
    assert_eq!(
        views(complete),
        ["forward", "left", "behind", "right"],
        "{complete}"
    );
    let missing = 4 - views(second).len() as u32;
    let steps = complete.feedback.as_ref().unwrap().steps_used;
    let most = if missing == 0 { 9 } else { 3 * missing + 3 };
    assert!((3..=most).contains(&steps), "{complete}");
    for again in ev[4..]
        .iter()
        .filter(|e| e.feedback.as_ref().unwrap().status.as_str() == "ok")
    {
        assert_eq!(
            views(again),
            ["forward", "left", "behind", "right"],
            "{again}"
        );
        assert_eq!(again.feedback.as_ref().unwrap().steps_used, 9, "{again}");
    }
    let m = metrics(run);
    assert_eq!(
        m["rotation_steps"].as_u64(),
        Some(observe_steps(&ev)),
        "{m}"
    );
    // Looking again spent the budget down to less than one more look; the looks that did not
    // fit failed on the budget, spending nothing.
    let last = ev.last().unwrap();
    assert!(last.step > 52 - 9, "{last}");
    for short in ev
        .iter()
        .filter(|e| e.feedback.as_ref().unwrap().status.as_str() != "ok")
    {
        let fb = short.feedback.as_ref().unwrap();
        assert_eq!(fb.failure_kind(), Some("step_budget"), "{short}");
        assert_eq!(fb.steps_used, 0, "{short}");
    }
    // Idle after looks refused for the steps they need: the budget ended it, not a lack of
    // progress.
    assert_eq!(m["failure_category"].as_str(), Some("step_budget"), "{m}");
    ev
}

#[test]
fn after_a_forward_walk_a_novel_observation_skips_the_side_the_map_has_seen() {
    let run = run_novel("novel-hallway", &hallway("novel-hallway", ""));
    let ev = assert_novel_run(&run);
    let second = &ev[2];
    // The right wall, 1 m away, was in the first forward view: nothing new, no turn to it.
    let right = side(second, "right");
    assert_eq!(right["taken"], false, "{second}");
    assert!(right["unseen_cells"].as_u64().unwrap() < 100, "{second}");
    let taken = views(second);
    assert!(!taken.contains(&"right".to_string()), "{second}");
    assert!(taken.len() < 4, "{second}");
    assert!(second.feedback.as_ref().unwrap().steps_used < 9, "{second}");
}

#[test]
fn a_side_room_opening_on_the_walk_is_still_looked_into() {
    let study = "    - {name: study, type: bedroom, min: [1.5, 2], max: [4.5, 6]}\n  doors:\n    - {between: [hall, study], at: [3.0, 2], width: 1.2}\n";
    let run = run_novel("novel-side-room", &hallway("novel-side-room", study));
    let ev = assert_novel_run(&run);
    let second = &ev[2];
    // Through the door on the left lies a room no observation has shown.
    let left = side(second, "left");
    assert_eq!(left["taken"], true, "{second}");
    let (unseen, cells) = (
        left["unseen_cells"].as_u64().unwrap(),
        left["cells"].as_u64().unwrap(),
    );
    assert!(unseen * 2 > cells && unseen > 1000, "{second}");
    assert!(views(second).contains(&"left".to_string()), "{second}");
    assert_eq!(side(second, "right")["taken"], false, "{second}");
}
