use std::cell::RefCell;
use std::rc::Rc;
use std::time::Instant;

use rhai::{Dynamic, Engine, EvalAltResult, NativeCallContext};
use serde::Serialize;
use serde_json::{Value, json};

use super::log_budget::LogBudget;
use super::planner_host::{PlanSession, PlannerHost};
use super::planner_state::{
    ActiveSubgoal, FrontierView, GroundingView, PlaceView, PlannerState, PoseView, Retrieval,
    ViewRef, recent_feedback,
};
use crate::harness::Harness;
use crate::script::{from_dyn, outside_script, script_err, to_dyn};
use crate::tool_api::{Feedback, Status};
use crate::tools::{Dispatched, ToolRegistry, dispatch, offered_actions, update, validate};
use crate::validate::Checked;

/// What a script holds: a handle on the harness, its tools and the planner. It exposes
/// agent-visible state and the decision API only; no function here reads ground truth
/// (tested in tests/episodes/no_ground_truth.rs).
#[derive(Clone)]
pub struct HarnessHandle {
    pub harness: Rc<RefCell<Harness>>,
    pub tools: Rc<ToolRegistry>,
    pub planner: Rc<RefCell<PlannerHost>>,
    /// What `h.log` may still write (per decision and per run).
    pub log: Rc<RefCell<LogBudget>>,
}

type Fallible<T> = Result<T, Box<EvalAltResult>>;

fn harness_err(e: crate::harness::HarnessError) -> Box<EvalAltResult> {
    script_err("harness", e.to_string())
}

fn feedback_dyn(fb: &Feedback) -> Dynamic {
    to_dyn(&fb.to_json())
}

/// A read-only view as a script value. A value that does not serialise is an error the
/// script sees (and the episode's events record), never a silent `()`.
fn script_value<T: Serialize + ?Sized>(what: &str, v: &T) -> Fallible<Dynamic> {
    let json =
        serde_json::to_value(v).map_err(|e| script_err("serialize", format!("h.{what}(): {e}")))?;
    rhai::serde::to_dynamic(&json).map_err(|e| script_err("serialize", format!("h.{what}(): {e}")))
}

/// Names of every function registered on `HarnessHandle`, kept in one list so the
/// ground-truth test can prove it covers the whole surface.
pub const API_FUNCTIONS: &[&str] = &[
    "observation_stale",
    "invoke",
    "record_event",
    "consolidate_graph",
    "active_subgoal",
    "retrieve",
    "prompt",
    "plan",
    "update_progress",
    "validate",
    "dispatch",
    "update",
    "terminal",
    "task",
    "pose",
    "steps",
    "max_steps",
    "budget_left",
    "budget_auto_stop",
    "todos",
    "add_todo",
    "init_todos",
    "offered_actions",
    "frontiers",
    "last_grounding",
    "last_feedback",
    "recent_feedback",
    "target_hypothesis",
    "latest_views",
    "decision",
    "places",
    "entities",
    "failures",
    "not_targets",
    "backtracked_places",
    "vanished_targets",
    "bbox_scale",
    "todo_rejections",
    "lean_json",
    "tools",
    "log",
    "state",
    "map_image",
    "map_image_mode",
    "recalled_views",
];

/// The checked proposal and the dispatched result as scripts see them: readable, but only
/// the engine makes them, so dispatch never runs an unchecked proposal and update never
/// applies forged feedback.
fn register_tokens(engine: &mut Engine) {
    engine.register_type_with_name::<Checked>("Checked");
    engine.register_get("accepted", |c: &mut Checked| c.is_accepted());
    engine.register_get("reason", |c: &mut Checked| c.reason().to_string());
    engine.register_get("detail", |c: &mut Checked| c.detail().to_string());
    engine.register_get("tool", |c: &mut Checked| c.tool().to_string());

    engine.register_type_with_name::<Dispatched>("Feedback");
    engine.register_get("tool", |d: &mut Dispatched| d.feedback().tool.clone());
    engine.register_get("status", |d: &mut Dispatched| {
        script_value("status", &d.feedback().status)
    });
    engine.register_get("failure", |d: &mut Dispatched| {
        script_value("failure", &d.feedback().failure)
    });
    engine.register_get("measurements", |d: &mut Dispatched| {
        to_dyn(&Value::Object(d.feedback().measurements.clone()))
    });
    engine.register_get("evidence_ids", |d: &mut Dispatched| {
        script_value("evidence_ids", &d.feedback().evidence_ids)
    });
    engine.register_get("steps_used", |d: &mut Dispatched| {
        d.feedback().steps_used as i64
    });
    engine.register_fn("to_map", |d: &mut Dispatched| feedback_dyn(d.feedback()));
    engine.register_fn("to_json", |d: &mut Dispatched| {
        d.feedback().to_json().to_string()
    });
}

pub fn register_api(engine: &mut Engine) {
    engine.register_type_with_name::<HarnessHandle>("Harness");
    register_tokens(engine);

    engine.register_fn("observation_stale", |h: &mut HarnessHandle| {
        h.harness.borrow().observation_stale()
    });
    engine.register_fn(
        "invoke",
        |h: &mut HarnessHandle, tool: &str, args: rhai::Map| -> Fallible<Dynamic> {
            let args = from_dyn(&Dynamic::from_map(args))?;
            let mut hb = h.harness.borrow_mut();
            let out = outside_script(|| {
                let checked = validate(
                    &mut hb,
                    &h.tools,
                    &json!({"action": {"tool": tool, "args": args}}),
                );
                dispatch(&mut hb, &h.tools, &checked)
            })
            .map_err(harness_err)?;
            let fb = out.feedback();
            // A direct call (e.g. the loop's observe) is not the decision's proposal.
            hb.record_mut().proposal = None;
            if fb.status != Status::Ok {
                let steps = hb.steps();
                hb.working_mut()
                    .push_feedback(&fb.tool, steps, fb.to_json());
            }
            Ok(feedback_dyn(fb))
        },
    );
    engine.register_fn("record_event", |h: &mut HarnessHandle| {
        h.harness.borrow_mut().record_observation_event()
    });
    engine.register_fn(
        "consolidate_graph",
        |h: &mut HarnessHandle| -> Fallible<Dynamic> {
            let place = h
                .harness
                .borrow_mut()
                .consolidate_graph()
                .map_err(harness_err)?;
            Ok(place.map(Dynamic::from).unwrap_or(Dynamic::UNIT))
        },
    );
    engine.register_fn("active_subgoal", |h: &mut HarnessHandle| {
        script_value("active_subgoal", &ActiveSubgoal::of(&h.harness.borrow()))
    });
    engine.register_fn(
        "retrieve",
        |h: &mut HarnessHandle, goal: Dynamic| -> Fallible<Dynamic> {
            let text = match goal.clone().try_cast::<rhai::Map>() {
                Some(m) => m.get("text").map(|t| t.to_string()).unwrap_or_default(),
                None => goal.to_string(),
            };
            let set = h
                .harness
                .borrow_mut()
                .retrieve(&text)
                .map_err(harness_err)?;
            Ok(to_dyn(&set))
        },
    );
    engine.register_fn(
        "prompt",
        |ctx: NativeCallContext,
         h: &mut HarnessHandle,
         role: &str,
         memory: Dynamic|
         -> Fallible<Dynamic> {
            let started = Instant::now();
            let ast = h
                .planner
                .borrow()
                .scripts
                .ast(&format!("prompts/{role}"))
                .cloned();
            let Some(ast) = ast else {
                return Err(script_err(
                    "no_prompt",
                    format!("no prompt flow scripts/prompts/{role}.rhai"),
                ));
            };
            let mut scope = rhai::Scope::new();
            let out = outside_script(|| {
                ctx.engine()
                    .call_fn::<Dynamic>(&mut scope, &ast, "build", (h.clone(), memory))
            });
            h.harness.borrow_mut().add_script_time(started.elapsed());
            out
        },
    );
    engine.register_fn(
        "plan",
        |ctx: NativeCallContext,
         h: &mut HarnessHandle,
         role: &str,
         context: Dynamic|
         -> Fallible<Dynamic> {
            let context_json = from_dyn(&context)?;
            let started = Instant::now();
            let session = PlanSession {
                harness: &h.harness,
                tools: &h.tools,
                planner: &h.planner,
            };
            let out =
                outside_script(|| PlannerHost::plan(&session, ctx.engine(), role, &context_json));
            h.harness.borrow_mut().add_planner_time(started.elapsed());
            let (proposal, record) = out.map_err(|e| script_err("planner", e))?;
            h.harness.borrow_mut().record_mut().planner = Some(record);
            Ok(to_dyn(&proposal))
        },
    );
    engine.register_fn(
        "update_progress",
        |h: &mut HarnessHandle, proposal: Dynamic| -> Fallible<()> {
            // A value that is not JSON carries no TODO updates; validate reports it.
            if let Ok(p) = from_dyn(&proposal) {
                let mut harness = h.harness.borrow_mut();
                harness.record_reply_notes(&p);
                harness.apply_todo_updates(&p).map_err(harness_err)?;
            }
            Ok(())
        },
    );
    engine.register_fn(
        "validate",
        |h: &mut HarnessHandle, proposal: Dynamic| -> Fallible<Checked> {
            let p = from_dyn(&proposal).unwrap_or_else(|e| json!({"malformed": e.to_string()}));
            Ok(outside_script(|| {
                validate(&mut h.harness.borrow_mut(), &h.tools, &p)
            }))
        },
    );
    engine.register_fn(
        "dispatch",
        |h: &mut HarnessHandle, checked: Checked| -> Fallible<Dispatched> {
            outside_script(|| dispatch(&mut h.harness.borrow_mut(), &h.tools, &checked))
                .map_err(harness_err)
        },
    );
    engine.register_fn(
        "update",
        |h: &mut HarnessHandle, dispatched: Dispatched| -> Fallible<()> {
            let applied = outside_script(|| update(&mut h.harness.borrow_mut(), &dispatched))
                .map_err(harness_err)?;
            if applied {
                Ok(())
            } else {
                Err(script_err(
                    "bad_feedback",
                    "update() was already called with this feedback; each dispatch is applied once",
                ))
            }
        },
    );
    engine.register_fn(
        "update",
        |_h: &mut HarnessHandle, _feedback: rhai::Map| -> Fallible<()> {
            Err(script_err(
                "bad_feedback",
                "update() takes the feedback h.dispatch(checked) returned, not a map: feedback cannot be made by a script",
            ))
        },
    );
    engine.register_fn("terminal", |h: &mut HarnessHandle| {
        h.harness.borrow().is_terminal()
    });
    engine.register_fn("task", |h: &mut HarnessHandle| {
        script_value("task", h.harness.borrow().task())
    });
    engine.register_fn("pose", |h: &mut HarnessHandle| {
        script_value("pose", &PoseView::of(&h.harness.borrow()))
    });
    engine.register_fn("steps", |h: &mut HarnessHandle| {
        h.harness.borrow().steps() as i64
    });
    engine.register_fn("max_steps", |h: &mut HarnessHandle| {
        h.harness.borrow().max_steps() as i64
    });
    engine.register_fn("budget_left", |h: &mut HarnessHandle| {
        h.harness.borrow().budget_left() as i64
    });
    engine.register_fn("budget_auto_stop", |h: &mut HarnessHandle| {
        h.harness.borrow_mut().budget_auto_stop_due()
    });
    engine.register_fn("todos", |h: &mut HarnessHandle| {
        script_value("todos", h.harness.borrow().progress().items())
    });
    engine.register_fn(
        "add_todo",
        |h: &mut HarnessHandle, text: &str, kind: &str| h.harness.borrow_mut().add_todo(text, kind),
    );
    engine.register_fn(
        "init_todos",
        |h: &mut HarnessHandle, reply: Dynamic| -> Fallible<i64> {
            let v = from_dyn(&reply)?;
            Ok(h.harness.borrow_mut().init_todos(&v) as i64)
        },
    );
    engine.register_fn("offered_actions", |h: &mut HarnessHandle| {
        script_value(
            "offered_actions",
            &offered_actions(&h.harness.borrow(), &h.tools),
        )
    });
    engine.register_fn("frontiers", |h: &mut HarnessHandle| {
        script_value("frontiers", &FrontierView::list(&h.harness.borrow()))
    });
    // `()` before any grounding.
    engine.register_fn("last_grounding", |h: &mut HarnessHandle| {
        script_value("last_grounding", &GroundingView::of(&h.harness.borrow()))
    });
    engine.register_fn("last_feedback", |h: &mut HarnessHandle| {
        h.harness
            .borrow()
            .working()
            .last_feedback()
            .map(|f| to_dyn(&f.feedback))
            .unwrap_or(Dynamic::UNIT)
    });
    engine.register_fn("recent_feedback", |h: &mut HarnessHandle| {
        script_value("recent_feedback", &recent_feedback(&h.harness.borrow()))
    });
    // `()` without a hypothesis.
    engine.register_fn("target_hypothesis", |h: &mut HarnessHandle| {
        script_value("target_hypothesis", &h.harness.borrow().working().target())
    });
    engine.register_fn("latest_views", |h: &mut HarnessHandle| {
        script_value("latest_views", &ViewRef::latest(&h.harness.borrow()))
    });
    engine.register_fn("decision", |h: &mut HarnessHandle| {
        h.harness.borrow().decision() as i64
    });
    engine.register_fn("places", |h: &mut HarnessHandle| {
        script_value("places", &PlaceView::list(&h.harness.borrow()))
    });
    engine.register_fn("entities", |h: &mut HarnessHandle| {
        let hb = h.harness.borrow();
        let list: Vec<_> = hb.graph().entities().collect();
        script_value("entities", &list)
    });
    engine.register_fn("failures", |h: &mut HarnessHandle| {
        script_value("failures", h.harness.borrow().reflection().recent(8))
    });
    // Objects the stop verifier refused as not the target (entity-level reflection), as
    // `#{query, position, entity_id, step}`.
    engine.register_fn("not_targets", |h: &mut HarnessHandle| {
        script_value("not_targets", h.harness.borrow().stops().not_targets())
    });
    // The `pl-` places backtracked to this episode, in order (repeats kept).
    engine.register_fn("backtracked_places", |h: &mut HarnessHandle| {
        script_value(
            "backtracked_places",
            h.harness.borrow().stops().backtrack_places(),
        )
    });
    // Target hypotheses an approach arrived at and did not find again (inconsistent
    // grounding), as `#{query, position, step}`; empty without event memory.
    engine.register_fn("vanished_targets", |h: &mut HarnessHandle| {
        script_value("vanished_targets", h.harness.borrow().targets().vanished())
    });
    // The planner state (planner_state.rs) the prompt flows hand on and the offline planner
    // decides from; `memory` is the retrieval set `h.retrieve` returned.
    engine.register_fn(
        "state",
        |h: &mut HarnessHandle, memory: rhai::Map| -> Fallible<Dynamic> {
            let memory = from_dyn(&Dynamic::from_map(memory))?;
            let hb = h.harness.borrow();
            let state = PlannerState::of(&hb, &h.tools, Retrieval::from_map(&memory));
            script_value("state", &state)
        },
    );
    // Without a retrieval set (say for init): `places` and `retrieved` are `()`.
    engine.register_fn("state", |h: &mut HarnessHandle| -> Fallible<Dynamic> {
        let hb = h.harness.borrow();
        let state = PlannerState::of(&hb, &h.tools, Retrieval::default());
        script_value("state", &state)
    });
    // How the planner's `role` replies write `bbox_2d`: "normalized_1000" | "pixels".
    engine.register_fn("bbox_scale", |h: &mut HarnessHandle, role: &str| {
        match h.planner.borrow().bbox_scale(role) {
            crate::planner::BboxScale::Pixels => "pixels".to_string(),
            crate::planner::BboxScale::Normalized1000 => "normalized_1000".to_string(),
        }
    });
    // The TODO ops the last reply had refused, as `#{code, reason, todo_id, index}`.
    engine.register_fn("todo_rejections", |h: &mut HarnessHandle| {
        script_value("todo_rejections", h.harness.borrow().todo_rejections())
    });
    // JSON for prompt text, numbers rounded (see planner::lean).
    engine.register_fn(
        "lean_json",
        |_h: &mut HarnessHandle, v: Dynamic| -> Fallible<String> {
            Ok(crate::planner::lean::lean_json(&from_dyn(&v)?))
        },
    );
    engine.register_fn("tools", |h: &mut HarnessHandle| {
        to_dyn(&h.tools.openai_tools())
    });
    // The map image when this prompt should carry one (the run's `map_image` mode, or a
    // `show_map` last decision), as `#{observation_id, caption, width, height, sha256,
    // labels}`; `()` otherwise. Each call that returns one renders and records a new image.
    engine.register_fn("map_image", |h: &mut HarnessHandle| -> Fallible<Dynamic> {
        let mut hb = h.harness.borrow_mut();
        if !hb.take_map_due() {
            return Ok(Dynamic::UNIT);
        }
        let map = super::map_image::render_map_image(&mut hb).map_err(harness_err)?;
        script_value("map_image", &map)
    });
    // "off" | "every_decision" | "on_request" (the planner block's `map_image`).
    engine.register_fn("map_image_mode", |h: &mut HarnessHandle| {
        h.harness.borrow().map_image_mode().as_str().to_string()
    });
    // The views `recall` asked for since the last prompt, as `#{observation_id, asked_for,
    // view, step, caption}`; each is handed out once.
    engine.register_fn("recalled_views", |h: &mut HarnessHandle| -> Fallible<Dynamic> {
        let recalled = h.harness.borrow_mut().take_recalls();
        let list: Vec<Value> = recalled
            .iter()
            .map(|r| {
                let named = if r.asked_for == r.observation_id {
                    String::new()
                } else {
                    format!(", the best view of {}", r.asked_for)
                };
                json!({
                    "observation_id": r.observation_id,
                    "asked_for": r.asked_for,
                    "view": r.view,
                    "step": r.step,
                    "caption": format!("Recalled {} view from step {}{named} [{}]", r.view, r.step, r.observation_id),
                })
            })
            .collect();
        script_value("recalled_views", &list)
    });
    engine.register_fn("log", |h: &mut HarnessHandle, text: &str| {
        let mut harness = h.harness.borrow_mut();
        let decision = harness.decision();
        if let Some(text) = h.log.borrow_mut().admit(decision, text) {
            harness
                .record_mut()
                .note(crate::record::EventNote::new("script_log").detail(text));
        }
    });
}
