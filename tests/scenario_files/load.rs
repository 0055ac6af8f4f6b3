//! Scenario-per-file tests: every YAML under `scenarios/` loads (except `bad-*`, which must
//! fail), errors point at file, line, column and field path, semantic checks fire, and the
//! committed JSON Schema matches the Rust types.

use std::path::{Path, PathBuf};

use harnessvln::scenario::{self, ScenarioError, TaskKind};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn yaml_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            yaml_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "yaml" || e == "yml")
            // A suite file lists scenarios; it is not one.
            && path.file_name().is_some_and(|n| n != "suite.yaml")
        {
            out.push(path);
        }
    }
}

fn is_bad(path: &Path) -> bool {
    path.file_name()
        .is_some_and(|n| n.to_string_lossy().starts_with("bad-"))
}

#[test]
fn every_scenario_loads_and_every_bad_one_fails() {
    let mut files = Vec::new();
    yaml_files(&root().join("scenarios"), &mut files);
    files.sort();
    let good: Vec<_> = files.iter().filter(|p| !is_bad(p)).collect();
    assert!(
        good.len() >= 3,
        "expected the smoke scenarios, found {files:?}"
    );
    let mut failures = Vec::new();
    for path in &files {
        match (scenario::load(path), is_bad(path)) {
            (Ok(s), false) => assert!(!s.name.is_empty(), "{}", path.display()),
            (Err(e), false) => failures.push(e.to_string()),
            (Ok(_), true) => failures.push(format!("{}: bad-* scenario loaded", path.display())),
            (Err(_), true) => {}
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn misspelled_field_gives_file_line_column_and_path() {
    let path = root().join("scenarios/smoke/bad-misspelled-field.yaml");
    let err = scenario::load(&path).expect_err("the misspelled field must be rejected");
    let ScenarioError::Parse(d) = &err else {
        panic!("expected a parse error, got {err}")
    };
    // Line 17 of the file is `  targte: chair`; the key starts at column 3.
    assert_eq!((d.line, d.column), (Some(17), Some(3)), "{err}");
    assert_eq!(d.field, "task.targte");
    let text = err.to_string();
    let expected_start = format!(
        "{}:17:3: task.targte: unknown field `targte`, expected one of ",
        path.display()
    );
    assert!(text.starts_with(&expected_start), "{text}");
    assert!(text.contains("`target`"), "lists the valid fields: {text}");
    assert!(!text.contains(" at line "), "location printed once: {text}");
}

/// The example of docs/design.md §9, verbatim: the format is a contract, so it must load as is.
const DESIGN_EXAMPLE: &str = r#"name: objectnav-next-room
description: The chair is in the kitchen, through the door on the right.
world:
  wall: {height: 2.5, thickness: 0.1, color: [0.85, 0.85, 0.8]}
  rooms:                               # axis-aligned rectangles; shared edges become walls
    - {name: living room, type: living_room, min: [0, 0], max: [5, 4]}
    - {name: kitchen, type: kitchen, min: [5, 0], max: [9, 4]}
  doors:                               # an opening in the wall between two rooms
    - {between: [living room, kitchen], at: [5, 2], width: 0.9}
  objects:                             # category is what detectors and tasks refer to
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [7.5, 3.0], yaw: 0, color: [0.6, 0.3, 0.1]}
    - {category: plant, shape: cylinder, radius: 0.2, height: 0.8, at: [1, 3.5], color: [0.1, 0.6, 0.2]}
    - {category: table, mesh: table/table.urdf, at: [2, 2], yaw: 90, scale: 1.0}
agent:
  start: {at: [1.0, 1.0], yaw: 0}
task:                                  # kind: objectnav | instruction | combined
  kind: objectnav
  target: chair                        # objectnav: a category (open vocabulary allowed)
  # instruction: "Leave the living room through the door, stop next to the chair."
  # goal: [7.5, 2.0]                   # instruction: the endpoint
  # reference_path: [[1, 1], [5, 2], [7.5, 2]]   # optional; else the shortest path
  # combined: instruction + goal for the route, then target for the object search
limits: {max_steps: 500}
planner: {kind: heuristic}             # heuristic | llm | replay (+ their options)
perception: {profile: clean}           # clean | noisy (+ miss_rate, false_positive_rate, depth_noise_m, seed)
harness: {memory: true, graph: true, stop_validation: true}
faults:                                # optional
  - {tool: navigate_to, call: 2, inject: unreachable}
  - {at_step: 30, tool: observe, inject: python_exception}
expect:                                # optional; scenario tests check it
  success: true
  max_steps: 200
  events: [{kind: stop_rejected}]
"#;

#[test]
fn design_example_loads_verbatim() {
    let s =
        scenario::from_str(DESIGN_EXAMPLE, "docs/design.md").expect("the contract example loads");
    assert_eq!(s.name, "objectnav-next-room");
    assert_eq!(
        s.world.doors[0].between,
        ["living room".to_string(), "kitchen".to_string()]
    );
    assert_eq!(s.world.objects[2].mesh.as_deref(), Some("table/table.urdf"));
    assert_eq!(s.world.objects[2].yaw, 90.0);
    assert_eq!(s.faults.len(), 2);
    assert_eq!(s.faults[1].at_step, Some(30));
    assert_eq!(s.expect.events[0].kind, "stop_rejected");
    assert_eq!(s.expect.max_steps, Some(200));
    assert_eq!(s.success_distance_m(), 1.0);
}

const MINIMAL: &str = "\
world:
  rooms:
    - {name: living room, type: living_room, min: [0, 0], max: [5, 4]}
    - {name: kitchen, type: kitchen, min: [5, 0], max: [9, 4]}
  doors:
    - {between: [living room, kitchen], at: [5, 2], width: 0.9}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [7.5, 3.0]}
agent:
  start: {at: [1.0, 1.0], yaw: 90}
task:
  kind: objectnav
  target: chair
";

#[test]
fn defaults_fill_everything_but_world_agent_task() {
    let s =
        scenario::from_str(MINIMAL, "scenarios/x/minimal.yaml").expect("minimal scenario loads");
    assert_eq!(s.name, "minimal", "name defaults to the file stem");
    assert_eq!(s.world.wall.height, 2.5);
    assert_eq!(s.world.wall.thickness, 0.1);
    assert_eq!(s.world.wall.color, [0.85, 0.85, 0.8]);
    assert_eq!(s.world.objects[0].scale, 1.0);
    assert_eq!(s.world.objects[0].yaw, 0.0);
    assert_eq!(s.max_steps(), 500);
    assert_eq!(s.success_distance_m(), 1.0);
    assert!(s.harness.memory && s.harness.graph && s.harness.stop_validation);
    assert_eq!(s.seed, 0);
    assert!(s.reference_path().is_none());
    assert_eq!(s.goal_positions(), vec![[7.5, 3.0]]);
    // Degrees stay degrees at the Python edge, radians inside.
    assert_eq!(
        s.start_json(),
        serde_json::json!({"at": [1.0, 1.0], "yaw": 90.0})
    );
    assert!((s.start_pose().yaw_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    let world = s.world_json().expect("world serializes");
    assert_eq!(world["rooms"][1]["type"], "kitchen");
    assert_eq!(world["doors"][0]["between"][1], "kitchen");
    assert_eq!(
        world["objects"][0]["size"],
        serde_json::json!([0.5, 0.5, 0.9])
    );
}

#[test]
fn success_distance_by_kind_and_override() {
    let instruction = MINIMAL.replace(
        "  kind: objectnav\n  target: chair\n",
        "  kind: instruction\n  instruction: Go to the kitchen.\n  goal: [7.5, 2.0]\n",
    );
    let s = scenario::from_str(&instruction, "i.yaml").expect("instruction scenario loads");
    assert_eq!(s.task.kind, TaskKind::Instruction);
    assert_eq!(s.success_distance_m(), 3.0);
    assert_eq!(s.goal_positions(), vec![[7.5, 2.0]]);
    let overridden = format!("{instruction}limits: {{success_distance: 2.0, max_steps: 80}}\n");
    let s = scenario::from_str(&overridden, "i.yaml").expect("override loads");
    assert_eq!((s.success_distance_m(), s.max_steps()), (2.0, 80));
    let configured = format!(
        "{MINIMAL}config: {{sim: {{max_steps: 300, success_distance_objectnav_m: 0.5}}}}\n"
    );
    let s = scenario::from_str(&configured, "c.yaml").expect("config override loads");
    assert_eq!((s.success_distance_m(), s.max_steps()), (0.5, 300));
}

/// Loads `text`, expects semantic errors, and returns them as printed lines.
fn invalid(text: &str) -> Vec<String> {
    match scenario::from_str(text, "t.yaml") {
        Err(e @ ScenarioError::Invalid(_)) => {
            e.diagnostics().iter().map(|d| d.to_string()).collect()
        }
        other => panic!("expected semantic errors, got {other:?}"),
    }
}

#[test]
fn door_must_join_existing_rooms_on_their_shared_edge() {
    let unknown = MINIMAL.replace(
        "between: [living room, kitchen]",
        "between: [living room, kitchn]",
    );
    // The flow sequence `[living room, kitchn]` is on line 6; `kitchn` starts at column 31.
    assert_eq!(
        invalid(&unknown),
        vec!["t.yaml:6:31: world.doors[0].between[1]: no room named `kitchn` in world.rooms"]
    );
    let off_wall = MINIMAL.replace("at: [5, 2], width", "at: [4.5, 2], width");
    let errors = invalid(&off_wall);
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert!(
        errors[0].starts_with(
            "t.yaml:6:45: world.doors[0].at: door centre [4.5, 2.0] is not on the wall x = 5"
        ),
        "{errors:?}"
    );
    let too_wide = MINIMAL.replace("width: 0.9", "width: 4.5");
    let errors = invalid(&too_wide);
    assert!(
        errors[0].contains("world.doors[0].at: an opening 4.5 m wide"),
        "{errors:?}"
    );
    let apart = MINIMAL.replace("min: [5, 0], max: [9, 4]", "min: [6, 0], max: [9, 4]");
    let errors = invalid(&apart);
    assert!(
        errors.iter().any(|e| e.contains(
            "world.doors[0].between: rooms `living room` and `kitchen` share no wall edge"
        )),
        "{errors:?}"
    );
}

#[test]
fn rooms_must_be_proper_rectangles_that_do_not_overlap() {
    let degenerate = MINIMAL.replace("min: [0, 0], max: [5, 4]", "min: [0, 0], max: [5, 0]");
    let errors = invalid(&degenerate);
    assert!(
        errors
            .iter()
            .any(|e| e.contains("world.rooms[0].max: must exceed min")),
        "{errors:?}"
    );
    let overlapping = MINIMAL.replace("min: [5, 0], max: [9, 4]", "min: [4, 0], max: [9, 4]");
    let errors = invalid(&overlapping);
    assert!(
        errors
            .iter()
            .any(|e| e.contains("world.rooms[1]: overlaps room `living room`")),
        "{errors:?}"
    );
}

#[test]
fn task_fields_depend_on_the_kind() {
    let no_target = MINIMAL.replace("  target: chair\n", "");
    // Absent `task.target` points at its parent, the `task:` mapping (line 12, column 3).
    assert_eq!(
        invalid(&no_target),
        vec!["t.yaml:12:3: task.target: task kind objectnav needs a target category"]
    );
    let unknown_target = MINIMAL.replace("target: chair", "target: sofa");
    assert!(invalid(&unknown_target)[0].contains("no object in world.objects answers to `sofa`"));
    let alias = MINIMAL
        .replace("at: [7.5, 3.0]}", "at: [7.5, 3.0], aliases: [seat]}")
        .replace("target: chair", "target: seat");
    scenario::from_str(&alias, "t.yaml").expect("an object alias satisfies the target");
    let instruction = MINIMAL.replace("kind: objectnav\n  target: chair", "kind: instruction");
    let errors = invalid(&instruction);
    assert!(
        errors
            .iter()
            .any(|e| e.contains("task.instruction: task kind instruction needs an instruction")),
        "{errors:?}"
    );
    assert!(
        errors
            .iter()
            .any(|e| e.contains("task.goal: task kind instruction needs a goal")),
        "{errors:?}"
    );
}

#[test]
fn objects_need_their_shape_fields() {
    let no_size = MINIMAL.replace("shape: box, size: [0.5, 0.5, 0.9], ", "shape: box, ");
    assert!(invalid(&no_size)[0].contains("world.objects[0].size: a box needs size"));
    let cylinder = MINIMAL.replace(
        "shape: box, size: [0.5, 0.5, 0.9]",
        "shape: cylinder, radius: 0.2",
    );
    let errors = invalid(&cylinder);
    assert!(
        errors
            .iter()
            .any(|e| e.contains("world.objects[0].height: a cylinder needs height")),
        "{errors:?}"
    );
    let neither = MINIMAL.replace("shape: box, size: [0.5, 0.5, 0.9], ", "");
    assert!(invalid(&neither)[0].contains(
        "world.objects[0].shape: needs a shape (box or cylinder), a mesh or a library model"
    ));
    let outside = MINIMAL.replace("at: [7.5, 3.0]", "at: [12, 3.0]");
    let errors = invalid(&outside);
    assert!(
        errors.iter().any(
            |e| e.contains("world.objects[0].at: object at [12.0, 3.0] is not inside any room")
        ),
        "{errors:?}"
    );
}

#[test]
fn faults_need_exactly_one_trigger() {
    let both = format!(
        "{MINIMAL}faults:\n  - {{tool: navigate_to, call: 2, at_step: 3, inject: unreachable}}\n"
    );
    assert!(invalid(&both)[0].contains("faults[0]: give exactly one trigger"));
    let none = format!("{MINIMAL}faults:\n  - {{tool: navigate_to, inject: unreachable}}\n");
    assert!(invalid(&none)[0].contains("faults[0]: needs a trigger"));
    let call_without_tool = format!("{MINIMAL}faults:\n  - {{call: 1, inject: collision}}\n");
    assert!(
        invalid(&call_without_tool)[0].contains("faults[0].tool: a call trigger needs the tool")
    );
    let unknown_tool = format!(
        "{MINIMAL}faults:\n  - {{at_step: 30, tool: teleport, inject: python_exception}}\n"
    );
    assert!(invalid(&unknown_tool)[0].contains("faults[0].tool: unknown tool `teleport`"));
    // The docs/design.md §9 forms load.
    let ok = format!(
        "{MINIMAL}faults:\n  - {{tool: navigate_to, call: 2, inject: unreachable}}\n  - {{at_step: 30, tool: observe, inject: python_exception}}\n"
    );
    let s = scenario::from_str(&ok, "t.yaml").expect("the docs/design.md fault forms load");
    assert_eq!(s.faults.len(), 2);
}

#[test]
fn unknown_enum_value_and_wrong_type_are_located() {
    let bad_kind = MINIMAL.replace("kind: objectnav", "kind: objnav");
    let err = scenario::from_str(&bad_kind, "t.yaml").expect_err("unknown kind");
    let text = err.to_string();
    assert!(
        text.starts_with("t.yaml:12:9: task.kind: unknown variant `objnav`"),
        "{text}"
    );
    let bad_type = MINIMAL.replace("width: 0.9", "width: wide");
    let text = scenario::from_str(&bad_type, "t.yaml")
        .expect_err("wrong type")
        .to_string();
    assert!(
        text.starts_with(
            "t.yaml:6:60: world.doors[0].width: invalid type: string \"wide\", expected f64"
        ),
        "{text}"
    );
    let missing = "world: {rooms: []}\n";
    let text = scenario::from_str(missing, "t.yaml")
        .expect_err("missing agent")
        .to_string();
    assert!(text.contains("missing field `agent`"), "{text}");
}

#[test]
fn api_key_must_be_a_variable_name_not_a_key() {
    let pasted =
        format!("{MINIMAL}planner: {{kind: llm, model: gpt-4o, api_key_env: sk-abc123}}\n");
    assert!(
        invalid(&pasted)[0]
            .contains("planner.api_key_env: must be the NAME of an environment variable")
    );
    let ok =
        format!("{MINIMAL}planner: {{kind: llm, model: gpt-4o, api_key_env: OPENAI_API_KEY}}\n");
    scenario::from_str(&ok, "t.yaml").expect("a variable name is fine");
}

#[test]
fn missing_file_names_the_path() {
    let err = scenario::load("scenarios/does-not-exist.yaml").expect_err("no such file");
    assert!(
        err.to_string()
            .starts_with("cannot read scenario scenarios/does-not-exist.yaml: "),
        "{err}"
    );
}

#[test]
fn committed_schema_is_current() {
    let path = root().join("scenarios/scenario.schema.json");
    let generated = scenario::json_schema();
    if std::env::var_os("UPDATE_SCHEMA").is_some() {
        let text = serde_json::to_string_pretty(&generated).expect("a JSON value serializes");
        std::fs::write(&path, text + "\n").expect("write the schema file");
    }
    let committed: serde_json::Value = std::fs::read_to_string(&path)
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok())
        .unwrap_or(serde_json::Value::Null);
    assert!(
        committed == generated,
        "{} is stale or missing; regenerate it with `cargo run -- schema > scenarios/scenario.schema.json` \
         (or `UPDATE_SCHEMA=1 cargo test --test scenario_load committed_schema_is_current`)",
        path.display()
    );
    // The schema carries the contract's required top-level keys.
    assert_eq!(
        generated["required"],
        serde_json::json!(["world", "agent", "task"])
    );
}

mod never_panics {
    use super::*;
    use proptest::prelude::*;

    /// Applies byte-level edits (insert, delete, replace) at char boundaries of `base`.
    fn mutate(base: &str, edits: &[(usize, u8, char)]) -> String {
        let mut text: Vec<char> = base.chars().collect();
        for &(at, op, c) in edits {
            let at = if text.is_empty() {
                0
            } else {
                at % (text.len() + 1)
            };
            match op % 3 {
                0 => text.insert(at, c),
                1 if at < text.len() => {
                    text.remove(at);
                }
                _ if at < text.len() => text[at] = c,
                _ => text.push(c),
            }
        }
        text.into_iter().collect()
    }

    fn yaml_char() -> impl Strategy<Value = char> {
        prop_oneof![
            prop::sample::select(vec![
                ':', '-', '[', ']', '{', '}', ',', ' ', '\n', '#', '&', '*', '!', '"', '\'', '.',
                '0', '9'
            ]),
            any::<char>(),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

        #[test]
        fn arbitrary_text(text in ".{0,400}") {
            let _ = scenario::from_str(&text, "fuzz.yaml");
        }

        #[test]
        fn mutated_valid_scenario(edits in prop::collection::vec((any::<usize>(), any::<u8>(), yaml_char()), 1..8)) {
            let text = mutate(MINIMAL, &edits);
            if let Err(err) = scenario::from_str(&text, "fuzz.yaml") {
                // Every error names the file it came from.
                prop_assert!(err.to_string().starts_with("fuzz.yaml"), "{}", err);
            }
        }

        #[test]
        fn arbitrary_numbers_in_a_valid_shape(
            coords in prop::collection::vec(prop_oneof![any::<f64>(), Just(f64::NAN), Just(f64::INFINITY), -20.0..20.0f64], 12),
        ) {
            // Numbers YAML can carry, including .nan and .inf, through geometry checks.
            let y = |v: f64| if v.is_nan() { ".nan".to_string() } else if v.is_infinite() { if v > 0.0 { ".inf".into() } else { "-.inf".into() } } else { format!("{v:?}") };
            let c: Vec<String> = coords.iter().map(|v| y(*v)).collect();
            let text = format!(
                "world:\n  rooms:\n    - {{name: a, type: t, min: [{}, {}], max: [{}, {}]}}\n    - {{name: b, type: t, min: [{}, {}], max: [{}, {}]}}\n  doors:\n    - {{between: [a, b], at: [{}, {}], width: {}}}\n  objects:\n    - {{category: chair, shape: box, size: [0.5, 0.5, {}], at: [1, 1]}}\nagent: {{start: {{at: [1, 1]}}}}\ntask: {{kind: objectnav, target: chair}}\n",
                c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9], c[10], c[11]
            );
            let _ = scenario::from_str(&text, "fuzz.yaml");
        }
    }
}

const MESH_WORLD: &str = "name: m
world:
  mesh:
    file: scenes/house.glb
    up: z
    floor: 0.3
    labels:
      - {category: chair, id: '6', at: [8.0, 1.5], z: 0.45, view_points: [[7.4, 1.5]]}
agent:
  start: {at: [1.5, 2.5], yaw: 0}
task: {kind: objectnav, target: chair}
protocols: [objectnav-paper, objectnav-habitat]
";

#[test]
fn a_mesh_world_needs_no_rooms_and_names_its_goals_by_labels() {
    let s = scenario::from_str(MESH_WORLD, "t.yaml").unwrap();
    let mesh = s.world.mesh.as_ref().unwrap();
    assert_eq!((mesh.up, mesh.floor), (scenario::MeshUp::Z, 0.3));
    assert_eq!(s.goal_positions(), vec![[8.0, 1.5]]);
    assert_eq!(
        s.protocols,
        [
            scenario::ProtocolName::ObjectnavPaper,
            scenario::ProtocolName::ObjectnavHabitat
        ]
    );
    // A relative mesh path is relative to the scenario file.
    let mut s = s;
    s.resolve_mesh_file(Path::new("/data/suite/ep.yaml"));
    assert_eq!(s.world.mesh.unwrap().file, "/data/suite/scenes/house.glb");
}

#[test]
fn mesh_worlds_and_protocols_are_checked() {
    let with_rooms = MESH_WORLD.replace(
        "world:\n",
        "world:\n  rooms: [{name: a, type: office, min: [0, 0], max: [4, 4]}]\n",
    );
    let errors = invalid(&with_rooms);
    assert!(
        errors[0].contains("world.rooms: a mesh world takes its geometry from world.mesh"),
        "{errors:?}"
    );
    let errors = invalid(&MESH_WORLD.replace("target: chair", "target: sofa"));
    assert!(
        errors[0].contains("task.target: no object in world.mesh.labels answers to `sofa`"),
        "{errors:?}"
    );
    let errors = invalid(&MESH_WORLD.replace("house.glb", "house.fbx"));
    assert!(
        errors[0].contains("world.mesh.file: `scenes/house.fbx`: a scene mesh is a .glb"),
        "{errors:?}"
    );
    let errors = invalid(&MESH_WORLD.replace("z: 0.45,", "z: 0.45, half_extents: [0.2, 0, 0.4],"));
    assert!(
        errors[0].contains("world.mesh.labels[0].half_extents: must be positive metres"),
        "{errors:?}"
    );
    let errors = invalid(&MESH_WORLD.replace(
        "[objectnav-paper, objectnav-habitat]",
        "[vlnce, objectnav-paper, objectnav-paper]",
    ));
    assert!(
        errors[0].contains("protocols[0]: `vlnce` does not score a objectnav task (use objectnav-paper, objectnav-habitat)"),
        "{errors:?}"
    );
    assert!(
        errors[1].contains("protocols[2]: `objectnav-paper` is listed twice"),
        "{errors:?}"
    );
    let no_world = MESH_WORLD.replace("  mesh:\n    file: scenes/house.glb\n    up: z\n    floor: 0.3\n    labels:\n      - {category: chair, id: '6', at: [8.0, 1.5], z: 0.45, view_points: [[7.4, 1.5]]}\n", "  objects: []\n");
    let errors = invalid(&no_world);
    assert!(
        errors[0]
            .contains("world.rooms: a world needs at least one room (or a scene mesh, world.mesh)"),
        "{errors:?}"
    );
}

/// A library model is the object's shape: alone, optionally sized by `size`; with a shape,
/// a cylinder's radius, or an empty id it is refused at its field.
#[test]
fn a_library_model_stands_alone_and_takes_only_a_size() {
    let model = |object: &str| {
        MINIMAL.replace(
            "{category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [7.5, 3.0]}",
            object,
        )
    };
    let ok = model("{category: chair, model: cat/chair-1, size: [0.5, 0.5, 0.9], at: [7.5, 3.0]}");
    let s = scenario::from_str(&ok, "t.yaml").expect("a sized library model loads");
    assert_eq!(s.world.objects[0].model.as_deref(), Some("cat/chair-1"));
    scenario::from_str(
        &model("{category: chair, model: cat/chair-1, at: [7.5, 3.0]}"),
        "t.yaml",
    )
    .expect("an unsized library model loads (catalog dimensions)");
    let both = invalid(&model(
        "{category: chair, model: cat/chair-1, shape: box, size: [0.5, 0.5, 0.9], at: [7.5, 3.0]}",
    ));
    assert!(
        both.iter()
            .any(|e| e.contains("world.objects[0].model: a library model is the object's shape")),
        "{both:?}"
    );
    let radius = invalid(&model(
        "{category: chair, model: cat/chair-1, radius: 0.3, at: [7.5, 3.0]}",
    ));
    assert!(
        radius.iter().any(|e| e.contains(
            "world.objects[0].radius: does not apply to a library model (use size or scale)"
        )),
        "{radius:?}"
    );
    let empty = invalid(&model("{category: chair, model: '', at: [7.5, 3.0]}"));
    assert!(
        empty.iter().any(|e| e.contains("world.objects[0].model")),
        "{empty:?}"
    );
    let furnished = MINIMAL.replace("world:\n", "world:\n  furniture: library\n");
    let s = scenario::from_str(&furnished, "t.yaml").expect("furniture: library loads");
    assert_eq!(s.world.furniture, harnessvln::scenario::Furniture::Library);
    let unknown = MINIMAL.replace("world:\n", "world:\n  furniture: antique\n");
    assert!(scenario::from_str(&unknown, "t.yaml").is_err());
}
