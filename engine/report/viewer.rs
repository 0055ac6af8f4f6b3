//! The episode viewer: one self-contained HTML file per run folder (`viewer.html`)
//! with every image embedded, so it can be mailed or archived and opened offline.

use std::collections::BTreeMap;
use std::io::Cursor;
use std::path::{Path, PathBuf};

use base64::Engine;
use serde_json::{Value, json};

use super::ReportError;
use super::decision_facts::{BoxFact, DecisionFacts, decision_facts};
use super::html::{escape, json_for_script};
use super::run_folder::{read_events, read_json_opt, resolve_inside};
use crate::limits::REPORT_FRAME_BYTES;
use crate::record::DecisionLine;
use crate::record::untrusted::{UntrustedError, inside, read_image, read_regular, write_replacing};
use crate::record::{MAP_FILE, MAP_IMAGE, MAX_FLOOR_MAPS, floor_map_image};

const CSS: &str = include_str!("viewer.css");
const JS: &str = include_str!("viewer.js");
/// Dashboards are embedded as JPEG: PNGs of 500 decisions would make a page of
/// hundreds of megabytes, and this quality keeps the panel text readable.
const DASHBOARD_JPEG_QUALITY: u8 = 85;

/// Write `<run_dir>/viewer.html` and return its path.
pub fn write_episode_viewer(run_dir: &Path) -> Result<PathBuf, ReportError> {
    let page = build_page(run_dir)?;
    let out = run_dir.join("viewer.html");
    write_replacing(&out, page.as_bytes()).map_err(|cause| ReportError::Untrusted {
        what: "episode viewer",
        cause,
    })?;
    Ok(out)
}

fn build_page(run_dir: &Path) -> Result<String, ReportError> {
    let events_path = run_dir.join("events.jsonl");
    let (events, mut notes) = read_events(&events_path)?;
    let run = read_json_opt(&run_dir.join("run.json"), "run.json")?;
    let metrics = read_json_opt(&run_dir.join("metrics.json"), "metrics.json")?;
    if run.is_none() {
        notes.push("run.json is missing".into());
    }
    if metrics.is_none() {
        notes.push("metrics.json is missing (the episode did not finish?)".into());
    }
    if events.is_empty() {
        notes.push("events.jsonl has no decisions".into());
    }
    let mut images: BTreeMap<String, String> = BTreeMap::new();
    let mut frames = FrameIndex::default();
    let mut steps = Vec::with_capacity(events.len());
    for (i, ev) in events.into_iter().enumerate() {
        let decision = ev
            .get("decision")
            .and_then(Value::as_u64)
            .unwrap_or(i as u64);
        // A line that is not a decision line (an older or foreign log) is shown without views.
        let facts = match serde_json::from_value::<DecisionLine>(ev.clone()) {
            Ok(line) => decision_facts(&line),
            Err(e) => {
                notes.push(format!("events.jsonl decision {decision}: not a decision line ({e}); shown without its views"));
                DecisionFacts::default()
            }
        };
        let (views, view) = frames.views(run_dir, i, &facts, &mut images, &mut notes);
        let frame_key = views
            .get(view)
            .and_then(|v| v.get("key"))
            .and_then(Value::as_str)
            .map(str::to_string);
        let dash_rel = format!("dashboard/step-{decision:04}.png");
        let dash_key = if std::fs::symlink_metadata(run_dir.join(&dash_rel)).is_ok() {
            embed(run_dir, &dash_rel, true, &mut images, &mut notes)
        } else {
            None
        };
        steps.push(json!({"event": ev, "views": views, "view": view, "frame_key": frame_key, "dashboard_key": dash_key}));
    }
    // An eval episode runs in a temporary folder, so its run id names that folder: the
    // episode id is what the reader knows it by.
    let title = metrics
        .as_ref()
        .and_then(|m| m.get("episode_id"))
        .and_then(Value::as_str)
        .or_else(|| {
            run.as_ref()
                .and_then(|r| r.get("run_id"))
                .and_then(Value::as_str)
        })
        .map(str::to_string)
        .unwrap_or_else(|| {
            run_dir
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default()
        });
    let map = map_layer(run_dir, &mut images, &mut notes);
    let data = json!({"run": run, "metrics": metrics, "notes": notes, "steps": steps,
                      "title": title, "map": map});
    let json_err = |cause| ReportError::Json {
        what: "viewer data",
        path: run_dir.to_path_buf(),
        cause,
    };
    let data_json = json_for_script(&data).map_err(json_err)?;
    let images_json = json_for_script(&images).map_err(json_err)?;
    Ok(format!(
        concat!(
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n",
            "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; style-src 'unsafe-inline'; script-src 'sha256-{js_hash}'\">\n",
            "<title>HarnessVLN episode {title}</title>\n<style>{css}</style></head>\n<body>\n",
            "<script type=\"application/json\" id=\"viewer-data\">{data}</script>\n",
            "<script type=\"application/json\" id=\"viewer-images\">{images}</script>\n",
            "<div id=\"app\"></div>\n<p class=\"credits\">{credits}</p>\n<script>{js}</script>\n</body></html>\n"
        ),
        credits = escape(super::page::CREDITS),
        title = escape(&title),
        css = CSS,
        data = data_json,
        images = images_json,
        js = JS,
        js_hash = script_hash(JS),
    ))
}

/// The frames of the observations a decision shows, and the boxes found on each of them
/// so far: a box belongs to the frame it was found on, whichever decision shows it.
#[derive(Default)]
struct FrameIndex {
    /// Observation id -> (step index, box) for every box found up to now.
    boxes: BTreeMap<String, Vec<(usize, BoxFact)>>,
    /// The views of the last decision that took observations (a move shows them on).
    last_views: Vec<String>,
    /// Frame size in pixels by relative path, to place pixel boxes.
    sizes: BTreeMap<String, Option<(u32, u32)>>,
}

fn stem(rel: &str) -> Option<String> {
    Path::new(rel)
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
}

impl FrameIndex {
    fn frame_rel(run_dir: &Path, id: &str, named: Option<&str>) -> Option<String> {
        let conventional = format!("frames/{id}.jpg");
        // Whatever is there (a symlink, a FIFO...) is taken, for `embed` to refuse with a note.
        if resolve_inside(run_dir, &conventional)
            .is_some_and(|p| std::fs::symlink_metadata(p).is_ok())
        {
            return Some(conventional);
        }
        named
            .filter(|rel| stem(rel).as_deref() == Some(id))
            .map(str::to_string)
    }

    fn size(&mut self, run_dir: &Path, rel: &str) -> Option<(u32, u32)> {
        *self.sizes.entry(rel.to_string()).or_insert_with(|| {
            let bytes = read_image(run_dir, rel).ok()?.0;
            image::ImageReader::new(Cursor::new(bytes))
                .with_guessed_format()
                .ok()?
                .into_dimensions()
                .ok()
        })
    }

    /// The views of step `i` as JSON (`{id, key, boxes: [{kind, label, step, frac}]}`) and
    /// the one to show first: the frame a box was found on at this step, else the frame of
    /// the latest box, else the frame the line names.
    fn views(
        &mut self,
        run_dir: &Path,
        i: usize,
        facts: &DecisionFacts,
        images: &mut BTreeMap<String, String>,
        notes: &mut Vec<String>,
    ) -> (Vec<Value>, usize) {
        for b in &facts.boxes {
            self.boxes
                .entry(b.observation_id.clone())
                .or_default()
                .push((i, b.clone()));
        }
        let ids: Vec<String> = if !facts.observation_ids.is_empty() {
            facts.observation_ids.clone()
        } else if !self.last_views.is_empty() {
            self.last_views.clone()
        } else {
            facts.frame.as_deref().and_then(stem).into_iter().collect()
        };
        self.last_views = ids.clone();
        let named = facts.frame.as_deref();
        let mut out = Vec::with_capacity(ids.len());
        let mut latest_box: Option<(usize, usize)> = None;
        for (k, id) in ids.iter().enumerate() {
            let rel = Self::frame_rel(run_dir, id, named);
            let key = rel
                .as_deref()
                .and_then(|r| embed(run_dir, r, false, images, notes));
            let size = rel.as_deref().and_then(|r| self.size(run_dir, r));
            let mut boxes = Vec::new();
            for (step, b) in self.boxes.get(id).into_iter().flatten() {
                let frac = match (b.px, b.norm, size) {
                    (Some(p), _, Some((w, h))) => {
                        let (w, h) = (f64::from(w), f64::from(h));
                        [p[0] / w, p[1] / h, p[2] / w, p[3] / h]
                    }
                    (_, Some(n), _) => n.map(|c| c / 1000.0),
                    _ => continue,
                };
                if latest_box.is_none_or(|(s, _)| *step >= s) {
                    latest_box = Some((*step, k));
                }
                boxes.push(json!({"kind": b.kind, "label": b.label, "step": step,
                    "frac": frac.map(|c| c.clamp(0.0, 1.0))}));
            }
            out.push(json!({"id": id, "key": key, "boxes": boxes}));
        }
        let named_index = named
            .and_then(stem)
            .and_then(|s| ids.iter().position(|id| *id == s));
        let view = latest_box.map(|(_, k)| k).or(named_index).unwrap_or(0);
        (out, view)
    }
}

/// CSP hash of the viewer script: only that exact script may run, so even a
/// hypothetical escaping bug could not execute a script smuggled in through data.
fn script_hash(js: &str) -> String {
    use sha2::Digest;
    base64::engine::general_purpose::STANDARD.encode(sha2::Sha256::digest(js.as_bytes()))
}

/// Embed one image file as a data URL under `rel`; a missing or unreadable file
/// becomes a note in the page instead of failing the whole viewer.
fn embed(
    run_dir: &Path,
    rel: &str,
    reencode: bool,
    images: &mut BTreeMap<String, String>,
    notes: &mut Vec<String>,
) -> Option<String> {
    if images.contains_key(rel) {
        return Some(rel.to_string());
    }
    let url = if reencode {
        dashboard_as_jpeg(run_dir, rel)
    } else {
        data_url(run_dir, rel)
    };
    match url {
        Ok(url) => {
            images.insert(rel.to_string(), url);
            Some(rel.to_string())
        }
        Err(e) => {
            notes.push(format!("image {rel} not embedded: {e}"));
            None
        }
    }
}

/// The recorded occupancy map (map.json, map.png) the trajectory is drawn on: where the
/// image lies in the world, or null when the run has none (an older run) or it is unusable
/// (said in a note). The image is always `map.png`, whatever map.json names. A run over
/// several floors also lists each floor's map (`floors`, images `map-floor-N.png` by the
/// number, never by a name the file gives); an unusable entry is left out with a note.
fn map_layer(
    run_dir: &Path,
    images: &mut BTreeMap<String, String>,
    notes: &mut Vec<String>,
) -> Value {
    let meta = match read_json_opt(&run_dir.join(MAP_FILE), "map.json") {
        Ok(Some(m)) => m,
        Ok(None) => return Value::Null,
        Err(e) => {
            notes.push(format!("map.json not used: {e}"));
            return Value::Null;
        }
    };
    let Some(place) = map_placement(&meta) else {
        notes.push(
            "map.json not used: it needs min_xy_m [x, y], cell_m in (0, 10] and width, height in 1..=16384"
                .into(),
        );
        return Value::Null;
    };
    let Some(key) = embed(run_dir, MAP_IMAGE, false, images, notes) else {
        return Value::Null;
    };
    let mut layer = place;
    layer["key"] = json!(key);
    let listed = meta.get("floors").and_then(Value::as_array);
    let mut floors = Vec::new();
    for (i, entry) in listed.into_iter().flatten().enumerate() {
        let number = entry
            .get("number")
            .and_then(Value::as_u64)
            .filter(|n| (*n as usize) < MAX_FLOOR_MAPS);
        let z_m = entry
            .get("z_m")
            .and_then(Value::as_f64)
            .filter(|z| z.is_finite() && z.abs() < 1e4);
        let (Some(number), Some(z_m), Some(mut floor)) = (number, z_m, map_placement(entry)) else {
            notes.push(format!(
                "map.json floors[{i}] not used: it needs number below {MAX_FLOOR_MAPS}, z_m and the map's placement"
            ));
            continue;
        };
        let Some(key) = embed(
            run_dir,
            &floor_map_image(number as usize),
            false,
            images,
            notes,
        ) else {
            continue;
        };
        floor["key"] = json!(key);
        floor["number"] = json!(number);
        floor["z_m"] = json!(z_m);
        floors.push(floor);
    }
    if !floors.is_empty() {
        layer["floors"] = Value::Array(floors);
        layer["floor"] = meta.get("floor").and_then(Value::as_u64).into();
    }
    layer
}

/// Where a map image lies: `{x_m, y_m, width_m, height_m}` from `min_xy_m`, `cell_m`,
/// `width` and `height`, each bounded; None when one is missing or out of range.
fn map_placement(meta: &Value) -> Option<Value> {
    let num = |v: &Value| v.as_f64().filter(|x| x.is_finite() && x.abs() < 1e6);
    let cells = |key: &str| {
        meta.get(key)
            .and_then(Value::as_u64)
            .filter(|n| (1..=16_384).contains(n))
    };
    let corner = meta.get("min_xy_m").and_then(Value::as_array);
    let at = corner
        .filter(|c| c.len() == 2)
        .and_then(|c| Some([num(&c[0])?, num(&c[1])?]))?;
    let cell_m = meta
        .get("cell_m")
        .and_then(num)
        .filter(|c| *c > 0.0 && *c <= 10.0)?;
    let (w, h) = (cells("width")?, cells("height")?);
    Some(json!({"x_m": at[0], "y_m": at[1],
                "width_m": w as f64 * cell_m, "height_m": h as f64 * cell_m}))
}

fn untrusted(what: &'static str) -> impl FnOnce(UntrustedError) -> ReportError {
    move |cause| ReportError::Untrusted { what, cause }
}

fn data_url(run_dir: &Path, rel: &str) -> Result<String, ReportError> {
    let (bytes, mime) = read_image(run_dir, rel).map_err(untrusted("frame"))?;
    Ok(format!(
        "data:{mime};base64,{}",
        base64::engine::general_purpose::STANDARD.encode(bytes)
    ))
}

fn dashboard_as_jpeg(run_dir: &Path, rel: &str) -> Result<String, ReportError> {
    let path = run_dir.join(rel);
    let img_err = |cause| ReportError::Image {
        what: "dashboard",
        path: path.clone(),
        cause,
    };
    let bytes = inside(run_dir, rel)
        .and_then(|p| read_regular(&p, REPORT_FRAME_BYTES))
        .map_err(untrusted("dashboard"))?;
    let img = image::load_from_memory(&bytes).map_err(img_err)?.to_rgb8();
    let mut buf = Cursor::new(Vec::new());
    image::codecs::jpeg::JpegEncoder::new_with_quality(&mut buf, DASHBOARD_JPEG_QUALITY)
        .encode_image(&img)
        .map_err(img_err)?;
    Ok(format!(
        "data:image/jpeg;base64,{}",
        base64::engine::general_purpose::STANDARD.encode(buf.into_inner())
    ))
}
