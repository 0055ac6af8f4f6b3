//! The plan prompt's map image, from the agent's own map (never the scene): rendered by
//! `report::render_planner_map`, registered by the harness as an observation (`ob-` id,
//! `maps/<id>.png`, hash in events), with a caption that lists every id it labels.

use std::io::Cursor;

use serde::Serialize;

use super::dashboard_frame::nav_map_view;
use crate::harness::{Harness, HarnessError};
use crate::report::{LabelKind, MapLabel, PlannerMapInput, render_planner_map};
use crate::tools::OFFERED_FRONTIERS;

/// Side of the map image, pixels: large enough for labels an MLLM reads, one image tile
/// for most providers.
pub const MAP_IMAGE_PX: u32 = 512;
/// Most places and entities labelled (the most recently seen first).
const MAX_LABELLED: usize = 12;

/// The map image as the prompt flow sees it (`h.map_image()`).
#[derive(Debug, Clone, Serialize)]
pub struct MapImageView {
    pub observation_id: String,
    pub caption: String,
    pub width: u32,
    pub height: u32,
    pub sha256: String,
    /// The ids labelled on the map, in the caption's order.
    pub labels: Vec<String>,
}

/// The labelled points: offered frontiers under their action's id, the most recently seen
/// places and entities under theirs.
fn labels(h: &Harness) -> Vec<(MapLabel, String)> {
    let mut out = Vec::new();
    let round = |v: f64| (v * 10.0).round() / 10.0;
    let mut places: Vec<_> = h.graph().places().collect();
    places.sort_by_key(|p| std::cmp::Reverse(p.last_seen));
    for p in places.into_iter().take(MAX_LABELLED) {
        out.push((
            MapLabel {
                kind: LabelKind::Place,
                text: p.place_id.clone(),
                xy: p.position,
            },
            format!(
                "{} place ({}, {})",
                p.place_id,
                round(p.position[0]),
                round(p.position[1])
            ),
        ));
    }
    let mut entities: Vec<_> = h.graph().entities().collect();
    entities.sort_by_key(|e| std::cmp::Reverse(e.last_seen));
    for e in entities.into_iter().take(MAX_LABELLED) {
        out.push((
            MapLabel {
                kind: LabelKind::Entity,
                text: format!("{} {}", e.entity_id, e.category),
                xy: e.position,
            },
            format!(
                "{} {} ({}, {})",
                e.entity_id,
                e.category,
                round(e.position[0]),
                round(e.position[1])
            ),
        ));
    }
    for (i, f) in h.frontiers().iter().enumerate().take(OFFERED_FRONTIERS) {
        out.push((
            MapLabel {
                kind: LabelKind::Frontier,
                text: format!("frontier-{i}"),
                xy: f.xy,
            },
            format!(
                "frontier-{i} ({}, {}), action \"explore frontier-{i}\"",
                round(f.xy[0]),
                round(f.xy[1])
            ),
        ));
    }
    out
}

/// Render the map now and register it; the prompt flow puts its id in `images`.
pub fn render_map_image(h: &mut Harness) -> Result<MapImageView, HarnessError> {
    let labelled = labels(h);
    let input = PlannerMapInput {
        nav: nav_map_view(h),
        labels: labelled.iter().map(|(l, _)| l.clone()).collect(),
    };
    let map = render_planner_map(&input, MAP_IMAGE_PX);
    let mut png = Vec::new();
    map.image
        .write_to(&mut Cursor::new(&mut png), image::ImageFormat::Png)
        .map_err(std::io::Error::other)?;
    let (w, hgt) = map.image.dimensions();
    let pose = h.pose();
    let step = h.steps();
    let keys: Vec<String> = labelled.iter().map(|(_, k)| k.clone()).collect();
    let ids: Vec<String> = labelled
        .iter()
        .map(|(l, _)| l.text.split(' ').next().unwrap_or_default().to_string())
        .collect();
    let scale = if map.m_per_px > 0.0 {
        format!("1 px = {:.1} cm", map.m_per_px * 100.0)
    } else {
        "nothing mapped yet".into()
    };
    let caption = move |id: &str| {
        let mut c = format!(
            "Map of the explored area at step {step} [{id}]: top-down, north (+y) up, east (+x) right, {scale}, scale bar bottom left. \
             Light = free, dark = obstacle, grey = unexplored, blue line = your path, black arrow = you at ({:.1}, {:.1}) facing {:.0} deg. \
             Labelled: ",
            pose.x_m,
            pose.y_m,
            pose.yaw_rad.to_degrees()
        );
        c += &if keys.is_empty() {
            "nothing yet".to_string()
        } else {
            keys.join("; ")
        };
        c
    };
    let r = h.register_map_image(&png, w, hgt, caption)?;
    Ok(MapImageView {
        observation_id: r.id,
        caption: r.caption,
        width: r.width,
        height: r.height,
        sha256: r.sha256,
        labels: ids,
    })
}
