use serde_json::{Map, Value, json};

use super::core::{Harness, HarnessError, Terminal};
use super::observe::ViewSet;
use crate::graph::{FailureTarget, RetrievalQuery};
use crate::memory::{FailureKind, NewFailure, parse_updates};
use crate::tools::{Feedback, Rejection, Status, ToolOrigin};

/// A proposal that went through validation. Only `Harness::validate` makes one, so a
/// script cannot reach `dispatch` with an unchecked proposal.
#[derive(Debug, Clone)]
pub struct Checked {
    pub(crate) tool: String,
    pub(crate) args: Value,
    pub(crate) rejection: Option<Rejection>,
}

impl Checked {
    pub fn accepted(&self) -> bool {
        self.rejection.is_none()
    }
    pub fn tool(&self) -> &str {
        &self.tool
    }
    pub fn reason(&self) -> &str {
        self.rejection
            .as_ref()
            .map(|r| r.code.as_str())
            .unwrap_or("ok")
    }
    pub fn detail(&self) -> &str {
        self.rejection
            .as_ref()
            .map(|r| r.detail.as_str())
            .unwrap_or("")
    }
}

/// An action the harness offers the planner this decision (the prompt lists them).
#[derive(Debug, Clone, serde::Serialize)]
pub struct OfferedAction {
    pub id: String,
    pub tool: String,
    pub args: Value,
    pub description: String,
}

impl Harness {
    /// Actions that are legal now, named so a planner can pick one by id.
    pub fn offered_actions(&self) -> Vec<OfferedAction> {
        let mut out = vec![
            OfferedAction {
                id: "observe".into(),
                tool: "observe".into(),
                args: json!({"views": "four"}),
                description: "look around (4 views, 12 steps)".into(),
            },
            OfferedAction {
                id: "observe_panorama".into(),
                tool: "observe_panorama".into(),
                args: json!({}),
                description: "12-view panorama (12 steps)".into(),
            },
        ];
        if let Some(t) = &self.task.target {
            out.push(OfferedAction {
                id: "ground_target".into(),
                tool: "ground_target".into(),
                args: json!({"query": t}),
                description: format!("look for the {t} in the current views"),
            });
        }
        for dir in ["forward", "left", "right", "behind"] {
            out.push(OfferedAction {
                id: format!("navigate to {dir}"),
                tool: "navigate_to".into(),
                args: json!({"direction": dir}),
                description: format!("walk about 2 m {dir} along free space"),
            });
        }
        for (i, f) in self.frontiers().iter().enumerate().take(6) {
            out.push(OfferedAction {
                id: format!("explore frontier-{i}"),
                tool: "navigate_to".into(),
                args: json!({"frontier": i}),
                description: format!(
                    "explore the frontier at ({:.1}, {:.1}), {} cells, {:.1} m away",
                    f.0[0],
                    f.0[1],
                    f.1,
                    self.pose.dist_to(f.0)
                ),
            });
        }
        if let Some(g) = &self.last_grounding
            && let Some(xy) = g.projected_xy
        {
            out.push(OfferedAction {
                id: "approach target".into(),
                tool: "navigate_to".into(),
                args: json!({"target": xy, "standoff_m": 0.6}),
                description: format!(
                    "approach the grounded {} at ({:.1}, {:.1})",
                    g.query, xy[0], xy[1]
                ),
            });
        }
        if self.switches.graph
            && let Some(here) = &self.current_place
        {
            for p in self.graph.neighbors(here).into_iter().take(4) {
                out.push(OfferedAction {
                    id: format!("backtrack {p}"),
                    tool: "backtrack".into(),
                    args: json!({"place_id": p}),
                    description: format!("return to place {p}"),
                });
            }
        }
        // User tools are offered by name when their defaults are valid arguments; any tool
        // can also be called as {tool, args}.
        for t in self.registry.user_tools() {
            if self.registry.check_args(&t.spec.name, &json!({})).is_ok() {
                out.push(OfferedAction {
                    id: t.spec.name.clone(),
                    tool: t.spec.name.clone(),
                    args: json!({}),
                    description: t.spec.description.clone(),
                });
            }
        }
        out.push(OfferedAction {
            id: "request_stop".into(),
            tool: "request_stop".into(),
            args: json!({}),
            description: "ask the harness to stop here (validated)".into(),
        });
        out
    }

    /// Progress first (paper: update progress before acting): each TODO update is applied
    /// or rejected with its reason, and rejections go to reflection memory.
    pub fn apply_todo_updates(&mut self, proposal: &Value) {
        if !self.switches.memory {
            return;
        }
        let Some(updates) = proposal.get("todo_updates") else {
            return;
        };
        let parsed = parse_updates(updates);
        let evidence = self.evidence.clone();
        let results = self.progress.apply_parsed(parsed, &evidence);
        for r in results {
            match r {
                Ok(applied) => self
                    .record
                    .todo_updates
                    .push(serde_json::to_value(&applied).unwrap_or(Value::Null)),
                Err(rejection) => {
                    let failure = NewFailure::update_rejected(
                        &rejection,
                        self.active_subgoal_ref(),
                        self.pose,
                        self.steps,
                        self.elapsed_s(),
                    );
                    let detail = failure.detail.clone();
                    let event_id = self
                        .reflection
                        .record(&mut self.ids, failure)
                        .event_id
                        .clone();
                    let value = serde_json::to_value(&rejection).unwrap_or(Value::Null);
                    self.record.events.push(json!({"kind": "update_rejected", "event_id": event_id, "reason": value.get("code").cloned().unwrap_or(Value::Null), "detail": detail}));
                    self.record.todo_updates.push(json!({"rejected": value}));
                }
            }
        }
        self.on_subgoal_maybe_changed();
    }

    /// The init role's reply `{todos: [{text, kind}]}` becomes the TODO list; the first
    /// item starts active. Returns how many items were added.
    pub fn init_todos(&mut self, reply: &Value) -> usize {
        if !self.switches.memory {
            return 0;
        }
        let items = reply
            .get("todos")
            .and_then(Value::as_array)
            .cloned()
            .unwrap_or_default();
        let mut added = Vec::new();
        for item in items.iter().take(32) {
            let text = item
                .get("text")
                .and_then(Value::as_str)
                .unwrap_or("")
                .trim();
            if text.is_empty() {
                continue;
            }
            let kind = item.get("kind").and_then(Value::as_str).unwrap_or("route");
            added.push(
                self.progress
                    .add(&text.chars().take(300).collect::<String>(), kind),
            );
        }
        if let Some(first) = added.first() {
            let update = json!([{"todo_id": first, "status": "active"}]);
            let evidence = self.evidence.clone();
            let _ = self
                .progress
                .apply_parsed(parse_updates(&update), &evidence);
        }
        self.on_subgoal_maybe_changed();
        added.len()
    }

    /// Failure annotations lose weight when the subgoal they were made under is left.
    pub fn on_subgoal_maybe_changed(&mut self) {
        let key = self.subgoal_key();
        if self.last_subgoal_key.as_deref() != Some(key.as_str()) {
            if self.last_subgoal_key.is_some() && self.switches.graph {
                self.graph.on_subgoal_change(&key);
            }
            self.last_subgoal_key = Some(key);
        }
    }

    fn resolve_action(&self, proposal: &Value) -> Result<(String, Value), Rejection> {
        if !proposal.is_object() {
            return Err(Rejection::new(
                "malformed_proposal",
                format!("a proposal must be a JSON object, got {proposal}"),
            ));
        }
        if proposal.get("stop").and_then(Value::as_bool) == Some(true) {
            let mut args = Map::new();
            for key in ["bbox_2d", "target_view", "analysis", "evidence_ids"] {
                if let Some(v) = proposal.get(key).filter(|v| !v.is_null()) {
                    args.insert(key.to_string(), v.clone());
                }
            }
            return Ok(("request_stop".into(), Value::Object(args)));
        }
        match proposal.get("action") {
            Some(Value::String(id)) => {
                let offered = self.offered_actions();
                let wanted = id.trim().to_lowercase();
                offered
                    .into_iter()
                    .find(|a| a.id.to_lowercase() == wanted)
                    .map(|a| (a.tool, a.args))
                    .ok_or_else(|| {
                        Rejection::new("unknown_action", format!("`{id}` is not an offered action"))
                    })
            }
            Some(Value::Object(call)) => {
                let tool = call.get("tool").and_then(Value::as_str).ok_or_else(|| {
                    Rejection::new("malformed_proposal", "action object needs a `tool` string")
                })?;
                let args = call.get("args").cloned().unwrap_or_else(|| json!({}));
                Ok((tool.to_string(), args))
            }
            Some(other) => Err(Rejection::new(
                "malformed_proposal",
                format!("`action` must be an offered action id or {{tool, args}}, got {other}"),
            )),
            None => Err(Rejection::new(
                "malformed_proposal",
                "the proposal has neither `action` nor `stop: true`",
            )),
        }
    }

    /// Validation before dispatch; every rule has a reason code.
    pub fn validate(&mut self, proposal: &Value) -> Checked {
        self.record.proposal = Some(proposal.clone());
        self.apply_todo_updates(proposal);
        let (tool, args) = match self.resolve_action(proposal) {
            Ok(r) => r,
            Err(rejection) => return self.reject("?", json!({}), rejection),
        };
        if let Err(r) = self.registry.check_args(&tool, &args) {
            return self.reject(&tool, args, r);
        }
        if let Err(r) = self.check_provenance(&tool, &args) {
            return self.reject(&tool, args, r);
        }
        if let Err(r) = self.check_subgoal(&tool, &args) {
            return self.reject(&tool, args, r);
        }
        if let Err(r) = self.check_failure_history(&tool, &args) {
            return self.reject(&tool, args, r);
        }
        if matches!(tool.as_str(), "navigate_to" | "backtrack")
            && let Err(r) = self.check_navigation_target(&tool, &args)
        {
            return self.reject(&tool, args, r);
        }
        self.record.validation = Some(json!({"accepted": true, "reason": "ok", "detail": ""}));
        Checked {
            tool,
            args,
            rejection: None,
        }
    }

    fn reject(&mut self, tool: &str, args: Value, rejection: Rejection) -> Checked {
        self.record.tool = Some(tool.to_string());
        self.record.args = Some(args.clone());
        self.record.validation =
            Some(json!({"accepted": false, "reason": rejection.code, "detail": rejection.detail}));
        let fb = Feedback::rejected(tool, &rejection.code, rejection.detail.clone());
        self.record_failure(
            FailureKind::ProposalRejected,
            fb.to_json(),
            None,
            &format!("{}: {}", rejection.code, rejection.detail),
        );
        if let Some(ev) = self.record.events.last_mut() {
            ev["reason"] = json!(rejection.code);
        }
        Checked {
            tool: tool.to_string(),
            args,
            rejection: Some(rejection),
        }
    }

    /// Evidence provenance and recency: cited ids exist; measured views are current.
    fn check_provenance(&self, tool: &str, args: &Value) -> Result<(), Rejection> {
        if let Some(ids) = args.get("evidence_ids").and_then(Value::as_array) {
            for id in ids.iter().filter_map(Value::as_str) {
                if !self.evidence.contains(id) {
                    return Err(Rejection::new(
                        "unknown_evidence",
                        format!(
                            "evidence id `{id}` does not name an observation or successful tool result"
                        ),
                    ));
                }
            }
        }
        if let Some(ob) = args.get("observation_id").and_then(Value::as_str) {
            if !self.observations.contains_key(ob) {
                return Err(Rejection::new(
                    "unknown_observation",
                    format!("no observation `{ob}`"),
                ));
            }
            if tool == "query_depth" && !self.is_fresh(ob) {
                return Err(Rejection::new(
                    "stale_observation",
                    format!("`{ob}` was taken at another pose; observe again"),
                ));
            }
        }
        if let Some(entity) = args.get("entity_id").and_then(Value::as_str)
            && self.graph.entity_by_id(entity).is_none()
        {
            return Err(Rejection::new(
                "unknown_entity",
                format!("no entity `{entity}` in the graph"),
            ));
        }
        if let Some(place) = args.get("place_id").and_then(Value::as_str)
            && self.graph.place_by_id(place).is_none()
        {
            return Err(Rejection::new(
                "unknown_place",
                format!("no place `{place}` in the graph"),
            ));
        }
        if tool == "query_depth"
            && args.get("observation_id").is_none()
            && self.last_grounding.is_none()
        {
            return Err(Rejection::new(
                "missing_evidence",
                "query_depth needs an observation_id or a prior grounding",
            ));
        }
        Ok(())
    }

    /// Subgoal consistency: the proposal serves the active subgoal.
    fn check_subgoal(&self, tool: &str, args: &Value) -> Result<(), Rejection> {
        let active = self.progress.active();
        if let (Some(todo), Some(a)) = (args.get("todo_id").and_then(Value::as_str), active)
            && todo != a.todo_id
        {
            return Err(Rejection::new(
                "subgoal_mismatch",
                format!(
                    "the proposal serves {todo} but the active subgoal is {}",
                    a.todo_id
                ),
            ));
        }
        if tool == "navigate_to"
            && let (Some(entity), Some(target)) = (
                args.get("entity_id").and_then(Value::as_str),
                &self.task.target,
            )
            && let Some(e) = self.graph.entity_by_id(entity)
        {
            let object_stage = active.is_none_or(|a| a.kind == "object");
            if object_stage && &e.category != target && !self.task.aliases.contains(&e.category) {
                return Err(Rejection::new(
                    "subgoal_mismatch",
                    format!(
                        "entity {entity} is a {} but the subgoal is to find a {target}",
                        e.category
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Failure history: a target that carries an applicable failure needs new evidence.
    fn check_failure_history(&self, tool: &str, args: &Value) -> Result<(), Rejection> {
        if !self.switches.graph {
            return Ok(());
        }
        let key = self.subgoal_key();
        let target = match (
            args.get("entity_id").and_then(Value::as_str),
            args.get("place_id").and_then(Value::as_str),
        ) {
            (Some(e), _) => FailureTarget::Entity {
                entity_id: e.to_string(),
            },
            (None, Some(p)) => FailureTarget::Place {
                place_id: p.to_string(),
            },
            _ => return Ok(()),
        };
        let Ok(annotations) = self.graph.annotations(&target) else {
            return Ok(());
        };
        if let Some(a) = annotations
            .iter()
            .find(|a| self.graph.is_applicable(a, &key))
        {
            return Err(Rejection::new(
                "failure_history",
                format!(
                    "{tool} target carries an applicable `{}` failure (event {}); gather new evidence first",
                    a.failure_type,
                    a.event_ids.join(", ")
                ),
            ));
        }
        Ok(())
    }

    /// Dispatch a checked proposal through the registry; a rejection comes back as feedback.
    pub fn dispatch(&mut self, checked: &Checked) -> Result<Feedback, HarnessError> {
        if let Some(r) = &checked.rejection {
            return Ok(Feedback::rejected(&checked.tool, &r.code, r.detail.clone()));
        }
        self.record.tool = Some(checked.tool.clone());
        self.record.args = Some(checked.args.clone());
        self.count_call(&checked.tool);
        let origin = self.registry.get(&checked.tool).map(|t| t.origin);
        let mut fb = match origin {
            Some(ToolOrigin::Python | ToolOrigin::Rhai) => {
                self.run_user_tool(&checked.tool, &checked.args)
            }
            Some(ToolOrigin::Rust) | None => self.dispatch_builtin(checked)?,
        };
        self.register_result(&mut fb);
        Ok(fb)
    }

    /// The eight Rust tools of the catalog, by name.
    fn dispatch_builtin(&mut self, checked: &Checked) -> Result<Feedback, HarnessError> {
        Ok(match checked.tool.as_str() {
            "observe" => {
                let set = checked
                    .args
                    .get("views")
                    .and_then(Value::as_str)
                    .and_then(ViewSet::parse)
                    .unwrap_or(ViewSet::Four);
                self.observe_with_faults("observe", set)?
            }
            "observe_panorama" => {
                self.observe_with_faults("observe_panorama", ViewSet::Panorama)?
            }
            "retrieve_memory" => self.retrieve_memory_tool(&checked.args),
            "ground_target" => self.ground_target(&checked.args)?,
            "query_depth" => self.query_depth(&checked.args)?,
            "navigate_to" => self.navigate_to(&checked.args)?,
            "backtrack" => self.backtrack(&checked.args)?,
            "request_stop" => self.request_stop(&checked.args)?,
            // Only reachable if a Rust spec is added to the catalog without an arm here.
            other => Feedback::failed(
                other,
                "no_executor",
                format!("built-in tool `{other}` has no executor"),
            ),
        })
    }

    fn observe_with_faults(&mut self, tool: &str, set: ViewSet) -> Result<Feedback, HarnessError> {
        let call = *self.tool_calls.get(tool).unwrap_or(&0);
        if self
            .faults
            .take(tool, call, self.steps)
            .iter()
            .any(|f| f.inject == "python_exception")
        {
            return Ok(self.python_fault(tool));
        }
        self.observe_views(set)
    }

    /// retrieve_memory as a tool: the same retrieval the loop runs before planning.
    fn retrieve_memory_tool(&mut self, args: &Value) -> Feedback {
        let text = args
            .get("query")
            .and_then(Value::as_str)
            .map(str::to_string)
            .unwrap_or_else(|| self.subgoal_text());
        let set = self.retrieve(&text);
        Feedback::ok("retrieve_memory").with("retrieval", set)
    }

    /// RetrieveExperience: the bounded retrieval set for the active subgoal.
    pub fn retrieve(&mut self, text: &str) -> Value {
        if !self.switches.graph {
            return json!({"place_ids": [], "text": "", "places": []});
        }
        let key = self.subgoal_key();
        let q = RetrievalQuery {
            subgoal_key: &key,
            text,
            now_step: self.steps,
            agent_xy: Some(self.pose.xy()),
        };
        let set = self.graph.retrieve(&q);
        let value = json!({
            "place_ids": set.place_ids(),
            "text": set.render_text(),
            "places": serde_json::to_value(&set.places).unwrap_or(Value::Null),
        });
        self.record.retrieval =
            Some(json!({"place_ids": value["place_ids"], "text": value["text"]}));
        value
    }

    /// UpdateHarnessState: feedback into working memory, failures into reflection memory
    /// and graph annotations, then the decision's line in events.jsonl.
    pub fn update(&mut self, fb: &Feedback) -> Result<(), HarnessError> {
        // Even the base agent sees its last feedback; the history beyond it is event memory.
        self.working
            .push_feedback(&fb.tool, self.steps, fb.to_json());
        if fb.status == Status::Failed {
            let kind = match fb.failure_kind() {
                Some("unreachable") => Some(FailureKind::UnreachableTarget),
                Some("collision") => Some(FailureKind::Collision),
                Some("no_progress") => Some(FailureKind::NoProgress),
                Some("backtrack_failed") => Some(FailureKind::FailedBacktrack),
                Some("python_exception") => None, // recorded where it was raised
                Some(_) => Some(FailureKind::ToolFailed),
                None => None,
            };
            if let Some(kind) = kind {
                let detail = fb
                    .failure
                    .as_ref()
                    .map(|f| f.detail.clone())
                    .unwrap_or_default();
                let event_id = self.record_failure(
                    kind,
                    fb.to_json(),
                    self.latest_views.first().cloned(),
                    &detail,
                );
                self.annotate_navigation_failure(fb, &event_id);
            }
        }
        self.record.feedback = Some(fb.to_json());
        if self.steps >= self.max_steps && self.terminal.is_none() {
            self.terminal = Some(Terminal {
                stopped: false,
                reason: "step_budget".into(),
            });
        }
        self.write_decision_line()?;
        Ok(())
    }

    fn annotate_navigation_failure(&mut self, fb: &Feedback, event_id: &str) {
        if !self.switches.graph {
            return;
        }
        let key = self.subgoal_key();
        let failure = fb.failure_kind().unwrap_or("failure").to_string();
        let target = if let Some(e) = fb.measurements.get("entity_id").and_then(Value::as_str) {
            FailureTarget::Entity {
                entity_id: e.to_string(),
            }
        } else if let Some(p) = fb.measurements.get("place_id").and_then(Value::as_str) {
            FailureTarget::Place {
                place_id: p.to_string(),
            }
        } else if let Some(p) = &self.current_place {
            FailureTarget::Place {
                place_id: p.clone(),
            }
        } else {
            return;
        };
        let _ = self
            .graph
            .annotate_failure(&target, &key, &failure, self.steps, event_id);
    }

    /// A script error ends the decision; the episode is recorded as failed, not the process.
    pub fn record_script_error(&mut self, message: &str) -> Result<(), HarnessError> {
        self.record.script_error = Some(message.to_string());
        self.record
            .events
            .push(json!({"kind": "script_error", "detail": message}));
        self.terminal = Some(Terminal {
            stopped: false,
            reason: "script_error".into(),
        });
        self.write_decision_line()
    }

    /// Ends the episode for a reason outside the agent (the planner endpoint is
    /// unavailable): `event` goes into this decision's line, which is written now.
    pub fn end_episode(&mut self, reason: &str, event: Value) -> Result<(), HarnessError> {
        self.record.events.push(event);
        self.terminal = Some(Terminal {
            stopped: false,
            reason: reason.into(),
        });
        self.write_decision_line()
    }

    fn write_decision_line(&mut self) -> Result<(), HarnessError> {
        self.decision += 1;
        let record = std::mem::take(&mut self.record);
        let counts = self.graph.counts();
        let frame = record
            .observation_ids
            .first()
            .or(self.latest_views.first())
            .and_then(|id| self.observations.get(id))
            .and_then(|o| o.frame_file.clone());
        let line = json!({
            "decision": self.decision,
            "step": self.steps,
            "t_s": self.elapsed_s(),
            "pose": self.pose,
            "observation_ids": record.observation_ids,
            "frame": frame,
            "subgoal": self.active_subgoal_ref(),
            "todos": self.progress.snapshot(),
            "graph": counts,
            "retrieval": record.retrieval,
            "planner": record.planner,
            "proposal": record.proposal,
            "validation": record.validation,
            "tool": record.tool,
            "args": record.args,
            "feedback": record.feedback,
            "stop_checks": record.stop_checks,
            "events": record.events,
            "todo_updates": record.todo_updates,
            "executor": self.executor_counters,
            "map": {"explored_cells": self.map.explored_cells(), "frontiers": self.frontiers().len()},
            "box": record.box_px,
            "nav_target": self.nav_target,
            "script_error": record.script_error,
            "terminal": self.terminal.is_some(),
            "terminal_reason": self.terminal.as_ref().map(|t| t.reason.clone()),
        });
        if let Some(log) = self.events_log.as_mut() {
            log.append(&line)?;
        }
        self.last_line = Some(line);
        Ok(())
    }
}
