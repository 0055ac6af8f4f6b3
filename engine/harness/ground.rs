use serde_json::{Value, json};

use super::core::{Grounding, Harness, HarnessError};
use crate::geometry::Camera;
use crate::graph::EntityObservation;
use crate::memory::{FailureKind, TargetHypothesis};
use crate::python::{DepthStats, Detection};
use crate::tools::Feedback;

/// Pixel box -> the planner's 0..1000 scale (paper Execution Contract).
pub fn to_normalized(b: [f64; 4], w: u32, h: u32) -> [f64; 4] {
    let (w, h) = (w as f64, h as f64);
    [(b[0] * 1000.0 / w).round(), (b[1] * 1000.0 / h).round(), (b[2] * 1000.0 / w).round(), (b[3] * 1000.0 / h).round()]
}

/// 0..1000 box -> pixels: x_px = W x / 1000, y_px = H y / 1000.
pub fn to_pixels(b: [f64; 4], w: u32, h: u32) -> [f64; 4] {
    let (w, h) = (w as f64, h as f64);
    [b[0] * w / 1000.0, b[1] * h / 1000.0, b[2] * w / 1000.0, b[3] * h / 1000.0]
}

/// The anchor of a box where depth is read: its centre, clamped into the image.
pub fn anchor(b: [f64; 4], w: u32, h: u32) -> [u32; 2] {
    let u = ((b[0] + b[2]) / 2.0).clamp(0.0, (w.saturating_sub(1)) as f64);
    let v = ((b[1] + b[3]) / 2.0).clamp(0.0, (h.saturating_sub(1)) as f64);
    [u as u32, v as u32]
}

impl Harness {
    fn inject_for(&mut self, tool: &str) -> Vec<crate::harness::faults::FaultRule> {
        let call = *self.tool_calls.get(tool).unwrap_or(&0);
        self.faults.take(tool, call, self.steps)
    }

    /// ground_target: find the query on the current views; the best box, its depth and the
    /// world point it projects to. A hit becomes an entity hypothesis in the graph.
    pub fn ground_target(&mut self, args: &Value) -> Result<Feedback, HarnessError> {
        let tool = "ground_target";
        let query = args
            .get("query")
            .and_then(Value::as_str)
            .map(str::to_string)
            .or_else(|| self.task.target.clone())
            .unwrap_or_default();
        let faults = self.inject_for(tool);
        if faults.iter().any(|f| f.inject == "python_exception") {
            return Ok(self.python_fault(tool));
        }
        let inject = faults.iter().find(|f| f.inject == "false_positive" || f.inject == "miss").map(|f| f.inject.clone());
        let wanted_view = args.get("view").and_then(Value::as_str).map(str::to_string);
        let mut best: Option<(String, Detection, f64)> = None;
        let views = self.latest_views.clone();
        for id in &views {
            let Some(meta) = self.observations.get(id) else { continue };
            if wanted_view.as_deref().is_some_and(|v| v != meta.view && v != id) {
                continue;
            }
            let Some(frame) = self.frame(id) else { continue };
            let mut timers = self.world.timers;
            let hits = self.detector.detect(&frame, &query, inject.as_deref(), &mut timers);
            self.world.timers = timers;
            let hits = match hits {
                Ok(h) => h,
                Err(e) => return Ok(self.python_failure(tool, &e)),
            };
            for d in hits {
                let rank = d.score * (d.area_px as f64).sqrt();
                if best.as_ref().is_none_or(|(_, _, r)| rank > *r) {
                    best = Some((id.clone(), d, rank));
                }
            }
        }
        let Some((obs_id, det, _)) = best else {
            let fb = Feedback::ok(tool).with("found", false).with("query", query.clone());
            return Ok(fb);
        };
        let frame = self.frame(&obs_id).expect("frame was just read");
        let meta = self.observations.get(&obs_id).cloned().expect("observation exists");
        let anchor_px = match det.anchor {
            Some([u, v]) => [(u.max(0.0) as u32).min(frame.width - 1), (v.max(0.0) as u32).min(frame.height - 1)],
            None => anchor(det.bbox_px, frame.width, frame.height),
        };
        let mut timers = self.world.timers;
        let stats = self.detector.depth_stats(&frame, anchor_px[0], anchor_px[1], self.cfg.stop.depth_patch_px, 0.0, self.seed, &mut timers);
        self.world.timers = timers;
        let stats = match stats {
            Ok(s) => s,
            Err(e) => return Ok(self.python_failure(tool, &e)),
        };
        let camera = Camera::from_sim(&self.cfg.sim)?;
        let depth_ok = stats.valid > 0 && stats.median < self.cfg.sim.depth_max_m - 1e-3;
        let projected = depth_ok.then(|| {
            let p = camera.pixel_to_world(anchor_px[0] as f64, anchor_px[1] as f64, stats.median, meta.camera_pose);
            [p.x, p.y]
        });
        let bbox_2d = to_normalized(det.bbox_px, frame.width, frame.height);
        let mut grounding = Grounding {
            query: query.clone(),
            observation_id: obs_id.clone(),
            view: meta.view.clone(),
            box_px: det.bbox_px,
            bbox_2d,
            anchor_px,
            score: det.score,
            depth_m: depth_ok.then_some(stats.median),
            projected_xy: projected,
            entity_id: None,
            step: self.steps,
        };
        if let Some(xy) = projected {
            self.pending_entities.push(EntityObservation {
                category: query.clone(),
                aliases: self.task.aliases.clone(),
                position: xy,
                confidence: det.score,
                observation_id: obs_id.clone(),
            });
        }
        self.last_grounding = Some(grounding.clone());
        self.consolidate_graph()?;
        if let Some(g) = &self.last_grounding {
            grounding.entity_id = g.entity_id.clone();
        }
        if let (Some(xy), true) = (projected, self.switches.memory) {
            self.working.set_target(TargetHypothesis {
                entity_id: grounding.entity_id.clone().unwrap_or_default(),
                category: query.clone(),
                position: xy,
                confidence: det.score,
                observation_id: Some(obs_id.clone()),
                step: self.steps,
            });
        }
        self.record.box_px = Some(det.bbox_px);
        let mut fb = Feedback::ok(tool)
            .with("found", true)
            .with("query", query)
            .with("observation_id", obs_id.clone())
            .with("view", meta.view)
            .with("score", det.score)
            .with("box_px", json!(det.bbox_px))
            .with("bbox_2d", json!(bbox_2d))
            .with("anchor_px", json!(anchor_px))
            .with("depth_m", json!(grounding.depth_m))
            .with("depth_std_m", stats.std)
            .with("projected_xy", json!(projected))
            .with("entity_id", json!(grounding.entity_id))
            .evidence(obs_id);
        if projected.is_none() {
            fb = fb.with("note", "no depth return at the box anchor; no position hypothesis");
        }
        Ok(fb)
    }

    /// query_depth: median and std of the patch at a box anchor (or pixel) of a view.
    pub fn query_depth(&mut self, args: &Value) -> Result<Feedback, HarnessError> {
        let tool = "query_depth";
        let faults = self.inject_for(tool);
        if faults.iter().any(|f| f.inject == "python_exception") {
            return Ok(self.python_fault(tool));
        }
        let obs_id = args
            .get("observation_id")
            .and_then(Value::as_str)
            .map(str::to_string)
            .or_else(|| self.last_grounding.as_ref().map(|g| g.observation_id.clone()));
        let Some(obs_id) = obs_id else {
            return Ok(Feedback::failed(tool, "no_observation", "no observation to measure"));
        };
        let Some(frame) = self.frame(&obs_id) else {
            return Ok(Feedback::failed(tool, "frame_evicted", format!("{obs_id} is no longer in memory; observe again")));
        };
        if faults.iter().any(|f| f.inject == "depth_unavailable") {
            return Ok(Feedback::failed(tool, "depth_unavailable", "the depth sensor returned no data (injected)"));
        }
        let noise = faults.iter().find(|f| f.inject == "depth_noise").map(|f| f.magnitude.unwrap_or(1.0)).unwrap_or(0.0);
        let px = pixel_arg(args, &frame, self.last_grounding.as_ref());
        let mut timers = self.world.timers;
        let stats = self.detector.depth_stats(&frame, px[0], px[1], self.cfg.stop.depth_patch_px, noise, self.seed + self.steps as u64, &mut timers);
        self.world.timers = timers;
        match stats {
            Ok(s) => Ok(depth_feedback(tool, &obs_id, px, s, self.cfg.stop.depth_std_max_m)),
            Err(e) => Ok(self.python_failure(tool, &e)),
        }
    }

    /// A Python exception as `failed` feedback with its traceback, recorded in reflection.
    pub fn python_failure(&mut self, tool: &str, e: &crate::python::PyToolError) -> Feedback {
        let fb = Feedback::failed(tool, "python_exception", e.message.clone()).with("traceback", e.traceback.clone());
        self.record_failure(FailureKind::ToolFailed, fb.to_json(), None, &format!("{tool}: {}", e.message));
        fb
    }

    /// Injected fault: really raise inside the embedded interpreter, so the traceback is real.
    pub fn python_fault(&mut self, tool: &str) -> Feedback {
        match crate::python::raise_injected_fault(tool) {
            Err(e) => self.python_failure(tool, &e),
            Ok(()) => Feedback::failed(tool, "python_exception", "fault hook did not raise"),
        }
    }
}

fn pixel_arg(args: &Value, frame: &crate::state::Frame, g: Option<&Grounding>) -> [u32; 2] {
    if let Some(b) = args.get("bbox_2d").and_then(|b| serde_json::from_value::<[f64; 4]>(b.clone()).ok()) {
        return anchor(to_pixels(b, frame.width, frame.height), frame.width, frame.height);
    }
    if let Some(p) = args.get("pixel").and_then(|b| serde_json::from_value::<[u32; 2]>(b.clone()).ok()) {
        return [p[0].min(frame.width.saturating_sub(1)), p[1].min(frame.height.saturating_sub(1))];
    }
    g.map(|g| g.anchor_px).unwrap_or([frame.width / 2, frame.height / 2])
}

pub fn depth_feedback(tool: &str, obs_id: &str, px: [u32; 2], s: DepthStats, std_max: f64) -> Feedback {
    Feedback::ok(tool)
        .with("observation_id", obs_id.to_string())
        .with("pixel", json!(px))
        .with("median_m", s.median)
        .with("std_m", s.std)
        .with("valid", s.valid)
        .with("reliable", s.valid > 0 && s.std <= std_max)
        .evidence(obs_id.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalized_boxes_round_trip_through_pixels() {
        let px = to_pixels([350.0, 200.0, 600.0, 800.0], 640, 480);
        assert_eq!(px, [224.0, 96.0, 384.0, 384.0]);
        assert_eq!(to_normalized(px, 640, 480), [350.0, 200.0, 600.0, 800.0]);
    }

    #[test]
    fn anchors_are_box_centres_clamped_to_the_image() {
        assert_eq!(anchor([10.0, 20.0, 30.0, 60.0], 640, 480), [20, 40]);
        assert_eq!(anchor([630.0, 470.0, 900.0, 900.0], 640, 480), [639, 479]);
    }
}
