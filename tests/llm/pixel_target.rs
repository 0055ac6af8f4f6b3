//! Pixel targets in the pybullet world through the loopback server: the scripted model
//! points at a wall in the current forward view and is refused with the measured reason,
//! which the next plan request carries; it then points at the floor and the agent walks to
//! the point the harness resolved.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use crate::common::episode::{
    assert_ok, events, init_reply, llm_planner, message_text, plan_reply, role_of, run,
    scenario_with, verify_stop,
};
use crate::common::fake_openai::{Captured, FakeOpenAi, Scripted, temp_dir};
use serde_json::json;

const SMOKE: &str = "scenarios/smoke/objectnav-in-view.yaml";

/// Focal length in pixels of the 640 x 480, 79 degree camera (0.88 m up, at (1.0, 2.5)
/// facing +x).
fn fx() -> f64 {
    320.0 / 39.5f64.to_radians().tan()
}
/// Left of the centre and above the horizon: the side wall at y = 5, 1.2 m up (over the sofa).
const WALL_PX: [u32; 2] = [10, 200];
/// Left of the centre, below the horizon: open floor between the chair and the sofa.
const FLOOR_PX: [u32; 2] = [100, 440];

/// The floor point under FLOOR_PX, by the pinhole model: depth 0.88 fx / (v - 240), then
/// (320 - u) depth / fx to the left (+y).
fn floor_point() -> [f64; 2] {
    let depth = 0.88 * fx() / (FLOOR_PX[1] as f64 - 240.0);
    [
        1.0 + depth,
        2.5 + (320.0 - FLOOR_PX[0] as f64) * depth / fx(),
    ]
}

fn user_text(req: &Captured) -> String {
    message_text(&req.json()["messages"][1])
}

/// The forward view id from the plan prompt's "Current views" list.
fn forward_view(text: &str) -> Option<String> {
    let line = text.lines().find(|l| l.ends_with("(forward)"))?;
    Some(
        line.trim_start_matches("- ")
            .split_whitespace()
            .next()?
            .to_string(),
    )
}

fn pixel_reply(ob: &str, px: [u32; 2]) -> String {
    json!({"todo_updates": [], "action": {"tool": "navigate_to",
           "args": {"observation_id": ob, "pixel": px}}, "stop": false})
    .to_string()
}

/// The model: a wall pixel, then a floor pixel of the same view, then it looks around.
struct PixelModel {
    plans: AtomicUsize,
    view: Mutex<Option<String>>,
}

impl PixelModel {
    fn respond(&self, req: &Captured) -> Scripted {
        match role_of(req) {
            "init" => Scripted::ok(&init_reply()),
            "verify" => Scripted::ok(&verify_stop()),
            "plan" => {
                let n = self.plans.fetch_add(1, Ordering::SeqCst);
                let mut view = self.view.lock().expect("view lock");
                if view.is_none() {
                    *view = forward_view(&user_text(req));
                }
                let Some(ob) = view.clone() else {
                    return Scripted::status(500, "no forward view in the plan prompt");
                };
                match n {
                    0 => Scripted::ok(&pixel_reply(&ob, WALL_PX)),
                    1 => Scripted::ok(&pixel_reply(&ob, FLOOR_PX)),
                    _ => Scripted::ok(&plan_reply("observe", false)),
                }
            }
            other => Scripted::status(500, &format!("no reply scripted for {other}")),
        }
    }
}

#[test]
fn a_wall_pixel_is_refused_then_a_floor_pixel_is_reached() {
    let model = PixelModel {
        plans: AtomicUsize::new(0),
        view: Mutex::new(None),
    };
    let server = FakeOpenAi::start_responder(move |req| model.respond(req));
    let dir = temp_dir("llm-pixel-target");
    let scenario = scenario_with(SMOKE, &dir, llm_planner(&server.base_url(), 2.0, 1), 40);
    let out = dir.join("run");
    assert_ok(&run(&scenario, &out, &[]));
    let ev = events(&out);
    let navs: Vec<_> = ev
        .iter()
        .filter(|e| e.tool.as_deref() == Some("navigate_to"))
        .collect();
    assert!(navs.len() >= 2, "two pixel proposals: {navs:?}");

    // The wall pixel: refused at validation with its reason and the height it measured.
    let wall = navs[0].validation.as_ref().expect("validated");
    assert!(!wall.accepted, "{wall:?}");
    assert_eq!(wall.reason, "pixel_on_wall", "{wall:?}");
    assert!(wall.detail.contains("m above the floor"), "{}", wall.detail);
    let plans: Vec<String> = server
        .requests()
        .iter()
        .filter(|r| role_of(r) == "plan")
        .map(user_text)
        .collect();
    assert!(
        plans.len() >= 2
            && plans[1].contains("pixel_on_wall")
            && plans[1].contains("above the floor"),
        "the next plan request carries the refusal:\n{}",
        plans.get(1).map(String::as_str).unwrap_or("(none)")
    );

    // The floor pixel: accepted, resolved to the hand-computed point, and walked to.
    let floor = navs[1];
    assert!(floor.validation.as_ref().is_some_and(|v| v.accepted));
    let fb = floor.feedback.as_ref().expect("feedback");
    assert_eq!(fb.status.as_str(), "ok", "{fb:?}");
    assert_eq!(fb.measurements["kind"], "pixel");
    let resolved: [f64; 2] =
        serde_json::from_value(fb.measurements["resolved_xy"].clone()).expect("resolved_xy");
    let want = floor_point();
    assert!(
        (resolved[0] - want[0]).hypot(resolved[1] - want[1]) < 0.05,
        "resolved {resolved:?}, by hand {want:?}"
    );
    let last = ev.last().expect("decisions").pose;
    assert!(
        last.dist_to(resolved) < 0.3,
        "the agent ends at {last:?}, the point was {resolved:?}"
    );
    assert_eq!(fb.measurements["pixel"], json!(FLOOR_PX));
    let depth = fb.measurements["depth_m"].as_f64().unwrap_or(f64::NAN);
    assert!((depth - 0.88 * fx() / 200.0).abs() < 0.05, "depth {depth}");
}
