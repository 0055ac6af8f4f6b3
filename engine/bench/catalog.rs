//! Furniture by room type with realistic sizes, and the category vocabulary the generator draws
//! targets from. Category names are those of `python_tools/vocabulary.py` (canonical names,
//! its alias and look-alike tables), so detector matching and ground truth agree.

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

/// HM3D-v2 ObjectNav's six fixed goal categories.
pub const OBJECTNAV_CATEGORIES: &[&str] = &["chair", "bed", "plant", "toilet", "tv", "sofa"];

/// Open-vocabulary names: (name the task uses, canonical category it refers to). Aliases come
/// from `vocabulary.py` ALIASES; canonical names outside the HM3D-v2 six are listed as
/// themselves.
pub const OPEN_VOCABULARY: &[(&str, &str)] = &[
    ("couch", "sofa"),
    ("loveseat", "sofa"),
    ("television", "tv"),
    ("potted plant", "plant"),
    ("house plant", "plant"),
    ("fridge", "refrigerator"),
    ("refrigerator", "refrigerator"),
    ("wardrobe", "cabinet"),
    ("cupboard", "cabinet"),
    ("bookshelf", "shelf"),
    ("washbasin", "sink"),
    ("kitchen counter", "counter"),
    ("dining table", "table"),
    ("coffee table", "table"),
    ("floor lamp", "lamp"),
    ("bar stool", "stool"),
    ("recliner", "armchair"),
    ("easy chair", "armchair"),
    ("office chair", "chair"),
    ("desk", "desk"),
    ("bathtub", "bathtub"),
    ("mirror", "mirror"),
    ("double bed", "bed"),
    ("toilet bowl", "toilet"),
];

/// `vocabulary.py` LOOKALIKES: different things a detector confuses with the key.
pub fn lookalikes(category: &str) -> &'static [&'static str] {
    match category {
        "chair" => &["armchair", "stool", "sofa"],
        "armchair" => &["chair", "sofa"],
        "sofa" => &["armchair", "bed"],
        "stool" => &["chair", "table"],
        "table" => &["desk", "counter", "stool"],
        "desk" => &["table", "counter"],
        "counter" => &["table", "cabinet"],
        "tv" => &["picture", "mirror", "window"],
        "picture" => &["tv", "mirror", "window"],
        "mirror" => &["picture", "window"],
        "bed" => &["sofa"],
        "plant" => &["vase", "lamp"],
        "cabinet" => &["shelf", "refrigerator", "counter"],
        "shelf" => &["cabinet"],
        "refrigerator" => &["cabinet"],
        "toilet" => &["sink", "bathtub"],
        "sink" => &["toilet", "bathtub"],
        "lamp" => &["plant"],
        _ => &[],
    }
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
        for cat in OBJECTNAV_CATEGORIES {
            assert!(
                all.iter()
                    .any(|items| items.iter().any(|i| i.category == *cat)),
                "{cat}"
            );
        }
        for (_, canon) in OPEN_VOCABULARY {
            assert!(
                all.iter()
                    .any(|items| items.iter().any(|i| i.category == *canon)),
                "{canon}"
            );
        }
        assert_eq!(colour_word([0.1, 0.6, 0.2]), "green");
        assert_eq!(colour_word([0.75, 0.72, 0.68]), "beige");
    }
}
