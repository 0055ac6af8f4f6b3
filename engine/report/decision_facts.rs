//! What the viewer needs from one decision line of `events.jsonl`: the observations it took,
//! the frame it names, and the boxes it drew and on which observation. The one place that
//! knows the line's layout, so a typed decision line changes only this file.

use serde_json::Value;

use crate::record::DecisionLine;

/// A box found at a decision on one observation. `px` in pixels of that frame, or
/// `norm` in the planner's 0..1000 frame coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxFact {
    pub observation_id: String,
    /// `grounding` (ground_target) or `stop` (the box a request_stop was made on).
    pub kind: &'static str,
    pub label: String,
    pub px: Option<[f64; 4]>,
    pub norm: Option<[f64; 4]>,
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct DecisionFacts {
    pub observation_ids: Vec<String>,
    /// Relative path of the frame the line names (the first of its views).
    pub frame: Option<String>,
    pub boxes: Vec<BoxFact>,
}

fn quad(v: Option<&Value>) -> Option<[f64; 4]> {
    let a = v?.as_array()?;
    let c = |i: usize| a.get(i).and_then(Value::as_f64).filter(|x| x.is_finite());
    (a.len() == 4).then_some([c(0)?, c(1)?, c(2)?, c(3)?])
}

fn text(v: Option<&Value>) -> Option<String> {
    v.and_then(Value::as_str).map(str::to_string)
}

/// The facts of one decision line; malformed measurements are simply absent.
pub fn decision_facts(line: &DecisionLine) -> DecisionFacts {
    let mut boxes = Vec::new();
    let tool = line.tool.as_deref().unwrap_or("");
    let feedback = line.feedback.as_ref();
    if tool == "ground_target"
        && let Some(m) = feedback.map(|f| &f.measurements)
        && let (Some(id), Some(px)) = (text(m.get("observation_id")), quad(m.get("box_px")))
    {
        let query = text(m.get("query")).unwrap_or_default();
        let label = match m.get("score").and_then(Value::as_f64) {
            Some(s) => format!("{query} {s:.2}"),
            None => query,
        };
        boxes.push(BoxFact {
            observation_id: id,
            kind: "grounding",
            label,
            px: Some(px),
            norm: None,
        });
    }
    if tool == "request_stop"
        && let Some(norm) = quad(line.args.as_ref().and_then(|a| a.get("bbox_2d")))
        && let Some(f) = feedback
        // The stop is judged on the observation it cites as evidence.
        && let Some(id) = f.evidence_ids.iter().find(|s| s.starts_with("ob-"))
    {
        boxes.push(BoxFact {
            observation_id: id.clone(),
            kind: "stop",
            label: format!("stop request ({})", f.status.as_str()),
            px: None,
            norm: Some(norm),
        });
    }
    DecisionFacts {
        observation_ids: line.observation_ids.clone(),
        frame: line.frame.clone(),
        boxes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    /// A decision line with the fields of `extra` set on a minimal valid line.
    fn decision_line(extra: Value) -> DecisionLine {
        let mut v = json!({"decision": 1, "step": 0, "t_s": 0.0,
            "pose": {"x_m": 0.0, "y_m": 0.0, "yaw_rad": 0.0}, "terminal": false});
        for (k, x) in extra.as_object().unwrap() {
            v[k] = x.clone();
        }
        serde_json::from_value(v).expect("a decision line")
    }

    fn feedback(tool: &str, rest: Value) -> Value {
        let mut f = json!({"tool": tool, "status": "ok", "measurements": {}, "failure": null,
            "evidence_ids": [], "steps_used": 0});
        for (k, x) in rest.as_object().unwrap() {
            f[k] = x.clone();
        }
        f
    }

    #[test]
    fn grounding_box_belongs_to_the_observation_it_was_found_on() {
        let line = decision_line(
            json!({"tool": "ground_target", "frame": "frames/ob-000030.jpg",
            "observation_ids": ["ob-000030", "ob-000031", "ob-000032", "ob-000033"],
            "feedback": feedback("ground_target", json!({"measurements": {"found": true, "query": "plant",
                "observation_id": "ob-000033", "box_px": [269.0, 236.0, 325.0, 372.0], "score": 0.913}}))}),
        );
        let f = decision_facts(&line);
        assert_eq!(f.observation_ids.len(), 4);
        assert_eq!(f.frame.as_deref(), Some("frames/ob-000030.jpg"));
        assert_eq!(
            f.boxes,
            vec![BoxFact {
                observation_id: "ob-000033".into(),
                kind: "grounding",
                label: "plant 0.91".into(),
                px: Some([269.0, 236.0, 325.0, 372.0]),
                norm: None
            }]
        );
    }

    #[test]
    fn stop_box_sits_on_the_cited_observation_and_junk_is_ignored() {
        let line = decision_line(
            json!({"tool": "request_stop", "args": {"bbox_2d": [450, 473, 852, 1000]},
            "feedback": feedback("request_stop", json!({"evidence_ids": ["ev-000001", "ob-000048"]}))}),
        );
        let f = decision_facts(&line);
        assert_eq!(f.boxes[0].observation_id, "ob-000048");
        assert_eq!(f.boxes[0].norm, Some([450.0, 473.0, 852.0, 1000.0]));
        let junk = decision_line(json!({"tool": "ground_target",
            "feedback": feedback("ground_target", json!({"measurements": {"observation_id": 3, "box_px": [1, 2]}}))}));
        assert_eq!(decision_facts(&junk), DecisionFacts::default());
    }
}
