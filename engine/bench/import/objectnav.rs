//! ObjectNav episode files (habitat's ObjectNav v1, HM3D v1/v2) and HM3D-OVON: a split file
//! `{split}.json.gz` plus per-scene `content/{scene}.json.gz` beside it, each holding
//! `episodes` and `goals_by_category` keyed `"<scene basename>_<category>"`. OVON episodes add
//! `children_object_categories` (their goals count too) and a `radius` per view point.
//! The 2020 layout (habitat-challenge MP3D v1, e.g. `val_mini`) keeps each episode's goals
//! inline, in its own `goals`, and may name the category only there.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;
use serde_json::{Value, json};

use super::episode::{
    FLOOR_TOLERANCE_M, ImportedEpisode, ImportedTask, SceneResolver, default_up, mm, mm2, safe_id,
    scene_basename, scene_stem,
};
use super::error::{ImportError, Result, io};
use super::habitat::{point_from_habitat, pose_from_habitat};
use super::read::{self, Id};
use crate::scenario::{MeshLabel, MeshUp, ProtocolName};

/// An object's centre at most this high above the start's floor stands on that floor.
const OBJECT_TOP_M: f64 = 2.5;

#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct AgentState {
    pub position: [f64; 3],
    #[serde(default)]
    pub rotation: Option<[f64; 4]>,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ViewPoint {
    pub agent_state: AgentState,
    #[serde(default)]
    pub iou: Option<f64>,
    /// OVON.
    #[serde(default)]
    pub radius: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ObjectGoal {
    pub position: [f64; 3],
    /// Missing in some inline (2020) goals; the label is then numbered by the goal.
    #[serde(default)]
    pub object_id: Id,
    #[serde(default)]
    pub object_category: Option<String>,
    #[serde(default)]
    pub object_name: Option<String>,
    #[serde(default)]
    pub view_points: Vec<ViewPoint>,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ObjectnavInfo {
    #[serde(default)]
    pub geodesic_distance: Option<f64>,
    #[serde(default)]
    pub euclidean_distance: Option<f64>,
    #[serde(default)]
    pub closest_goal_object_id: Option<Id>,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ObjectnavEpisode {
    pub episode_id: Id,
    pub scene_id: String,
    pub start_position: [f64; 3],
    pub start_rotation: [f64; 4],
    /// Empty when the file leaves it out (the 2020 layout may name it only in `goals`).
    #[serde(default)]
    pub object_category: String,
    /// The 2020 layout: this episode's goals inline (later files keep them in
    /// `goals_by_category` and leave this empty).
    #[serde(default)]
    pub goals: Vec<ObjectGoal>,
    #[serde(default)]
    pub info: Option<ObjectnavInfo>,
    /// OVON: categories whose goals also count.
    #[serde(default)]
    pub children_object_categories: Option<Vec<String>>,
}

/// One file's episodes (with their index in it) and goals.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectnavFile {
    pub path: PathBuf,
    pub episodes: Vec<(usize, ObjectnavEpisode)>,
    pub goals_by_category: BTreeMap<String, Vec<ObjectGoal>>,
}

pub fn read_objectnav_file(path: &Path) -> Result<ObjectnavFile> {
    let doc = read::read_json(path)?;
    let raw = read::episodes(path, &doc)?;
    let mut episodes = Vec::with_capacity(raw.len());
    for (i, value) in raw.iter().enumerate() {
        episodes.push((i, read::episode::<ObjectnavEpisode>(path, i, value)?));
    }
    let mut goals_by_category = BTreeMap::new();
    match doc.get("goals_by_category") {
        None | Some(Value::Null) => {}
        Some(Value::Object(map)) => {
            for (key, value) in map {
                let goals: Vec<ObjectGoal> =
                    read::field(path, &format!("goals_by_category.{key}"), value)?;
                goals_by_category.insert(key.clone(), goals);
            }
        }
        Some(_) => {
            return Err(ImportError::File {
                path: path.to_path_buf(),
                field: "goals_by_category".into(),
                message: "expected an object {\"<scene>_<category>\": [goals]}".into(),
            });
        }
    }
    Ok(ObjectnavFile {
        path: path.to_path_buf(),
        episodes,
        goals_by_category,
    })
}

/// The split file and every `content/*.json.gz` beside it.
pub fn read_split(path: &Path) -> Result<Vec<ObjectnavFile>> {
    let mut files = vec![read_objectnav_file(path)?];
    let content = path.parent().unwrap_or(Path::new(".")).join("content");
    if content.is_dir() {
        let mut names: Vec<PathBuf> = std::fs::read_dir(&content)
            .map_err(io("list", &content))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                p.file_name()
                    .and_then(|n| n.to_str())
                    .is_some_and(|n| n.ends_with(".json.gz") || n.ends_with(".json"))
            })
            .collect();
        names.sort();
        for p in names {
            files.push(read_objectnav_file(&p)?);
        }
    }
    if files.iter().all(|f| f.episodes.is_empty()) {
        return Err(ImportError::File {
            path: path.to_path_buf(),
            field: "episodes".into(),
            message: format!(
                "no episodes, in it nor in {} (habitat keeps them in content/<scene>.json.gz)",
                content.display()
            ),
        });
    }
    Ok(files)
}

/// The goals of one scene: `(category, goal)` for every key of the scene.
fn scene_goals<'a>(
    scene_id: &str,
    maps: &[&'a BTreeMap<String, Vec<ObjectGoal>>],
) -> (String, Vec<(String, &'a ObjectGoal)>) {
    // habitat keys goals by the scene's file name; some tools use the stem. Take whichever
    // the file uses.
    for prefix in [scene_basename(scene_id).to_string(), scene_stem(scene_id)] {
        let start = format!("{prefix}_");
        let mut out = Vec::new();
        for map in maps {
            for (key, goals) in map.iter() {
                if let Some(category) = key.strip_prefix(&start) {
                    out.extend(goals.iter().map(|g| (category.to_string(), g)));
                }
            }
        }
        if !out.is_empty() {
            return (prefix, out);
        }
    }
    (scene_basename(scene_id).to_string(), Vec::new())
}

#[derive(Debug, Clone)]
pub struct ObjectnavRequest<'a> {
    pub episodes: &'a Path,
    pub scenes: &'a Path,
    pub up: Option<MeshUp>,
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct ObjectnavCounts {
    pub files: usize,
    pub in_files: usize,
    /// View points on another floor than the episode's start (kept, with their height).
    pub view_points_off_floor: usize,
}

pub fn import_objectnav(
    req: &ObjectnavRequest<'_>,
) -> Result<(Vec<ImportedEpisode>, ObjectnavCounts)> {
    let files = read_split(req.episodes)?;
    let split_goals = &files[0].goals_by_category;
    let mut scenes = SceneResolver::new(req.scenes)?;
    let mut counts = ObjectnavCounts {
        files: files.len(),
        ..Default::default()
    };
    let mut out = Vec::new();
    for file in &files {
        let maps = [&file.goals_by_category, split_goals];
        let maps: &[&BTreeMap<String, Vec<ObjectGoal>>] = if std::ptr::eq(maps[0], maps[1]) {
            &maps[..1]
        } else {
            &maps
        };
        for (i, e) in &file.episodes {
            counts.in_files += 1;
            let (ep, counted) = episode(&file.path, *i, e, maps, &mut scenes, req.up)?;
            counts.view_points_off_floor += counted;
            out.push(ep);
        }
    }
    Ok((out, counts))
}

fn episode(
    path: &Path,
    index: usize,
    e: &ObjectnavEpisode,
    maps: &[&BTreeMap<String, Vec<ObjectGoal>>],
    scenes: &mut SceneResolver,
    up: Option<MeshUp>,
) -> Result<(ImportedEpisode, usize)> {
    let id = e.episode_id.to_string();
    let err = |field: &str, message: String| read::episode_error(path, index, &id, field, message);
    let named = |c: &Option<String>| c.clone().filter(|c| !c.trim().is_empty());
    let target = if !e.object_category.trim().is_empty() {
        e.object_category.clone()
    } else if let Some(c) = e.goals.iter().find_map(|g| named(&g.object_category)) {
        c
    } else {
        return Err(err(
            "object_category",
            "missing field `object_category` (or empty), and no entry of the episode's `goals` names one".into(),
        ));
    };
    check_distances(e, &err)?;
    let start = pose_from_habitat(e.start_position, e.start_rotation).ok_or_else(|| {
        err(
            "start_rotation",
            format!(
                "{:?} is not a rotation quaternion [x, y, z, w]",
                e.start_rotation
            ),
        )
    })?;
    let scene_file = scenes
        .resolve(&e.scene_id)
        .map_err(|m| err("scene_id", m.to_string()))?;
    let children = e.children_object_categories.clone().unwrap_or_default();
    let wanted: Vec<&str> = std::iter::once(target.as_str())
        .chain(children.iter().map(String::as_str))
        .collect();
    let goals: Vec<(String, &ObjectGoal)> = if e.goals.is_empty() {
        let (prefix, goals) = scene_goals(&e.scene_id, maps);
        if !goals.iter().any(|(c, _)| c == &target) {
            return Err(err(
                "object_category",
                format!(
                    "no goals for `{target}`: goals_by_category has no key `{prefix}_{target}`"
                ),
            ));
        }
        goals
    } else {
        // Inline goals are all this episode's.
        e.goals.iter().map(|g| (target.clone(), g)).collect()
    };
    // One label per object of the scene; an object listed under several keys answers to all.
    let mut labels: Vec<MeshLabel> = Vec::new();
    let mut off_floor = 0usize;
    let mut on_floor_view_points = 0usize;
    let mut goal_centre_on_floor = false;
    for (k, (key_category, goal)) in goals.iter().enumerate() {
        let object_id = match goal.object_id.to_string() {
            id if id.is_empty() => format!("goal-{k}"),
            id => id,
        };
        let category = goal
            .object_category
            .clone()
            .filter(|c| !c.trim().is_empty())
            .unwrap_or_else(|| key_category.clone());
        let is_goal = wanted.contains(&key_category.as_str());
        let mut view_points = Vec::new();
        let mut view_points_z = Vec::new();
        if is_goal {
            for vp in &goal.view_points {
                let p = point_from_habitat(vp.agent_state.position);
                let dz = p[2] - start.z;
                if dz.abs() > FLOOR_TOLERANCE_M {
                    off_floor += 1;
                } else {
                    on_floor_view_points += 1;
                }
                view_points.push(mm2([p[0], p[1]]));
                // The floor's height: 0 for the start's floor, else the view point's own.
                view_points_z.push(if dz.abs() > FLOOR_TOLERANCE_M {
                    mm(dz)
                } else {
                    0.0
                });
            }
        }
        let centre = point_from_habitat(goal.position);
        if is_goal {
            let above = centre[2] - start.z;
            goal_centre_on_floor |= (-FLOOR_TOLERANCE_M..=OBJECT_TOP_M).contains(&above);
        }
        match labels
            .iter_mut()
            .find(|l| l.id.as_deref() == Some(object_id.as_str()))
        {
            Some(existing) => {
                for name in [&category, key_category] {
                    if !existing.answers_to(name) {
                        existing.aliases.push(name.clone());
                    }
                }
                existing.view_points.extend(view_points);
                existing.view_points_z.extend(view_points_z);
            }
            None => labels.push(MeshLabel {
                aliases: if key_category != &category {
                    vec![key_category.clone()]
                } else {
                    Vec::new()
                },
                category,
                id: Some(object_id),
                at: mm2([centre[0], centre[1]]),
                z: mm(centre[2] - start.z),
                half_extents: None,
                view_points,
                view_points_z,
            }),
        }
    }
    // Heights are written only for an object seen from another floor: a one-floor
    // episode's file is as before.
    for label in &mut labels {
        if label.view_points_z.iter().all(|z| *z == 0.0) {
            label.view_points_z.clear();
        }
    }
    let family = if e.children_object_categories.is_some() {
        "ovon"
    } else {
        "objectnav"
    };
    let mut meta = BTreeMap::new();
    if let Some(info) = &e.info {
        if let Some(d) = info.geodesic_distance {
            meta.insert("geodesic_m".into(), json!(mm(d)));
        }
        if let Some(d) = info.euclidean_distance {
            meta.insert("euclidean_m".into(), json!(mm(d)));
        }
        if let Some(g) = &info.closest_goal_object_id {
            meta.insert("closest_goal_object_id".into(), json!(g.to_string()));
        }
    }
    if !children.is_empty() {
        meta.insert("children_object_categories".into(), json!(children));
    }
    let scene = scene_stem(&e.scene_id);
    let description = format!(
        "{} episode {id} in {}: find a {}{}",
        if family == "ovon" {
            "HM3D-OVON"
        } else {
            "ObjectNav"
        },
        e.scene_id,
        target,
        if children.is_empty() {
            String::new()
        } else {
            format!(" (or {})", children.join(", "))
        }
    );
    let prefix_id = if family == "ovon" { "ovon" } else { "objnav" };
    Ok((
        ImportedEpisode {
            id: format!("{prefix_id}-{}-{}", safe_id(&scene), safe_id(&id)),
            source_id: id.clone(),
            family,
            scene_id: e.scene_id.clone(),
            scene_file,
            up: up.unwrap_or_else(|| default_up(&e.scene_id)),
            start,
            description,
            task: ImportedTask::Objectnav {
                target: target.clone(),
                aliases: children,
            },
            labels,
            protocols: vec![ProtocolName::ObjectnavPaper, ProtocolName::ObjectnavHabitat],
            meta,
            cross_floor: if off_floor + on_floor_view_points > 0 {
                on_floor_view_points == 0
            } else {
                !goal_centre_on_floor
            },
        },
        off_floor,
    ))
}

/// Distances and radii are lengths: a negative one is refused (file, episode, field).
fn check_distances(e: &ObjectnavEpisode, err: &impl Fn(&str, String) -> ImportError) -> Result<()> {
    let mut lengths: Vec<(String, f64)> = Vec::new();
    if let Some(info) = &e.info {
        lengths.extend(
            info.geodesic_distance
                .map(|d| ("info.geodesic_distance".into(), d)),
        );
        lengths.extend(
            info.euclidean_distance
                .map(|d| ("info.euclidean_distance".into(), d)),
        );
    }
    for (g, goal) in e.goals.iter().enumerate() {
        for (v, vp) in goal.view_points.iter().enumerate() {
            lengths.extend(
                vp.radius
                    .map(|r| (format!("goals[{g}].view_points[{v}].radius"), r)),
            );
        }
    }
    match lengths
        .into_iter()
        .find(|(_, v)| !(v.is_finite() && *v >= 0.0))
    {
        Some((field, v)) => Err(err(
            &field,
            format!("a length, must not be negative, got {v}"),
        )),
        None => Ok(()),
    }
}
