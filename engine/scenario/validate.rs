//! Semantic checks that serde cannot express: geometry that must make sense, fields that
//! depend on the task kind, one trigger per fault. Each issue names the field path in the
//! same `a.b[0].c` form serde_path_to_error uses, so the loader can point at its line.

use super::bounds::{self, Range};
use super::options::{FaultSpec, PerceptionProfile, PlannerKind, PlannerSpec, ProtocolName};
use super::spec::Scenario;
use super::task::TaskKind;
use super::world::{DoorSpec, MeshSpec, ObjectSpec, RoomSpec, Shape};

/// Tool names a fault may target: the built-ins, from the one list the registry uses.
pub fn known_tools() -> impl Iterator<Item = &'static str> {
    crate::tool_api::ToolName::ALL.iter().map(|t| t.as_str())
}

/// Two coordinates closer than this are the same wall line (YAML decimals typed by hand).
pub(super) const EDGE_TOL_M: f64 = 1e-6;

/// One semantic problem: the field path and what is wrong with it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Issue {
    pub path: String,
    pub message: String,
}

/// All semantic problems of a parsed scenario, in document order; empty means valid.
pub fn check(scenario: &Scenario) -> Vec<Issue> {
    let mut c = Checker::default();
    c.document(scenario);
    c.world(scenario);
    c.agent_and_task(scenario);
    c.limits(scenario);
    c.planner(scenario);
    c.perception(scenario);
    c.faults(&scenario.faults);
    c.tools(&scenario.tools);
    c.expect(scenario);
    c.config(scenario);
    c.protocols(scenario);
    c.issues
}

/// The problems of a `--planner-config` file's values, each on its own (what the kind
/// needs is checked once the file is merged into a scenario's block).
pub fn check_planner_file(p: &PlannerSpec) -> Vec<Issue> {
    let mut c = Checker::default();
    c.planner_fields(p, "");
    c.issues
}

#[derive(Default)]
pub(super) struct Checker {
    issues: Vec<Issue>,
}

impl Checker {
    pub(super) fn issue(&mut self, path: impl Into<String>, message: impl Into<String>) {
        self.issues.push(Issue {
            path: path.into(),
            message: message.into(),
        });
    }

    /// Checks `value` lies in `range`; `unit` completes the message (`m`, `deg`, ``).
    pub(super) fn within(&mut self, path: &str, value: f64, range: Range, unit: &str) -> bool {
        let ok = range.contains(value);
        if !ok {
            let unit = if unit.is_empty() {
                String::new()
            } else {
                format!(" {unit}")
            };
            self.issue(
                path,
                format!(
                    "must lie in {}{unit}, got {}",
                    range.describe(),
                    bounds::show(value)
                ),
            );
        }
        ok
    }

    /// An integer field against a range of whole numbers.
    pub(super) fn within_count(&mut self, path: &str, value: u64, range: Range) -> bool {
        self.within(path, value as f64, range, "")
    }

    /// At most `max` entries in a list.
    pub(super) fn at_most(&mut self, path: &str, len: usize, max: usize) -> bool {
        let ok = len <= max;
        if !ok {
            self.issue(
                path,
                format!("has {len} entries; at most {max} are allowed"),
            );
        }
        ok
    }

    /// At most `max` characters.
    pub(super) fn text(&mut self, path: &str, text: &str, max: usize) {
        let chars = text.chars().count();
        if chars > max {
            self.issue(
                path,
                format!("is {chars} characters long; at most {max} are allowed"),
            );
        }
    }

    fn label(&mut self, path: &str, text: &str) {
        self.text(path, text, bounds::LABEL_CHARS_MAX);
    }

    /// A point must be finite and within the coordinate bounds.
    pub(super) fn point(&mut self, path: &str, p: [f64; 2]) -> bool {
        let ok = p.iter().all(|v| bounds::COORD_M.contains(*v));
        if !ok {
            self.issue(
                path,
                format!(
                    "coordinates must lie in {} m, got {p:?}",
                    bounds::COORD_M.describe()
                ),
            );
        }
        ok
    }

    fn color(&mut self, path: &str, rgb: [f64; 3]) {
        if rgb.iter().any(|v| !(0.0..=1.0).contains(v)) {
            self.issue(
                path,
                format!("RGB components must lie in 0..1, got {rgb:?}"),
            );
        }
    }

    fn probability(&mut self, path: &str, value: Option<f64>) {
        if let Some(v) = value
            && !(0.0..=1.0).contains(&v)
        {
            self.issue(path, format!("must be a probability in 0..1, got {v}"));
        }
    }

    fn non_empty(&mut self, path: &str, text: &str) {
        if text.trim().is_empty() {
            self.issue(path, "must not be empty");
        }
        self.label(path, text);
    }

    /// `name` (an episode id and folder name) and `description`.
    fn document(&mut self, s: &Scenario) {
        self.text("name", &s.name, bounds::NAME_CHARS_MAX);
        if s.name.chars().any(char::is_control) {
            self.issue("name", "must not contain control characters");
        }
        if let Some(d) = &s.description {
            self.text("description", d, bounds::TEXT_CHARS_MAX);
        }
    }

    /// Checks `p` lies inside some room; `what` names the thing for the message.
    fn inside_rooms(&mut self, path: &str, p: [f64; 2], rooms: &[RoomSpec], what: &str) {
        if self.point(path, p) && !rooms.is_empty() && !rooms.iter().any(|r| r.contains(p)) {
            self.issue(path, format!("{what} at {p:?} is not inside any room"));
        }
    }

    fn world(&mut self, s: &Scenario) {
        let wall = &s.world.wall;
        self.within("world.wall.height", wall.height, bounds::WALL_HEIGHT_M, "m");
        self.within(
            "world.wall.thickness",
            wall.thickness,
            bounds::WALL_THICKNESS_M,
            "m",
        );
        self.color("world.wall.color", wall.color);
        if let Some(mesh) = &s.world.mesh {
            self.mesh(mesh);
            for (key, used) in [
                ("rooms", !s.world.rooms.is_empty()),
                ("doors", !s.world.doors.is_empty()),
                ("objects", !s.world.objects.is_empty()),
                (
                    "furniture",
                    s.world.furniture != super::Furniture::Primitives,
                ),
            ] {
                if used {
                    self.issue(
                        format!("world.{key}"),
                        "a mesh world takes its geometry from world.mesh (labels name its objects)",
                    );
                }
            }
            return;
        }
        let world = &s.world;
        // Past a count limit the list is not checked item by item (pairwise checks would
        // cost the quadratic time the limit exists to prevent).
        if self.at_most("world.rooms", world.rooms.len(), bounds::ROOMS_MAX) {
            self.rooms(&world.rooms);
            self.world_extent(world);
        }
        if self.at_most("world.doors", world.doors.len(), bounds::DOORS_MAX) {
            for (i, door) in world.doors.iter().enumerate() {
                self.door(i, door, &world.rooms);
            }
        }
        self.storeys(world);
        if self.at_most("world.objects", world.objects.len(), bounds::OBJECTS_MAX) {
            for (i, object) in world.objects.iter().enumerate() {
                self.object(i, object, &world.rooms);
                self.fits_its_room(i, object, world);
            }
        }
    }

    fn mesh(&mut self, mesh: &MeshSpec) {
        self.non_empty("world.mesh.file", &mesh.file);
        let lower = mesh.file.to_lowercase();
        if !mesh.file.trim().is_empty()
            && ![".glb", ".gltf", ".obj", ".ply"]
                .iter()
                .any(|ext| lower.ends_with(ext))
        {
            self.issue(
                "world.mesh.file",
                format!(
                    "`{}`: a scene mesh is a .glb, .gltf, .obj or .ply file",
                    mesh.file
                ),
            );
        }
        if !mesh.floor.is_finite() {
            self.issue("world.mesh.floor", "must be a finite height in metres");
        }
        if !self.at_most("world.mesh.labels", mesh.labels.len(), bounds::OBJECTS_MAX) {
            return;
        }
        for (i, label) in mesh.labels.iter().enumerate() {
            let path = format!("world.mesh.labels[{i}]");
            self.non_empty(&format!("{path}.category"), &label.category);
            for (k, alias) in label.aliases.iter().enumerate() {
                self.non_empty(&format!("{path}.aliases[{k}]"), alias);
            }
            self.point(&format!("{path}.at"), label.at);
            if !label.z.is_finite() {
                self.issue(format!("{path}.z"), "must be a finite height in metres");
            }
            if let Some(half) = label.half_extents
                && half.iter().any(|v| !(v.is_finite() && *v > 0.0))
            {
                self.issue(
                    format!("{path}.half_extents"),
                    format!("must be positive metres, got {half:?}"),
                );
            }
            for (k, p) in label.view_points.iter().enumerate() {
                self.point(&format!("{path}.view_points[{k}]"), *p);
            }
        }
    }

    fn rooms(&mut self, rooms: &[RoomSpec]) {
        if rooms.is_empty() {
            self.issue(
                "world.rooms",
                "a world needs at least one room (or a scene mesh, world.mesh)",
            );
        }
        for (i, room) in rooms.iter().enumerate() {
            let path = format!("world.rooms[{i}]");
            self.non_empty(&format!("{path}.name"), &room.name);
            self.non_empty(&format!("{path}.type"), &room.room_type);
            if rooms[..i].iter().any(|other| other.name == room.name) {
                self.issue(
                    format!("{path}.name"),
                    format!("room name `{}` is used twice", room.name),
                );
            }
            let finite = self.point(&format!("{path}.min"), room.min)
                & self.point(&format!("{path}.max"), room.max);
            if finite && !(room.max[0] > room.min[0] && room.max[1] > room.min[1]) {
                self.issue(
                    format!("{path}.max"),
                    format!(
                        "must exceed min {:?} on both axes, got {:?} (degenerate room)",
                        room.min, room.max
                    ),
                );
                continue;
            }
            for other in rooms[..i].iter().filter(|o| o.storey == room.storey) {
                let dx = room.max[0].min(other.max[0]) - room.min[0].max(other.min[0]);
                let dy = room.max[1].min(other.max[1]) - room.min[1].max(other.min[1]);
                if dx > EDGE_TOL_M && dy > EDGE_TOL_M {
                    self.issue(
                        &path,
                        format!("overlaps room `{}`; rooms may only share edges", other.name),
                    );
                }
            }
        }
    }

    fn door(&mut self, i: usize, door: &DoorSpec, rooms: &[RoomSpec]) {
        let path = format!("world.doors[{i}]");
        self.within(
            &format!("{path}.width"),
            door.width,
            bounds::DOOR_WIDTH_M,
            "m",
        );
        if !self.point(&format!("{path}.at"), door.at) {
            return;
        }
        let mut found = Vec::new();
        for (k, name) in door.between.iter().enumerate() {
            match rooms.iter().find(|r| &r.name == name) {
                Some(room) => found.push(room),
                None => self.issue(
                    format!("{path}.between[{k}]"),
                    format!("no room named `{name}` in world.rooms"),
                ),
            }
        }
        let [a, b] = found[..] else { return };
        if a.name == b.name {
            self.issue(
                format!("{path}.between"),
                "a door connects two different rooms",
            );
            return;
        }
        if a.storey != b.storey {
            self.issue(
                format!("{path}.between"),
                format!(
                    "rooms `{}` (storey {}) and `{}` (storey {}) are on different storeys; stairs join storeys",
                    a.name, a.storey, b.name, b.storey
                ),
            );
            return;
        }
        match shared_edge(a, b) {
            None => self.issue(
                format!("{path}.between"),
                format!("rooms `{}` and `{}` share no wall edge", a.name, b.name),
            ),
            Some(edge) => {
                let (along, across) = if edge.vertical {
                    (door.at[1], door.at[0])
                } else {
                    (door.at[0], door.at[1])
                };
                let axis = if edge.vertical {
                    ('x', 'y')
                } else {
                    ('y', 'x')
                };
                if (across - edge.line).abs() > EDGE_TOL_M {
                    self.issue(
                        format!("{path}.at"),
                        format!(
                            "door centre {:?} is not on the wall {} = {} shared by `{}` and `{}`",
                            door.at, axis.0, edge.line, a.name, b.name
                        ),
                    );
                } else if along - door.width / 2.0 < edge.lo - EDGE_TOL_M
                    || along + door.width / 2.0 > edge.hi + EDGE_TOL_M
                {
                    self.issue(
                        format!("{path}.at"),
                        format!(
                            "an opening {} m wide at {} = {along} does not fit the shared wall segment {} in [{}, {}]",
                            door.width, axis.1, axis.1, edge.lo, edge.hi
                        ),
                    );
                }
            }
        }
    }

    fn object(&mut self, i: usize, object: &ObjectSpec, rooms: &[RoomSpec]) {
        let path = format!("world.objects[{i}]");
        self.non_empty(&format!("{path}.category"), &object.category);
        if self.at_most(
            &format!("{path}.aliases"),
            object.aliases.len(),
            bounds::ALIASES_MAX,
        ) {
            for (k, alias) in object.aliases.iter().enumerate() {
                self.non_empty(&format!("{path}.aliases[{k}]"), alias);
            }
        }
        if let Some(model) = &object.model {
            self.library_model(&path, object, model);
        } else {
            self.primitive_or_mesh(&path, object);
        }
        self.within(
            &format!("{path}.scale"),
            object.scale,
            bounds::MESH_SCALE,
            "",
        );
        self.within(&format!("{path}.yaw"), object.yaw, bounds::YAW_DEG, "deg");
        if let Some(rgb) = object.color {
            self.color(&format!("{path}.color"), rgb);
        }
        let on_storey: Vec<RoomSpec> = rooms
            .iter()
            .filter(|r| r.storey == object.storey)
            .cloned()
            .collect();
        self.inside_rooms(&format!("{path}.at"), object.at, &on_storey, "object");
    }

    /// `model: <catalog id>`: alone (no shape or mesh), optionally sized by `size`.
    fn library_model(&mut self, path: &str, object: &ObjectSpec, model: &str) {
        self.non_empty(&format!("{path}.model"), model);
        if object.shape.is_some() || object.mesh.is_some() {
            self.issue(
                format!("{path}.model"),
                "a library model is the object's shape: give model alone, not with shape or mesh",
            );
        }
        if let Some(size) = object.size {
            self.box_size(path, size);
        }
        self.forbid_size_fields(
            path,
            object,
            "a library model (use size or scale)",
            [false, true, true],
        );
    }

    fn box_size(&mut self, path: &str, size: [f64; 3]) {
        let ranges = [
            bounds::OBJECT_EXTENT_M,
            bounds::OBJECT_EXTENT_M,
            bounds::OBJECT_HEIGHT_M,
        ];
        for (k, (v, range)) in size.iter().zip(ranges).enumerate() {
            self.within(&format!("{path}.size[{k}]"), *v, range, "m");
        }
    }

    fn primitive_or_mesh(&mut self, path: &str, object: &ObjectSpec) {
        let path = path.to_string();
        match (object.shape, &object.mesh) {
            (Some(_), Some(_)) => self.issue(
                format!("{path}.mesh"),
                "give either shape or mesh, not both",
            ),
            (None, None) => self.issue(
                format!("{path}.shape"),
                "needs a shape (box or cylinder), a mesh or a library model",
            ),
            (None, Some(mesh)) => {
                self.non_empty(&format!("{path}.mesh"), mesh);
                self.forbid_size_fields(
                    &path,
                    object,
                    "a mesh object (use scale)",
                    [true, true, true],
                );
            }
            (Some(Shape::Box), None) => {
                match object.size {
                    None => self.issue(
                        format!("{path}.size"),
                        "a box needs size: [sx, sy, sz] in metres",
                    ),
                    Some(size) => self.box_size(&path, size),
                }
                self.forbid_size_fields(&path, object, "a box (use size)", [false, true, true]);
            }
            (Some(Shape::Cylinder), None) => {
                match object.radius {
                    None => self.issue(
                        format!("{path}.radius"),
                        "a cylinder needs radius in metres",
                    ),
                    Some(r) => {
                        let range = bounds::CYLINDER_RADIUS_M;
                        self.within(&format!("{path}.radius"), r, range, "m");
                    }
                }
                match object.height {
                    None => self.issue(
                        format!("{path}.height"),
                        "a cylinder needs height in metres",
                    ),
                    Some(h) => {
                        self.within(&format!("{path}.height"), h, bounds::OBJECT_HEIGHT_M, "m");
                    }
                }
                self.forbid_size_fields(
                    &path,
                    object,
                    "a cylinder (use radius and height)",
                    [true, false, false],
                );
            }
        }
    }

    /// Size fields that do not apply to a shape would be silently ignored; reject them.
    fn forbid_size_fields(
        &mut self,
        path: &str,
        object: &ObjectSpec,
        what: &str,
        forbid: [bool; 3],
    ) {
        let present = [
            object.size.is_some(),
            object.radius.is_some(),
            object.height.is_some(),
        ];
        for (k, name) in ["size", "radius", "height"].iter().enumerate() {
            if forbid[k] && present[k] {
                self.issue(
                    format!("{path}.{name}"),
                    format!("does not apply to {what}"),
                );
            }
        }
    }

    fn agent_and_task(&mut self, s: &Scenario) {
        let start_rooms = self.rooms_at_height("agent.start.z", &s.world, s.agent.start.z);
        let rooms = &start_rooms;
        self.inside_rooms("agent.start.at", s.agent.start.at, rooms, "the start");
        self.start_is_clear(s);
        self.within("agent.start.yaw", s.agent.start.yaw, bounds::YAW_DEG, "deg");
        let task = &s.task;
        let kind = task.kind.as_str();
        let wants_target = matches!(task.kind, TaskKind::Objectnav | TaskKind::Combined);
        let wants_route = matches!(task.kind, TaskKind::Instruction | TaskKind::Combined);
        match (&task.target, wants_target) {
            (None, true) => self.issue(
                "task.target",
                format!("task kind {kind} needs a target category"),
            ),
            (Some(_), false) => self.issue(
                "task.target",
                "applies to kinds objectnav and combined; use combined",
            ),
            (Some(target), true) => {
                self.non_empty("task.target", target);
                if !target.trim().is_empty()
                    && s.goal_objects().is_empty()
                    && s.goal_labels().is_empty()
                {
                    let list = if s.world.mesh.is_some() {
                        "world.mesh.labels"
                    } else {
                        "world.objects"
                    };
                    self.issue(
                        "task.target",
                        format!("no object in {list} answers to `{target}` (category or aliases), so success cannot be measured"),
                    );
                }
            }
            (None, false) => {}
        }
        if !task.aliases.is_empty() && !wants_target {
            self.issue(
                "task.aliases",
                "applies only with a target (objectnav, combined)",
            );
        }
        if self.at_most("task.aliases", task.aliases.len(), bounds::ALIASES_MAX) {
            for (k, alias) in task.aliases.iter().enumerate() {
                self.non_empty(&format!("task.aliases[{k}]"), alias);
            }
        }
        match (&task.instruction, wants_route) {
            (None, true) => self.issue(
                "task.instruction",
                format!("task kind {kind} needs an instruction"),
            ),
            (Some(_), false) => self.issue(
                "task.instruction",
                "applies to kinds instruction and combined",
            ),
            (Some(text), true) => {
                if text.trim().is_empty() {
                    self.issue("task.instruction", "must not be empty");
                }
                self.text("task.instruction", text, bounds::TEXT_CHARS_MAX);
            }
            (None, false) => {}
        }
        match (task.goal, wants_route) {
            (None, true) => {
                self.issue("task.goal", format!("task kind {kind} needs a goal [x, y]"))
            }
            (Some(_), false) => {
                self.issue("task.goal", "applies to kinds instruction and combined")
            }
            (Some(goal), true) => {
                let z = task.goal_z.unwrap_or(s.agent.start.z);
                let goal_rooms = self.rooms_at_height("task.goal_z", &s.world, z);
                self.inside_rooms("task.goal", goal, &goal_rooms, "the goal")
            }
            (None, false) => {}
        }
        if task.goal_z.is_some() && task.goal.is_none() {
            self.issue("task.goal_z", "is the height of task.goal, which is absent");
        }
        if let Some(route) = &task.reference_path {
            if route.len() < 2 {
                self.issue(
                    "task.reference_path",
                    "needs at least two points [[x, y], ...]",
                );
            }
            if self.at_most(
                "task.reference_path",
                route.len(),
                bounds::REFERENCE_POINTS_MAX,
            ) {
                for (i, p) in route.iter().enumerate() {
                    self.point(&format!("task.reference_path[{i}]"), *p);
                }
            }
        }
        match (&task.reference_path, &task.reference_path_z) {
            (Some(route), Some(z)) if z.len() != route.len() => self.issue(
                "task.reference_path_z",
                format!(
                    "needs one height per task.reference_path point ({}), got {}",
                    route.len(),
                    z.len()
                ),
            ),
            (None, Some(_)) => self.issue(
                "task.reference_path_z",
                "is the heights of task.reference_path, which is absent",
            ),
            (_, Some(z)) => {
                if let Some(i) = z.iter().position(|h| !h.is_finite()) {
                    self.issue(
                        format!("task.reference_path_z[{i}]"),
                        "must be a finite height in metres",
                    );
                }
            }
            _ => {}
        }
    }

    fn limits(&mut self, s: &Scenario) {
        if let Some(n) = s.limits.max_steps {
            self.within_count("limits.max_steps", n.into(), bounds::STEPS);
        }
        if let Some(d) = s.limits.success_distance {
            self.within(
                "limits.success_distance",
                d,
                bounds::SUCCESS_DISTANCE_M,
                "m",
            );
        }
    }

    fn planner(&mut self, s: &Scenario) {
        let p = &s.planner;
        if p.kind == PlannerKind::Replay && p.from.is_none() {
            self.issue(
                "planner.from",
                "the replay planner needs `from`: a transcripts.jsonl or run folder",
            );
        }
        if p.kind == PlannerKind::Llm && p.model.is_none() {
            self.issue("planner.model", "the llm planner needs a model name");
        }
        self.planner_fields(p, "planner.");
    }

    /// The checks of each planner field on its own, for a scenario's block (`prefix`
    /// `planner.`) and a `--planner-config` file (no prefix).
    fn planner_fields(&mut self, p: &PlannerSpec, prefix: &str) {
        if let Some(var) = &p.api_key_env
            && !is_env_var_name(var)
        {
            // Keys must come from the environment only; a value that is not a variable name
            // is most likely a pasted key, which must never land in a recorded scenario.
            self.issue(
                format!("{prefix}api_key_env"),
                "must be the NAME of an environment variable (A-Z, 0-9, _), not a key",
            );
        }
        if let Some(url) = &p.base_url
            && !(url.starts_with("http://") || url.starts_with("https://"))
        {
            self.issue(
                format!("{prefix}base_url"),
                format!("must start with http:// or https://, got `{url}`"),
            );
        }
        // Every number, the roles' too, against bounds::PLANNER.
        self.planner_numbers(p, prefix);
        for (name, value) in [
            ("base_url", &p.base_url),
            ("model", &p.model),
            ("api_key_env", &p.api_key_env),
            ("from", &p.from),
            ("script", &p.script),
        ] {
            if let Some(v) = value {
                self.label(&format!("{prefix}{name}"), v);
            }
        }
        for (role, r) in p.roles.iter() {
            let at = format!("{prefix}roles.{role}.");
            if let Some(m) = &r.model {
                self.label(&format!("{at}model"), m);
                if m.trim().is_empty() {
                    self.issue(format!("{at}model"), "must not be empty");
                }
            }
        }
    }

    fn perception(&mut self, s: &Scenario) {
        let p = &s.perception;
        self.probability("perception.miss_rate", p.miss_rate);
        self.probability("perception.false_positive_rate", p.false_positive_rate);
        self.probability("perception.lookalike_rate", p.lookalike_rate);
        self.probability("perception.occlusion_miss", p.occlusion_miss);
        if let Some(noise) = p.depth_noise_m {
            self.within(
                "perception.depth_noise_m",
                noise,
                bounds::DEPTH_NOISE_M,
                "m",
            );
        }
        if p.profile == PerceptionProfile::Clean {
            let rates = [
                ("miss_rate", p.miss_rate.is_some()),
                ("false_positive_rate", p.false_positive_rate.is_some()),
                ("lookalike_rate", p.lookalike_rate.is_some()),
                ("occlusion_miss", p.occlusion_miss.is_some()),
                ("depth_noise_m", p.depth_noise_m.is_some()),
            ];
            for (name, _) in rates.iter().filter(|(_, set)| *set) {
                self.issue(
                    format!("perception.{name}"),
                    "applies to profile noisy; the clean profile has no noise",
                );
            }
        }
    }

    /// The kind of a user tool is its extension; the file itself is read at episode start.
    fn tools(&mut self, tools: &[String]) {
        if !self.at_most("tools", tools.len(), bounds::TOOLS_MAX) {
            return;
        }
        for (i, t) in tools.iter().enumerate() {
            self.label(&format!("tools[{i}]"), t);
            if !(t.ends_with(".py") || t.ends_with(".rhai")) {
                self.issue(
                    format!("tools[{i}]"),
                    format!("`{t}`: a tool file ends in .py (Python) or .rhai (Rhai)"),
                );
            }
        }
    }

    fn faults(&mut self, faults: &[FaultSpec]) {
        if !self.at_most("faults", faults.len(), bounds::FAULTS_MAX) {
            return;
        }
        for (i, fault) in faults.iter().enumerate() {
            let path = format!("faults[{i}]");
            match (fault.call, fault.at_step) {
                (Some(_), Some(_)) => {
                    self.issue(&path, "give exactly one trigger: tool + call, or at_step")
                }
                (None, None) => {
                    self.issue(&path, "needs a trigger: tool + call (1-based), or at_step")
                }
                (Some(0), None) => self.issue(format!("{path}.call"), "calls count from 1"),
                (Some(_), None) if fault.tool.is_none() => self.issue(
                    format!("{path}.tool"),
                    "a call trigger needs the tool whose call it counts",
                ),
                _ => {}
            }
            if let Some(tool) = &fault.tool
                && crate::tool_api::ToolName::parse(tool).is_none()
            {
                self.issue(
                    format!("{path}.tool"),
                    format!(
                        "unknown tool `{tool}`, expected one of {}",
                        known_tools().collect::<Vec<_>>().join(", ")
                    ),
                );
            }
            if let Some(call) = fault.call
                && call > 0
            {
                self.within_count(&format!("{path}.call"), call.into(), bounds::FAULT_CALL);
            }
            if let Some(step) = fault.at_step {
                self.within_count(&format!("{path}.at_step"), step.into(), bounds::AT_STEP);
            }
            if let Some(m) = fault.magnitude {
                self.within(&format!("{path}.magnitude"), m, bounds::FAULT_MAGNITUDE, "");
            }
        }
    }

    fn expect(&mut self, s: &Scenario) {
        let e = &s.expect;
        if let (Some(lo), Some(hi)) = (e.min_steps, e.max_steps)
            && lo > hi
        {
            self.issue(
                "expect.min_steps",
                format!("{lo} exceeds expect.max_steps {hi}"),
            );
        }
        if let Some(hi) = e.max_steps
            && hi > s.max_steps()
        {
            self.issue(
                "expect.max_steps",
                format!("{hi} exceeds the episode budget of {} steps", s.max_steps()),
            );
        }
        for (name, value) in [("min_steps", e.min_steps), ("max_steps", e.max_steps)] {
            if let Some(n) = value {
                self.within_count(&format!("expect.{name}"), n.into(), bounds::AT_STEP);
            }
        }
        if let Some(category) = &e.failure_category {
            self.label("expect.failure_category", category);
        }
        if !self.at_most("expect.events", e.events.len(), bounds::EXPECT_EVENTS_MAX) {
            return;
        }
        for (i, event) in e.events.iter().enumerate() {
            self.non_empty(&format!("expect.events[{i}].kind"), &event.kind);
            if let Some(reason) = &event.reason {
                self.label(&format!("expect.events[{i}].reason"), reason);
            }
        }
    }
}

impl Checker {
    /// Each rule once, and only rules that score this kind of task.
    fn protocols(&mut self, s: &Scenario) {
        for (i, name) in s.protocols.iter().enumerate() {
            let path = format!("protocols[{i}]");
            if s.protocols[..i].contains(name) {
                self.issue(&path, format!("`{}` is listed twice", name.as_str()));
            }
            let fits = match s.task.kind {
                TaskKind::Instruction => name.is_instruction(),
                TaskKind::Objectnav => !name.is_instruction(),
                TaskKind::Combined => false,
            };
            if !fits {
                let wanted: Vec<&str> = ProtocolName::ALL
                    .iter()
                    .filter(|p| p.is_instruction() == (s.task.kind == TaskKind::Instruction))
                    .map(|p| p.as_str())
                    .collect();
                self.issue(
                    &path,
                    if s.task.kind == TaskKind::Combined {
                        "no benchmark protocol scores a combined task".to_string()
                    } else {
                        format!(
                            "`{}` does not score a {} task (use {})",
                            name.as_str(),
                            s.task.kind.as_str(),
                            wanted.join(", ")
                        )
                    },
                );
            }
        }
    }
}

fn is_env_var_name(name: &str) -> bool {
    let mut chars = name.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_uppercase() || c == '_')
        && chars.all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || c == '_')
}

/// A wall segment two rooms have in common: the line `x = line` (vertical) or `y = line`,
/// spanning `lo..hi` along the other axis.
struct SharedEdge {
    vertical: bool,
    line: f64,
    lo: f64,
    hi: f64,
}

fn shared_edge(a: &RoomSpec, b: &RoomSpec) -> Option<SharedEdge> {
    for vertical in [true, false] {
        let (ax, ay) = if vertical { (0, 1) } else { (1, 0) };
        let touching = if (a.max[ax] - b.min[ax]).abs() <= EDGE_TOL_M {
            Some(a.max[ax])
        } else if (b.max[ax] - a.min[ax]).abs() <= EDGE_TOL_M {
            Some(a.min[ax])
        } else {
            None
        };
        let lo = a.min[ay].max(b.min[ay]);
        let hi = a.max[ay].min(b.max[ay]);
        if let Some(line) = touching
            && hi - lo > EDGE_TOL_M
        {
            return Some(SharedEdge {
                vertical,
                line,
                lo,
                hi,
            });
        }
    }
    None
}
