//! Forward-view history for the MLLM planner (paper: forward views every two environment
//! steps, subsampled to fit the 50-image budget with the current views). Frames are kept
//! as downscaled JPEG data URLs, and the store thins itself so a long episode holds a
//! bounded number of them: when full, every other entry is dropped and the sampling
//! interval doubles, which keeps the whole episode covered at a coarser rate.

use std::collections::BTreeMap;

use crate::jpeg::{ImageError, jpeg_data_url};
use crate::planner::select_history;
use crate::state::{ContextConfig, Frame};

/// One stored history view.
#[derive(Debug, Clone, PartialEq)]
pub struct HistoryImage {
    pub observation_id: String,
    pub data_url: String,
}

#[derive(Debug, Clone)]
pub struct HistoryStore {
    frames: BTreeMap<u32, HistoryImage>,
    /// Current sampling interval in env steps (starts at the config's, doubles on thinning).
    interval: u32,
    base_interval: u32,
    capacity: usize,
    max_side_px: u32,
    last_step: Option<u32>,
}

impl HistoryStore {
    /// Keeps at most twice the image budget so `select_history` still has a choice.
    pub fn new(cfg: &ContextConfig) -> Self {
        let interval = cfg.history_interval_steps.max(1);
        Self {
            frames: BTreeMap::new(),
            interval,
            base_interval: interval,
            capacity: cfg.max_images.saturating_mul(2).max(2),
            max_side_px: cfg.image_max_side_px,
            last_step: None,
        }
    }

    /// Whether a forward view taken at `step` would be stored (`interval` steps have passed
    /// since the last stored one).
    pub fn wants(&self, step: u32) -> bool {
        self.last_step
            .is_none_or(|last| step >= last.saturating_add(self.interval))
    }

    /// Offer a forward view taken at `step`; stored only if it is `wants`ed and not the same
    /// image as one already stored.
    pub fn offer(
        &mut self,
        step: u32,
        observation_id: &str,
        frame: &Frame,
    ) -> Result<bool, ImageError> {
        if !self.wants(step) {
            return Ok(false);
        }
        let data_url = jpeg_data_url(&frame.rgb, frame.width, frame.height, self.max_side_px)?;
        // The world is static: back at a pose and heading already stored (a walk turning to
        // where a look began), the view is the same image; it is not stored twice.
        if self.frames.values().any(|f| f.data_url == data_url) {
            return Ok(false);
        }
        self.frames.insert(
            step,
            HistoryImage {
                observation_id: observation_id.to_string(),
                data_url,
            },
        );
        self.last_step = Some(step);
        if self.frames.len() > self.capacity {
            self.thin();
        }
        Ok(true)
    }

    /// Drop every other stored view (keeping the newest) and double the interval.
    fn thin(&mut self) {
        let n = self.frames.len();
        let keep: BTreeMap<u32, HistoryImage> = std::mem::take(&mut self.frames)
            .into_iter()
            .enumerate()
            .filter(|(i, _)| (n - 1 - i).is_multiple_of(2))
            .map(|(_, kv)| kv)
            .collect();
        self.frames = keep;
        self.interval = self.interval.saturating_mul(2);
    }

    /// History views strictly before `current_step`, at most `cap`, oldest first.
    pub fn select(&self, current_step: u32, cap: usize) -> Vec<(u32, HistoryImage)> {
        select_history(&self.frames, current_step, self.base_interval, cap)
    }

    pub fn len(&self) -> usize {
        self.frames.len()
    }

    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }

    pub fn interval(&self) -> u32 {
        self.interval
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A uniform frame of grey `level`.
    fn frame(level: u8) -> Frame {
        Frame {
            width: 8,
            height: 6,
            rgb: vec![level; 8 * 6 * 3],
            depth_m: vec![1.0; 48],
            seg: vec![-1; 48],
        }
    }

    #[test]
    fn samples_every_interval_and_stays_bounded() {
        let cfg = ContextConfig {
            max_images: 5,
            ..ContextConfig::default()
        };
        let mut store = HistoryStore::new(&cfg);
        let mut stored = 0;
        for step in 0..1000 {
            let f = frame((step * 16 % 256) as u8);
            if store
                .offer(step, &format!("ob-{step}"), &f)
                .expect("encode")
            {
                stored += 1;
            }
            assert!(
                store.len() <= 10,
                "store grew to {} at step {step}",
                store.len()
            );
        }
        assert!(stored > 10, "thinning must not stop sampling");
        // The first sample was every 2 steps; after thinning the interval grew.
        assert!(store.interval() > 2);
        let picked = store.select(1000, 4);
        assert_eq!(picked.len(), 4);
        assert!(picked.windows(2).all(|w| w[0].0 < w[1].0), "oldest first");
        assert!(picked.iter().all(|(s, _)| *s < 1000));
    }

    #[test]
    fn second_view_within_interval_is_skipped() {
        let mut store = HistoryStore::new(&ContextConfig::default());
        assert!(store.offer(10, "a", &frame(0)).expect("encode"));
        assert!(!store.offer(11, "b", &frame(64)).expect("encode"));
        assert!(store.offer(12, "c", &frame(128)).expect("encode"));
        assert!(
            store.select(12, 10).iter().all(|(s, _)| *s == 10),
            "strictly before the current step"
        );
    }

    #[test]
    fn the_same_image_again_is_not_stored_twice() {
        let mut store = HistoryStore::new(&ContextConfig::default());
        assert!(store.offer(0, "a", &frame(50)).expect("encode"));
        assert!(store.offer(2, "b", &frame(150)).expect("encode"));
        // Back where "a" was taken, facing the same way: the same picture.
        assert!(!store.offer(4, "c", &frame(50)).expect("encode"));
        assert_eq!(store.len(), 2);
        assert!(store.offer(5, "d", &frame(250)).expect("encode"));
    }
}
