//! The `world:` section: rooms, doors, walls and objects that `python_tools/world.py` builds.
//! Positions are `[x, y]` metres on the floor plane; angles are degrees (this is the YAML edge).

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Everything the pybullet test world is built from: rooms, doors and objects, or a scene
/// mesh (`mesh`) such as an MP3D or HM3D scan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct WorldSpec {
    #[serde(default)]
    pub wall: WallSpec,
    /// Axis-aligned rectangles; an edge shared by two rooms becomes one wall. Required
    /// unless the world is a `mesh`.
    #[serde(default)]
    pub rooms: Vec<RoomSpec>,
    /// Openings in the wall between two rooms.
    #[serde(default)]
    pub doors: Vec<DoorSpec>,
    #[serde(default)]
    pub objects: Vec<ObjectSpec>,
    /// What box and cylinder objects look like: themselves (`primitives`), or a textured
    /// model of their category from the furniture library sized to their extents
    /// (`library`; a category the library lacks stays a primitive).
    #[serde(default, skip_serializing_if = "Furniture::is_primitives")]
    pub furniture: Furniture,
    /// A scene mesh that is the whole world (instead of rooms, doors and objects).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mesh: Option<MeshSpec>,
    /// Floor heights of a house with more than one storey, lowest first; absent: one
    /// storey with its floor at z = 0. Rooms, objects and stairs name theirs by index.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub storeys: Vec<StoreySpec>,
    /// Staircases, each from its `storey` up to the next.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub stairs: Vec<StairSpec>,
}

impl WorldSpec {
    /// Floor height of storey `index` (z = 0 for the single storey of a world without
    /// `storeys`), metres; `None` past the last storey.
    pub fn storey_z(&self, index: usize) -> Option<f64> {
        match (self.storeys.get(index), index) {
            (Some(s), _) => Some(s.z),
            (None, 0) if self.storeys.is_empty() => Some(0.0),
            _ => None,
        }
    }

    /// The storey whose floor is at height `z` (within a millimetre).
    pub fn storey_at(&self, z: f64) -> Option<usize> {
        if self.storeys.is_empty() {
            return (z.abs() < 1e-3).then_some(0);
        }
        self.storeys.iter().position(|s| (s.z - z).abs() < 1e-3)
    }

    /// Whether the house has more than one storey.
    pub fn is_multi_storey(&self) -> bool {
        self.storeys.len() > 1
    }
}

/// One storey of a house: the height of its floor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StoreySpec {
    /// Height of the walkable floor above the lowest storey's, metres (the first is 0).
    pub z: f64,
}

/// Plan shape of a staircase.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum StairShape {
    /// One flight.
    #[default]
    Straight,
    /// Two flights at a right angle with a square landing between them.
    L,
}

/// Which way an L-shaped staircase turns at its landing, seen climbing.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum StairTurn {
    #[default]
    Left,
    Right,
}

/// A staircase from `storey` up to `storey + 1`: `steps` equal risers of
/// (rise of the storeys) / `steps` each, treads `tread` deep and `width` wide, climbing
/// along `yaw` from the front edge of its first step centred at `at`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StairSpec {
    /// The storey its foot stands on.
    #[serde(default)]
    pub storey: usize,
    #[serde(default)]
    pub shape: StairShape,
    /// Centre of the first step's front edge `[x, y]`, metres.
    pub at: [f64; 2],
    /// Direction of climb, degrees CCW from +x (axis-aligned: 0, 90, 180 or 270).
    #[serde(default)]
    pub yaw: f64,
    /// Metres.
    pub width: f64,
    /// Number of risers (the last one lands on the upper storey's floor).
    pub steps: u32,
    /// Depth of one tread, metres.
    pub tread: f64,
    /// L shape: risers before the landing (the rest climb after the turn).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub landing_after: Option<u32>,
    /// L shape: the side the second flight turns to.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub turn: Option<StairTurn>,
}

/// How the test world draws box and cylinder objects.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Furniture {
    /// Coloured boxes and cylinders (small unit worlds).
    #[default]
    Primitives,
    /// Real furniture models (python_tools/furniture: the Debian package
    /// sweethome3d-furniture, indexed at set-up), chosen by the scenario seed.
    Library,
}

impl Furniture {
    fn is_primitives(&self) -> bool {
        *self == Furniture::Primitives
    }
}

/// Up axis of a mesh file's coordinates.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum MeshUp {
    /// glTF's convention and habitat's frame (HM3D's `.basis.glb`).
    #[default]
    Y,
    /// Z up, as MP3D's and Gibson's meshes are stored (habitat rotates them to y up).
    Z,
}

/// A scene mesh loaded as visual and collision geometry; free space is sliced from it at the
/// agent's height. Coordinates of the scenario (start, goal, labels) are in our frame: z up,
/// the floor plane x/y, metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MeshSpec {
    /// `.glb`, `.gltf`, `.obj` or `.ply`; a relative path is relative to the scenario file.
    pub file: String,
    #[serde(default)]
    pub up: MeshUp,
    /// Height of the episode's floor in the mesh's z-up frame, metres (habitat: the y of the
    /// start position). The world is lowered by it so that its floor is at z = 0.
    #[serde(default)]
    pub floor: f64,
    /// Objects of the scene the detector knows (from the episode file's goals).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub labels: Vec<MeshLabel>,
}

/// One object of a scene mesh: its triangles become a body the detector reports as
/// `category`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MeshLabel {
    pub category: String,
    /// The dataset's object id.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub id: Option<String>,
    /// Extra names this object also answers to.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub aliases: Vec<String>,
    /// Centre on the floor plane `[x, y]`, metres.
    pub at: [f64; 2],
    /// Height of the centre above the floor, metres.
    #[serde(default)]
    pub z: f64,
    /// Half extents `[hx, hy, hz]`, metres; when absent the mesh node holding the centre
    /// (if object-sized) or a 0.35 m box around it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub half_extents: Option<[f64; 3]>,
    /// Positions `[x, y]` the object is seen from (ground truth for the ObjectNav
    /// protocols, which measure the distance to these).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub view_points: Vec<[f64; 2]>,
    /// Height of each view point's floor above the episode's floor, metres, one per entry
    /// of `view_points`; absent when all are on the episode's floor (a multi-floor scan's
    /// view points from another storey keep theirs).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub view_points_z: Vec<f64>,
}

impl MeshLabel {
    /// Whether this object answers to `name` (its category or one of its aliases).
    pub fn answers_to(&self, name: &str) -> bool {
        self.category == name || self.aliases.iter().any(|a| a == name)
    }
}

/// Wall geometry and colour shared by all rooms.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct WallSpec {
    /// Metres.
    pub height: f64,
    /// Metres.
    pub thickness: f64,
    /// RGB in 0..1.
    pub color: [f64; 3],
}

impl Default for WallSpec {
    fn default() -> Self {
        Self {
            height: 2.5,
            thickness: 0.1,
            color: [0.85, 0.85, 0.8],
        }
    }
}

/// One axis-aligned room.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RoomSpec {
    /// Unique name; doors refer to rooms by it.
    pub name: String,
    /// Room type, e.g. `living_room`, `kitchen` (what a planner may reason about).
    #[serde(rename = "type")]
    pub room_type: String,
    /// Lower-left corner `[x, y]`, metres.
    pub min: [f64; 2],
    /// Upper-right corner `[x, y]`, metres.
    pub max: [f64; 2],
    /// Index into `world.storeys` (0, the ground floor, when absent).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub storey: usize,
}

impl RoomSpec {
    /// Whether `p` lies strictly inside the room (walls excluded).
    pub fn contains(&self, p: [f64; 2]) -> bool {
        p[0] > self.min[0] && p[0] < self.max[0] && p[1] > self.min[1] && p[1] < self.max[1]
    }
}

/// An opening of `width` metres centred at `at` in the wall shared by two rooms.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DoorSpec {
    /// Names of the two rooms the door connects.
    pub between: [String; 2],
    /// Centre of the opening `[x, y]`, metres; must lie on the shared edge.
    pub at: [f64; 2],
    /// Metres.
    pub width: f64,
}

/// Primitive shapes the test world can build without a mesh.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Shape {
    /// Needs `size: [sx, sy, sz]` (full extents, metres).
    Box,
    /// Needs `radius` and `height` (metres).
    Cylinder,
}

/// One object; `category` is what detectors and tasks refer to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ObjectSpec {
    pub category: String,
    /// Required unless `mesh` is given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shape: Option<Shape>,
    /// Box full extents `[sx, sy, sz]`, metres.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub size: Option<[f64; 3]>,
    /// Cylinder radius, metres.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// Cylinder height, metres.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height: Option<f64>,
    /// A URDF from pybullet_data, e.g. `table/table.urdf`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mesh: Option<String>,
    /// A furniture library model by its catalog id (`harnessvln doctor` lists where the
    /// index is; python_tools/furniture), sized to `size` when given, else the catalog's
    /// dimensions times `scale`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub model: Option<String>,
    /// Centre on the floor plane `[x, y]`, metres.
    pub at: [f64; 2],
    /// Degrees, CCW from +x.
    #[serde(default)]
    pub yaw: f64,
    /// Uniform scale for meshes (and primitives).
    #[serde(default = "one")]
    pub scale: f64,
    /// RGB in 0..1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub color: Option<[f64; 3]>,
    /// Extra names this object also answers to (e.g. `armchair` for a `chair`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub aliases: Vec<String>,
    /// Index into `world.storeys` of the floor it stands on (0 when absent).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub storey: usize,
}

fn one() -> f64 {
    1.0
}

fn is_zero(v: &usize) -> bool {
    *v == 0
}

impl ObjectSpec {
    /// Whether this object answers to `name` (its category or one of its aliases).
    pub fn answers_to(&self, name: &str) -> bool {
        self.category == name || self.aliases.iter().any(|a| a == name)
    }
}
