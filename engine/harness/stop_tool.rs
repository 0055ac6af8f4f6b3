use serde_json::{Value, json};

use super::core::{Harness, HarnessError, Terminal};
use super::ground::{anchor, to_pixels};
use super::observe::ViewSet;
use crate::graph::FailureTarget;
use crate::memory::FailureKind;
use crate::python::DepthStats;
use crate::state::Action;
use crate::stop::{StopInputs, evaluate_stop, route_progress};
use crate::tools::Feedback;

impl Harness {
    /// request_stop: the only path to an environment STOP. The planner's request is checked
    /// against fresh evidence (F_semantic AND F_geometric AND F_progress); a rejection is
    /// recorded and the episode goes on.
    pub fn request_stop(&mut self, args: &Value) -> Result<Feedback, HarnessError> {
        let tool = "request_stop";
        if !self.switches.stop_validation {
            self.env_step(Action::Stop, false)?;
            self.terminal = Some(Terminal {
                stopped: true,
                reason: "stop_unvalidated".into(),
            });
            self.record.stop_checks = Some(json!({"skipped": true}));
            return Ok(Feedback::ok(tool)
                .with("accepted", true)
                .with("validated", false)
                .steps(1));
        }
        if self.observation_stale() {
            // Fresh evidence means a view from where the agent stands now (no rotation cost).
            self.observe_views(ViewSet::Forward)?;
        }
        let inputs = if self.task.instruction.is_some() && self.route_is_final_stage() {
            self.route_stop_inputs(args)?
        } else {
            self.object_stop_inputs(args)?
        };
        let checks = evaluate_stop(&inputs, &self.cfg.stop);
        let checks_json = serde_json::to_value(&checks).unwrap_or(Value::Null);
        self.record.stop_checks = Some(checks_json.clone());
        if checks.accepted {
            let mode = serde_json::to_value(checks.mode).unwrap_or(Value::Null);
            self.record
                .events
                .push(json!({"kind": "stop_accepted", "reason": mode, "detail": checks.detail}));
            self.env_step(Action::Stop, false)?;
            self.terminal = Some(Terminal {
                stopped: true,
                reason: "stop_accepted".into(),
            });
            let mut fb = Feedback::ok(tool)
                .with("accepted", true)
                .with("checks", checks_json)
                .steps(1);
            if let Some(g) = &self.last_grounding {
                fb = fb.evidence(g.observation_id.clone());
            }
            return Ok(fb);
        }
        let fb = Feedback::rejected(tool, &checks.reason, checks.detail.clone())
            .with("checks", checks_json);
        let obs = self
            .last_grounding
            .as_ref()
            .map(|g| g.observation_id.clone());
        let event_id =
            self.record_failure(FailureKind::StopRejected, fb.to_json(), obs, &checks.detail);
        if let Some(ev) = self.record.events.last_mut() {
            ev["reason"] = json!(checks.reason);
        }
        if let Some(entity_id) = self
            .last_grounding
            .as_ref()
            .and_then(|g| g.entity_id.clone())
            && self.switches.graph
        {
            let target = FailureTarget::Entity { entity_id };
            let _ = self.graph.annotate_failure(
                &target,
                &self.subgoal_key(),
                "stop_rejected",
                self.steps,
                &event_id,
            );
        }
        // The rejected hypothesis is no longer the target to stop at.
        self.working.clear_target();
        Ok(fb)
    }

    /// The instruction part is done when every route TODO but the last is completed.
    fn route_is_final_stage(&self) -> bool {
        if self.task.target.is_some() {
            // Combined task: the route is only a stage; the stop is about the object.
            return false;
        }
        true
    }

    fn fresh_grounding_depth(
        &mut self,
        args: &Value,
    ) -> Result<(bool, String, Option<DepthStats>), HarnessError> {
        let Some(g) = self.last_grounding.clone() else {
            return Ok((false, "no grounded target to stop at".into(), None));
        };
        if !self.is_fresh(&g.observation_id) {
            return Ok((
                false,
                format!(
                    "grounding {} is stale for the current pose; ground again",
                    g.observation_id
                ),
                None,
            ));
        }
        let Some(frame) = self.frame(&g.observation_id) else {
            return Ok((false, "grounded frame no longer in memory".into(), None));
        };
        // The planner's box (0..1000) is measured at its centre; the harness's own grounding
        // at the detector's mask anchor.
        let [u, v] = match args
            .get("bbox_2d")
            .and_then(|b| serde_json::from_value::<[f64; 4]>(b.clone()).ok())
        {
            Some(b)
                if b.iter().all(|v| (0.0..=1000.0).contains(v))
                    && b[2] > b[0]
                    && b[3] > b[1]
                    && b != g.bbox_2d =>
            {
                anchor(
                    to_pixels(b, frame.width, frame.height),
                    frame.width,
                    frame.height,
                )
            }
            _ => g.anchor_px,
        };
        let depth_faults = self.faults.take("query_depth", u32::MAX, self.steps);
        if depth_faults.iter().any(|f| f.inject == "depth_unavailable") {
            self.record
                .events
                .push(json!({"kind": "fault", "detail": "depth unavailable (injected)"}));
            return Ok((true, format!("{} on {}", g.query, g.observation_id), None));
        }
        let noise = depth_faults
            .iter()
            .find(|f| f.inject == "depth_noise")
            .map(|f| f.magnitude.unwrap_or(1.0))
            .unwrap_or(0.0);
        let stats = self.measure_depth(&frame, [u, v], noise, self.seed + self.steps as u64);
        let depth = match stats {
            Ok(s) => Some(s),
            Err(e) => {
                self.python_failure("request_stop", &e);
                None
            }
        };
        Ok((
            true,
            format!(
                "{} visible on fresh view {} ({})",
                g.query, g.observation_id, g.view
            ),
            depth,
        ))
    }

    /// Distance to the projected navigation target: the grounded point the agent last
    /// navigated toward (before standoff), else the current grounding's projection.
    fn projected_distance(&self) -> Option<f64> {
        let target = self
            .nav_requested
            .or_else(|| self.last_grounding.as_ref().and_then(|g| g.projected_xy))?;
        Some(self.pose.dist_to(target))
    }

    fn object_stop_inputs(&mut self, args: &Value) -> Result<StopInputs, HarnessError> {
        let (semantic, semantic_detail, depth) = self.fresh_grounding_depth(args)?;
        let target = self.task.target.clone().unwrap_or_default();
        let grounded_target = self
            .last_grounding
            .as_ref()
            .is_some_and(|g| g.query == target);
        let (progress, progress_detail) = if !grounded_target {
            (
                false,
                format!("the grounded object is not the task target `{target}`"),
            )
        } else if self.switches.memory && self.working.target().is_none() {
            (
                false,
                "no verified target hypothesis in working memory".to_string(),
            )
        } else {
            (true, "verified target hypothesis".to_string())
        };
        Ok(StopInputs {
            semantic,
            semantic_detail,
            depth,
            projected_dist_m: self.projected_distance(),
            progress,
            progress_detail,
        })
    }

    /// Instruction following: the final route segment must be the one left, and the
    /// endpoint landmark (if the planner grounded one) is measured like an object.
    fn route_stop_inputs(&mut self, args: &Value) -> Result<StopInputs, HarnessError> {
        let (progress, progress_detail) = route_progress(self.progress.items());
        let (semantic, semantic_detail, depth) = if self
            .last_grounding
            .as_ref()
            .is_some_and(|g| self.is_fresh(&g.observation_id))
        {
            self.fresh_grounding_depth(args)?
        } else {
            // No landmark in view: the endpoint is supported by arriving at the projected target.
            (
                self.nav_target.is_some(),
                "endpoint supported by the projected navigation target".to_string(),
                None,
            )
        };
        Ok(StopInputs {
            semantic,
            semantic_detail,
            depth,
            projected_dist_m: self.projected_distance(),
            progress,
            progress_detail,
        })
    }
}
