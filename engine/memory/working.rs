//! Working memory: the short-term context of the next decision (paper §3.1.3). Every
//! collection here is bounded by `MemoryConfig`, never by trajectory length.

use std::collections::VecDeque;

use serde::Serialize;

use crate::state::{MemoryConfig, Pose2};

/// One panoramic (or four-view) capture: its observation ids in view order.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PanoramaRecord {
    pub observation_ids: Vec<String>,
    pub pose: Pose2,
    pub step: u32,
}

/// What the agent currently believes the target is and where.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TargetHypothesis {
    pub entity_id: String,
    pub category: String,
    pub position: [f64; 2],
    /// In [0, 1].
    pub confidence: f64,
    /// The observation that grounded it, if any.
    pub observation_id: Option<String>,
    pub step: u32,
}

/// A tool's feedback as recorded in events.jsonl.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FeedbackRecord {
    pub tool: String,
    pub step: u32,
    pub feedback: serde_json::Value,
}

#[derive(Debug, Clone, Serialize)]
pub struct WorkingMemory {
    #[serde(skip)]
    config: MemoryConfig,
    current_observation_id: Option<String>,
    panoramas: VecDeque<PanoramaRecord>,
    target: Option<TargetHypothesis>,
    feedback: VecDeque<FeedbackRecord>,
}

impl WorkingMemory {
    pub fn new(config: &MemoryConfig) -> Self {
        Self {
            config: config.clone(),
            current_observation_id: None,
            panoramas: VecDeque::with_capacity(config.panorama_history),
            target: None,
            feedback: VecDeque::with_capacity(config.feedback_history),
        }
    }

    pub fn set_current_observation(&mut self, observation_id: &str) {
        self.current_observation_id = Some(observation_id.to_string());
    }

    pub fn current_observation(&self) -> Option<&str> {
        self.current_observation_id.as_deref()
    }

    /// Keeps the newest `panorama_history` captures; the oldest falls out.
    pub fn push_panorama(&mut self, record: PanoramaRecord) {
        push_bounded(&mut self.panoramas, record, self.config.panorama_history);
    }

    /// Oldest first.
    pub fn panoramas(&self) -> impl Iterator<Item = &PanoramaRecord> {
        self.panoramas.iter()
    }

    pub fn set_target(&mut self, target: TargetHypothesis) {
        self.target = Some(target);
    }

    pub fn clear_target(&mut self) {
        self.target = None;
    }

    pub fn target(&self) -> Option<&TargetHypothesis> {
        self.target.as_ref()
    }

    /// Keeps the newest `feedback_history` tool feedbacks.
    pub fn push_feedback(&mut self, tool: &str, step: u32, feedback: serde_json::Value) {
        let record = FeedbackRecord {
            tool: tool.to_string(),
            step,
            feedback,
        };
        push_bounded(&mut self.feedback, record, self.config.feedback_history);
    }

    /// Oldest first.
    pub fn feedback(&self) -> impl Iterator<Item = &FeedbackRecord> {
        self.feedback.iter()
    }

    pub fn last_feedback(&self) -> Option<&FeedbackRecord> {
        self.feedback.back()
    }

    pub fn snapshot(&self) -> Result<serde_json::Value, serde_json::Error> {
        serde_json::to_value(self)
    }
}

fn push_bounded<T>(q: &mut VecDeque<T>, item: T, cap: usize) {
    if cap == 0 {
        return;
    }
    while q.len() >= cap {
        q.pop_front();
    }
    q.push_back(item);
}
