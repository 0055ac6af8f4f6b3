//! The observations of an episode: metadata of every view for the whole episode, the most
//! recent frames in memory, which views are the current ones, and the MLLM's forward-view
//! history.

use std::collections::{BTreeMap, VecDeque};
use std::sync::Arc;

use super::history::HistoryStore;
use crate::state::{Frame, Pose2};

/// Metadata of an observation kept for the whole episode (frames are kept only for the
/// most recent ones).
#[derive(Debug, Clone, serde::Serialize)]
pub struct ObservationMeta {
    pub id: String,
    pub view: String,
    pub camera_pose: Pose2,
    pub agent_pose: Pose2,
    pub step: u32,
    pub frame_file: Option<String>,
}

/// Frames kept in memory for perception; older ones are dropped (their JPEGs stay on disk).
const FRAME_CACHE: usize = 48;

#[derive(Default)]
pub struct Views {
    meta: BTreeMap<String, ObservationMeta>,
    /// Recent frames by observation id; navigation views hold a slot without a frame (only
    /// their reduced depth was rendered, and it went into the map).
    frames: VecDeque<(String, Option<Arc<Frame>>)>,
    latest: Vec<String>,
    latest_pose: Option<Pose2>,
    /// Where the latest views' labels are relative to: the agent's pose when the set began
    /// (a novel set may end facing another way).
    latest_reference: Option<Pose2>,
    history: Option<HistoryStore>,
}

impl Views {
    pub fn meta(&self, id: &str) -> Option<&ObservationMeta> {
        self.meta.get(id)
    }

    pub fn contains(&self, id: &str) -> bool {
        self.meta.contains_key(id)
    }

    pub fn all(&self) -> impl Iterator<Item = &ObservationMeta> {
        self.meta.values()
    }

    pub fn frame(&self, id: &str) -> Option<Arc<Frame>> {
        self.frames
            .iter()
            .rev()
            .find(|(fid, _)| fid == id)
            .and_then(|(_, f)| f.clone())
    }

    /// The views of the last observe, forward first.
    pub fn latest(&self) -> &[String] {
        &self.latest
    }

    pub fn latest_pose(&self) -> Option<Pose2> {
        self.latest_pose
    }

    pub fn latest_reference(&self) -> Option<Pose2> {
        self.latest_reference
    }

    pub fn history(&self) -> Option<&HistoryStore> {
        self.history.as_ref()
    }

    pub(super) fn history_mut(&mut self) -> Option<&mut HistoryStore> {
        self.history.as_mut()
    }

    pub(super) fn keep_history(&mut self, store: HistoryStore) {
        self.history = Some(store);
    }

    pub(super) fn insert(&mut self, meta: ObservationMeta, frame: Option<Arc<Frame>>) {
        let id = meta.id.clone();
        self.meta.insert(id.clone(), meta);
        self.frames.push_back((id, frame));
        while self.frames.len() > FRAME_CACHE {
            self.frames.pop_front();
        }
    }

    pub(super) fn set_latest(&mut self, ids: Vec<String>, pose: Pose2, reference: Pose2) {
        self.latest = ids;
        self.latest_pose = Some(pose);
        self.latest_reference = Some(reference);
    }
}

/// Same place and heading, within what one action cannot produce.
pub fn same_pose(a: Pose2, b: Pose2) -> bool {
    let dyaw = crate::state::normalize_angle(a.yaw_rad - b.yaw_rad).abs();
    a.dist_to(b.xy()) < 0.05 && dyaw < 1f64.to_radians()
}
