//! The harness's methods on the plan prompt's extra pictures (planner_images.rs): the map
//! image's mode and `show_map`, the recall queue, rendering bookkeeping and reading a past
//! picture back.

use std::io::Read;

use base64::Engine;
use sha2::{Digest, Sha256};

use super::core::{Harness, HarnessError};
use super::planner_images::{MAP_VIEW, Recalled, RenderedImage};
use super::views::ObservationMeta;
use crate::jpeg::jpeg_data_url;
use crate::planner::MapImageMode;
use crate::record::EventNote;

/// Rendered maps kept in memory for a recall; older ones are read back from the run folder.
const RENDERED_KEPT: usize = 8;
/// Largest saved frame read back for a recall (a run folder is not trusted blindly).
const MAX_FRAME_FILE_BYTES: u64 = 16 << 20;

impl Harness {
    pub fn map_image_mode(&self) -> MapImageMode {
        self.planner_images.mode
    }

    pub fn set_map_image_mode(&mut self, mode: MapImageMode) {
        self.planner_images.mode = mode;
    }

    /// `show_map`: the next plan prompt carries the map.
    pub fn request_map(&mut self) {
        self.planner_images.map_requested = true;
    }

    /// Whether this prompt should carry a map, consuming a pending `show_map`.
    pub fn take_map_due(&mut self) -> bool {
        let requested = std::mem::take(&mut self.planner_images.map_requested);
        match self.planner_images.mode {
            MapImageMode::Off => false,
            MapImageMode::EveryDecision => true,
            MapImageMode::OnRequest => requested,
        }
    }

    pub fn pending_recalls(&self) -> &[Recalled] {
        &self.planner_images.recalled
    }

    /// `recall`: the observation goes into the next plan prompt (once, however often asked).
    pub fn queue_recall(&mut self, r: Recalled) {
        if !self
            .planner_images
            .recalled
            .iter()
            .any(|q| q.observation_id == r.observation_id)
        {
            self.planner_images.recalled.push(r);
        }
    }

    /// The recalls for the prompt being built; they are shown once.
    pub fn take_recalls(&mut self) -> Vec<Recalled> {
        std::mem::take(&mut self.planner_images.recalled)
    }

    pub fn rendered_image(&self, id: &str) -> Option<&RenderedImage> {
        self.planner_images.rendered.iter().find(|r| r.id == id)
    }

    /// Register a rendered map (PNG bytes) as an observation: a fresh `ob-` id, evidence,
    /// `maps/<id>.png` in the run folder, an event with its hash. Returns the record.
    pub fn register_map_image(
        &mut self,
        png: &[u8],
        width: u32,
        height: u32,
        caption_of: impl FnOnce(&str) -> String,
    ) -> Result<RenderedImage, HarnessError> {
        let id = self.ids.observation();
        let sha256 = hex(&Sha256::digest(png));
        let frame_file = match &self.run_dir {
            Some(dir) => {
                let rel = format!("maps/{id}.png");
                dir.write_atomic(&rel, png)?;
                Some(rel)
            }
            None => None,
        };
        let pose = self.pose();
        self.views.insert(
            ObservationMeta {
                id: id.clone(),
                view: MAP_VIEW.into(),
                camera_pose: pose,
                agent_pose: pose,
                step: self.steps(),
                frame_file: frame_file.clone(),
            },
            None,
        );
        self.evidence.insert(id.clone());
        let rendered = RenderedImage {
            caption: caption_of(&id),
            data_url: format!(
                "data:image/png;base64,{}",
                base64::engine::general_purpose::STANDARD.encode(png)
            ),
            id: id.clone(),
            sha256: sha256.clone(),
            width,
            height,
        };
        let file = frame_file.unwrap_or_else(|| "-".into());
        self.record.note(
            EventNote::new("map_image")
                .event_id(&id)
                .detail(format!("{file} {width}x{height} sha256 {sha256}")),
        );
        self.planner_images.rendered.push_back(rendered.clone());
        while self.planner_images.rendered.len() > RENDERED_KEPT {
            self.planner_images.rendered.pop_front();
        }
        Ok(rendered)
    }

    /// Whether `id` has a picture to show again: a frame in memory, a saved frame or map
    /// file, or a map rendered this episode. Navigation views (depth only) have none.
    pub fn has_picture(&self, id: &str) -> bool {
        self.rendered_image(id).is_some()
            || self.views.frame(id).is_some()
            || self
                .views
                .meta(id)
                .is_some_and(|m| m.frame_file.is_some() && self.run_dir.is_some())
    }

    /// The picture of observation `id` as a data URL for a request (camera views fitted to
    /// `max_side_px`, maps as rendered); `None` when it has none.
    pub fn picture_data_url(
        &self,
        id: &str,
        max_side_px: u32,
    ) -> Result<Option<String>, HarnessError> {
        if let Some(r) = self.rendered_image(id) {
            return Ok(Some(r.data_url.clone()));
        }
        if let Some(f) = self.views.frame(id) {
            return Ok(Some(jpeg_data_url(&f.rgb, f.width, f.height, max_side_px)?));
        }
        let (Some(meta), Some(dir)) = (self.views.meta(id), &self.run_dir) else {
            return Ok(None);
        };
        let Some(rel) = &meta.frame_file else {
            return Ok(None);
        };
        let mut bytes = Vec::new();
        std::fs::File::open(dir.file(rel))?
            .take(MAX_FRAME_FILE_BYTES)
            .read_to_end(&mut bytes)?;
        if meta.view == MAP_VIEW {
            return Ok(Some(format!(
                "data:image/png;base64,{}",
                base64::engine::general_purpose::STANDARD.encode(&bytes)
            )));
        }
        let img = image::load_from_memory(&bytes)
            .map_err(std::io::Error::other)?
            .to_rgb8();
        let (w, h) = img.dimensions();
        Ok(Some(jpeg_data_url(img.as_raw(), w, h, max_side_px)?))
    }
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}
