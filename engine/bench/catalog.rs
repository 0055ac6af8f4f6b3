//! Furniture by room type with realistic sizes, and the category vocabulary the generator draws
//! targets from. The vocabulary (canonical names, aliases, look-alikes) is read from
//! `python_tools/vocabulary.json`, the file the Python detector matches with, so detector
//! matching and ground truth agree by construction.

use std::collections::BTreeMap;
use std::sync::LazyLock;

use serde::Deserialize;

/// How an item sits in its room.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Place {
    /// Back against a wall; `along` is the extent parallel to the wall, `depth` away from it.
    Wall,
    /// In a corner (small round items).
    Corner,
    /// Free-standing, away from walls.
    Free,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Body {
    /// Box: extent along the wall, extent away from it, height (metres).
    Box {
        along: f64,
        depth: f64,
        height: f64,
    },
    Cylinder {
        radius: f64,
        height: f64,
    },
    /// pybullet_data URDF with its footprint at scale 1 (along x, along y).
    Mesh {
        path: &'static str,
        scale: f64,
        sx: f64,
        sy: f64,
    },
}

#[derive(Debug, Clone, Copy)]
pub struct Item {
    pub category: &'static str,
    pub body: Body,
    pub place: Place,
    pub color: [f64; 3],
    /// Probability that the room gets this item.
    pub p: f64,
}

const fn bx(
    category: &'static str,
    along: f64,
    depth: f64,
    height: f64,
    place: Place,
    color: [f64; 3],
    p: f64,
) -> Item {
    Item {
        category,
        body: Body::Box {
            along,
            depth,
            height,
        },
        place,
        color,
        p,
    }
}

const fn cyl(
    category: &'static str,
    radius: f64,
    height: f64,
    place: Place,
    color: [f64; 3],
    p: f64,
) -> Item {
    Item {
        category,
        body: Body::Cylinder { radius, height },
        place,
        color,
        p,
    }
}

// pybullet_data's table.urdf top is 1.5 x 1.0 m at 0.6 m height.
const fn table(scale: f64, p: f64) -> Item {
    Item {
        category: "table",
        body: Body::Mesh {
            path: "table/table.urdf",
            scale,
            sx: 1.5,
            sy: 1.0,
        },
        place: Place::Free,
        color: [0.55, 0.38, 0.22],
        p,
    }
}

const WOOD: [f64; 3] = [0.55, 0.36, 0.2];
const WHITE: [f64; 3] = [0.92, 0.92, 0.9];
const GREEN: [f64; 3] = [0.15, 0.55, 0.2];
const DARK: [f64; 3] = [0.08, 0.08, 0.1];

pub const LIVING_ROOM: &[Item] = &[
    bx("sofa", 2.0, 0.9, 0.85, Place::Wall, [0.35, 0.4, 0.55], 1.0),
    bx("tv", 1.2, 0.3, 1.05, Place::Wall, DARK, 0.9),
    bx(
        "armchair",
        0.85,
        0.85,
        0.95,
        Place::Free,
        [0.6, 0.25, 0.2],
        0.8,
    ),
    table(0.6, 0.6),
    cyl("plant", 0.2, 0.9, Place::Corner, GREEN, 0.8),
    cyl("lamp", 0.15, 1.6, Place::Corner, [0.9, 0.85, 0.6], 0.5),
    bx("shelf", 1.0, 0.35, 1.8, Place::Wall, WOOD, 0.5),
];

pub const KITCHEN: &[Item] = &[
    bx(
        "counter",
        2.0,
        0.6,
        0.9,
        Place::Wall,
        [0.75, 0.72, 0.68],
        1.0,
    ),
    bx("refrigerator", 0.75, 0.7, 1.8, Place::Wall, WHITE, 1.0),
    bx("sink", 0.6, 0.5, 0.9, Place::Wall, [0.8, 0.82, 0.85], 0.7),
    table(0.8, 0.8),
    bx("chair", 0.45, 0.45, 0.9, Place::Free, [0.5, 0.3, 0.15], 0.9),
    cyl("stool", 0.18, 0.7, Place::Free, [0.3, 0.3, 0.32], 0.5),
    bx("cabinet", 1.0, 0.45, 1.9, Place::Wall, [0.6, 0.5, 0.4], 0.5),
    cyl("plant", 0.18, 0.7, Place::Corner, GREEN, 0.4),
];

pub const BEDROOM: &[Item] = &[
    bx("bed", 1.4, 2.0, 0.55, Place::Wall, [0.75, 0.7, 0.85], 1.0),
    bx("cabinet", 1.2, 0.6, 2.0, Place::Wall, WOOD, 0.9),
    bx(
        "mirror",
        0.6,
        0.06,
        1.6,
        Place::Wall,
        [0.75, 0.85, 0.9],
        0.4,
    ),
    cyl("lamp", 0.14, 1.4, Place::Corner, [0.95, 0.9, 0.7], 0.6),
    bx("chair", 0.45, 0.45, 0.9, Place::Free, [0.3, 0.5, 0.6], 0.4),
    cyl("plant", 0.2, 0.9, Place::Corner, GREEN, 0.4),
    bx("tv", 1.0, 0.3, 1.0, Place::Wall, DARK, 0.3),
];

pub const BATHROOM: &[Item] = &[
    bx("toilet", 0.4, 0.65, 0.75, Place::Wall, WHITE, 1.0),
    bx("sink", 0.6, 0.45, 0.85, Place::Wall, [0.85, 0.88, 0.9], 1.0),
    bx(
        "bathtub",
        1.7,
        0.75,
        0.55,
        Place::Wall,
        [0.95, 0.95, 0.97],
        0.6,
    ),
    bx(
        "mirror",
        0.6,
        0.06,
        1.6,
        Place::Wall,
        [0.75, 0.85, 0.9],
        0.3,
    ),
    cyl("plant", 0.15, 0.6, Place::Corner, GREEN, 0.3),
];

pub const OFFICE: &[Item] = &[
    bx("desk", 1.4, 0.7, 0.75, Place::Wall, WOOD, 1.0),
    bx("chair", 0.5, 0.5, 1.0, Place::Free, [0.15, 0.15, 0.2], 1.0),
    bx("shelf", 1.0, 0.35, 1.9, Place::Wall, WOOD, 0.8),
    bx("cabinet", 0.8, 0.5, 1.2, Place::Wall, [0.5, 0.5, 0.55], 0.5),
    cyl("plant", 0.2, 0.9, Place::Corner, GREEN, 0.6),
    cyl("lamp", 0.15, 1.6, Place::Corner, [0.9, 0.85, 0.6], 0.5),
    bx(
        "armchair",
        0.85,
        0.85,
        0.95,
        Place::Free,
        [0.4, 0.45, 0.3],
        0.3,
    ),
];

pub const HALLWAY: &[Item] = &[
    cyl("plant", 0.2, 0.9, Place::Corner, GREEN, 0.8),
    bx("shelf", 0.9, 0.3, 1.8, Place::Wall, WOOD, 0.5),
    cyl("lamp", 0.15, 1.6, Place::Corner, [0.9, 0.85, 0.6], 0.5),
    cyl("stool", 0.18, 0.5, Place::Corner, [0.45, 0.3, 0.2], 0.3),
];

pub fn items_for(room_type: &str) -> &'static [Item] {
    match room_type {
        "living_room" => LIVING_ROOM,
        "kitchen" => KITCHEN,
        "bedroom" => BEDROOM,
        "bathroom" => BATHROOM,
        "office" => OFFICE,
        _ => HALLWAY,
    }
}

/// `python_tools/vocabulary.json`: the one vocabulary the Python detector matches with and the
/// generator draws targets from.
const VOCABULARY_JSON: &str = include_str!("../../python_tools/vocabulary.json");

#[derive(Debug, Deserialize)]
struct Vocabulary {
    #[serde(borrow)]
    lookalikes: BTreeMap<&'static str, Vec<&'static str>>,
    #[serde(borrow)]
    objectnav_categories: Vec<&'static str>,
    #[serde(borrow)]
    open_vocabulary: Vec<(&'static str, &'static str)>,
    #[serde(borrow)]
    landmarks: Vec<&'static str>,
}

// The file is compiled in, so it cannot be missing; its shape is checked by a unit test.
static VOCABULARY: LazyLock<Vocabulary> = LazyLock::new(|| {
    serde_json::from_str(VOCABULARY_JSON).expect("python_tools/vocabulary.json is malformed")
});

/// HM3D-v2 ObjectNav's six fixed goal categories.
pub fn objectnav_categories() -> &'static [&'static str] {
    &VOCABULARY.objectnav_categories
}

/// Open-vocabulary names: (name the task uses, canonical category it refers to), in the order
/// the generator draws them. Each name is an alias of its category or the category itself.
pub fn open_vocabulary() -> &'static [(&'static str, &'static str)] {
    &VOCABULARY.open_vocabulary
}

/// The names a route instruction refers to a landmark by (whole words), for the offline
/// planner's instruction parser.
pub fn landmark_names() -> &'static [&'static str] {
    &VOCABULARY.landmarks
}

/// Different things a detector confuses with `category` (they never match it).
pub fn lookalikes(category: &str) -> &'static [&'static str] {
    VOCABULARY
        .lookalikes
        .get(category)
        .map(Vec::as_slice)
        .unwrap_or(&[])
}

/// A colour word for instructions ("the green plant").
pub fn colour_word(rgb: [f64; 3]) -> &'static str {
    const NAMED: &[(&str, [f64; 3])] = &[
        ("white", [0.92, 0.92, 0.9]),
        ("black", [0.1, 0.1, 0.1]),
        ("grey", [0.5, 0.5, 0.5]),
        ("light grey", [0.78, 0.78, 0.8]),
        ("beige", [0.76, 0.7, 0.6]),
        ("brown", [0.55, 0.35, 0.18]),
        ("green", [0.15, 0.55, 0.2]),
        ("blue", [0.3, 0.4, 0.65]),
        ("red", [0.65, 0.2, 0.18]),
        ("yellow", [0.9, 0.85, 0.5]),
        ("purple", [0.7, 0.6, 0.85]),
    ];
    let d = |c: [f64; 3]| (0..3).map(|k| (c[k] - rgb[k]).powi(2)).sum::<f64>();
    NAMED
        .iter()
        .min_by(|a, b| d(a.1).total_cmp(&d(b.1)))
        .map(|n| n.0)
        .unwrap_or("grey")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_objectnav_category_is_furnished_somewhere() {
        let all: Vec<&[Item]> = vec![LIVING_ROOM, KITCHEN, BEDROOM, BATHROOM, OFFICE, HALLWAY];
        for cat in objectnav_categories() {
            assert!(
                all.iter()
                    .any(|items| items.iter().any(|i| i.category == *cat)),
                "{cat}"
            );
        }
        for (_, canon) in open_vocabulary() {
            assert!(
                all.iter()
                    .any(|items| items.iter().any(|i| i.category == *canon)),
                "{canon}"
            );
        }
        assert_eq!(colour_word([0.1, 0.6, 0.2]), "green");
        assert_eq!(colour_word([0.75, 0.72, 0.68]), "beige");
    }

    /// The generator's tables are the shared file's, read from disk now (not only the copy
    /// compiled in), and every open-vocabulary name is an alias in the table the Python
    /// detector matches with, so a task's target is detectable under its name.
    #[test]
    fn vocabulary_is_the_shared_file_and_self_consistent() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/python_tools/vocabulary.json");
        let on_disk: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(path).expect("read vocabulary.json"))
                .expect("parse vocabulary.json");
        assert_eq!(
            on_disk["objectnav_categories"],
            serde_json::json!(objectnav_categories())
        );
        let pairs: Vec<[&str; 2]> = open_vocabulary().iter().map(|(n, c)| [*n, *c]).collect();
        assert_eq!(on_disk["open_vocabulary"], serde_json::json!(pairs));
        assert_eq!(on_disk["landmarks"], serde_json::json!(landmark_names()));
        for (key, list) in on_disk["lookalikes"].as_object().expect("lookalikes") {
            assert_eq!(serde_json::json!(lookalikes(key)), *list, "{key}");
        }
        assert_eq!(lookalikes("chair"), ["armchair", "stool", "sofa"]);
        assert!(lookalikes("no such thing").is_empty());
        for (name, canon) in open_vocabulary() {
            let aliases = on_disk["aliases"][canon]
                .as_array()
                .cloned()
                .unwrap_or_default();
            assert!(
                name == canon || aliases.contains(&serde_json::json!(name)),
                "open-vocabulary name `{name}` is not an alias of `{canon}`"
            );
            assert!(
                !lookalikes(canon).contains(canon),
                "`{canon}` is its own look-alike"
            );
        }
    }
}
