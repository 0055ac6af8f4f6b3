//! Out-of-bounds values are refused at load with `file:line:col: field: reason`, all at once:
//! each value here used to be accepted and then hang, panic or exhaust memory in the run
//! (the comment names what it did), or is a bound of the same kind.

use std::path::PathBuf;
use std::time::Instant;

use harnessvln::scenario::{self, DOCUMENT_FIELD, ScenarioError, bounds};

/// A small valid scenario (the smoke test's room) to override.
const BASE: &str = "\
world:
  rooms:
    - {name: living room, type: living_room, min: [0, 0], max: [6, 5]}
  objects:
    - {category: chair, shape: box, size: [0.5, 0.5, 0.9], at: [3.5, 2.5], yaw: 0}
    - {category: plant, shape: cylinder, radius: 0.2, height: 0.8, at: [5.5, 0.5]}
agent:
  start: {at: [1.0, 2.5], yaw: 0}
task:
  kind: objectnav
  target: chair
";

/// `(field, printed line)` of every diagnostic; panics if the text loads.
fn rejected(text: &str) -> Vec<(String, String)> {
    match scenario::from_str(text, "t.yaml") {
        Ok(_) => panic!("expected a rejection, the scenario loaded:\n{text}"),
        Err(err) => {
            let ds = err.diagnostics();
            assert!(!ds.is_empty(), "{err}");
            for d in ds {
                assert!(d.line.is_some() && d.column.is_some(), "unlocated: {d}");
                assert!(!d.field.is_empty(), "no field: {d}");
            }
            ds.iter()
                .map(|d| (d.field.clone(), d.to_string()))
                .collect()
        }
    }
}

/// Asserts one diagnostic names `field` and its printed line contains `text`.
fn names(errors: &[(String, String)], field: &str, text: &str) {
    assert!(
        errors
            .iter()
            .any(|(f, line)| f == field && line.contains(text)),
        "no `{field}` diagnostic containing `{text}` in {errors:#?}"
    );
}

fn with_config(config: &str) -> String {
    format!("{BASE}config: {config}\n")
}

#[test]
fn the_base_scenario_loads() {
    scenario::from_str(BASE, "t.yaml").expect("the base scenario is valid");
}

#[test]
fn a_huge_depth_range_is_refused_it_panicked_in_the_occupancy_map() {
    let errors = rejected(&with_config("{sim: {depth_max_m: 1e308}}"));
    names(
        &errors,
        "config.sim.depth_max_m",
        "t.yaml:12:29: config.sim.depth_max_m: must lie in [0.5, 20] m, got 1e308",
    );
}

#[test]
fn a_huge_wall_height_is_refused_it_hung_the_renderer() {
    let text = BASE.replace("world:\n", "world:\n  wall: {height: 1e9}\n");
    names(
        &rejected(&text),
        "world.wall.height",
        "t.yaml:2:18: world.wall.height: must lie in [0.1, 10] m, got 1e9",
    );
}

#[test]
fn a_huge_forward_step_is_refused_it_hung_collision_checking() {
    names(
        &rejected(&with_config("{sim: {forward_step_m: 1e9}}")),
        "config.sim.forward_step_m",
        "must lie in [0.01, 1] m, got 1e9",
    );
}

#[test]
fn a_huge_inflation_margin_is_refused_it_hung_the_kernel() {
    names(
        &rejected(&with_config("{map: {inflation_margin_m: 1e6}}")),
        "config.map.inflation_margin_m",
        "must lie in [0, 1] m, got 1e6",
    );
    // In range on its own, but a disk of 110 cells stamped on every obstacle cell.
    names(
        &rejected(&with_config(
            "{map: {cell_m: 0.01, inflation_margin_m: 1.0}}",
        )),
        "config.map.inflation_margin_m",
        "is 110 cells of 0.01 m; at most 25 cells",
    );
}

#[test]
fn a_two_million_metre_room_is_refused_it_reached_8_gb() {
    let text = BASE.replace("max: [6, 5]", "max: [2000000, 5]");
    names(
        &rejected(&text),
        "world.rooms[0].max",
        "coordinates must lie in [-1000, 1000] m",
    );
    // Coordinates in range, the world too wide.
    let wide = BASE.replace("max: [6, 5]", "max: [600, 5]");
    names(
        &rejected(&wide),
        "world.rooms",
        "the rooms span 600.1 x 5.1 m (walls included); a world spans at most 200 m per axis",
    );
}

#[test]
fn a_tiny_map_cell_is_refused_it_reached_2_gb() {
    names(
        &rejected(&with_config("{map: {cell_m: 0.0001}}")),
        "config.map.cell_m",
        "must lie in [0.01, 0.5] m, got 0.0001",
    );
    // Each value in range, but the map of the world would exceed the cell cap.
    let errors = rejected(&with_config(
        "{map: {cell_m: 0.01}, sim: {depth_max_m: 20, hfov_deg: 120}}",
    ));
    names(&errors, "config.map.cell_m", "at most 16000000");
    // A large house at the default cells is fine.
    let big = BASE.replace("max: [6, 5]", "max: [150, 150]");
    scenario::from_str(&big, "t.yaml").expect("a 150 m square world at 5 cm cells fits");
}

#[test]
fn config_values_are_range_checked_and_all_listed_at_once() {
    let errors = rejected(&with_config(
        "{sim: {turn_deg: 0, success_distance_objectnav_m: -1}, graph: {failure_decay: .nan}}",
    ));
    assert_eq!(errors.len(), 3, "{errors:#?}");
    names(
        &errors,
        "config.sim.turn_deg",
        "must lie in [1, 90] deg, got 0",
    );
    names(
        &errors,
        "config.sim.success_distance_objectnav_m",
        "must lie in (0, 20] m, got -1",
    );
    names(
        &errors,
        "config.graph.failure_decay",
        "must lie in [0, 1], got NaN",
    );
    names(
        &rejected(&with_config("{sim: {turn_deg: 7}}")),
        "config.sim.turn_deg",
        "must divide 90",
    );
    names(
        &rejected(&with_config("{sim: {depth_min_m: 1.5, depth_max_m: 1.0}}")),
        "config.sim.depth_min_m",
        "must be below depth_max_m 1",
    );
    // Divisors of 90 are fine.
    for turn in ["15", "22.5", "45", "90"] {
        scenario::from_str(
            &with_config(&format!("{{sim: {{turn_deg: {turn}}}}}")),
            "t.yaml",
        )
        .unwrap_or_else(|e| panic!("turn_deg {turn}: {e}"));
    }
}

/// Every field of the harness configuration is checked: above its maximum each one is
/// refused under its own path (and NaN for every float field).
#[test]
fn every_config_field_is_refused_above_its_bound() {
    let defaults = serde_json::to_value(harnessvln::state::HarnessConfig::default()).unwrap();
    for b in bounds::CONFIG {
        let keys: Vec<&str> = b.field.split('.').skip(1).collect();
        let [section, key] = keys[..] else {
            panic!("{}", b.field)
        };
        let too_big = (b.range.max * 10.0 + 1.0).round();
        let mut values = vec![format!("{too_big}")];
        if defaults[section][key].is_f64() {
            values.push(".nan".into());
        }
        for value in values {
            let text = with_config(&format!("{{{section}: {{{key}: {value}}}}}"));
            let errors = rejected(&text);
            assert!(
                errors.iter().any(|(f, _)| f == b.field),
                "{} = {value}: {errors:#?}",
                b.field
            );
        }
    }
}

#[test]
fn alias_amplification_is_refused_quickly_it_reached_6_gb() {
    // A 4 KB anchor and a million aliases of it: 4 MB of text, 4 GB once expanded.
    let anchor = "x".repeat(4096);
    let aliases = vec!["*a"; 1_000_000].join(", ");
    let text = BASE
        .replace("  target: chair\n", "  target: chair\n  aliases: [")
        .replace("task:\n", &format!("description: &a {anchor}\ntask:\n"))
        + aliases.as_str()
        + "]\n";
    let started = Instant::now();
    let err = scenario::from_str(&text, "t.yaml").expect_err("an alias bomb must be refused");
    let printed = err.to_string();
    assert!(
        printed.contains("a scenario file is at most 1048576 bytes"),
        "{printed}"
    );
    // Within the file size: 2000 aliases of the anchor still expand beyond the budget.
    let small = BASE
        .replace("  target: chair\n", "  target: chair\n  aliases: [")
        .replace("task:\n", &format!("description: &a {anchor}\ntask:\n"))
        + vec!["*a"; 2000].join(", ").as_str()
        + "]\n";
    let errors = rejected(&small);
    let (field, line) = &errors[0];
    assert!(field.starts_with("task.aliases["), "{errors:#?}");
    assert!(
        line.contains("expands (through aliases) beyond"),
        "{errors:#?}"
    );
    // The billion laughs: nine levels of nine aliases each.
    let mut laughs = String::from("a0: &a0 [lol]\n");
    for k in 1..10 {
        let refs = vec![format!("*a{}", k - 1); 9].join(", ");
        laughs.push_str(&format!("a{k}: &a{k} [{refs}]\n"));
    }
    let errors = rejected(&laughs);
    assert!(errors[0].1.contains("expands"), "{errors:#?}");
    assert!(started.elapsed().as_secs() < 5, "{:?}", started.elapsed());
}

#[test]
fn unknown_tags_are_refused_with_their_location() {
    let python = BASE.replace("target: chair", "target: !!python/object chair");
    names(
        &rejected(&python),
        "task.target",
        "t.yaml:11:11: task.target: YAML tag `!!python/object` is not allowed",
    );
    let local = BASE.replace("yaw: 0}\ntask", "yaw: !foo 0}\ntask");
    names(
        &rejected(&local),
        "agent.start.yaw",
        "YAML tag `!foo` is not allowed",
    );
    let on_mapping = BASE.replace("agent:\n  start:", "agent: !foo\n  start:");
    names(&rejected(&on_mapping), "agent", "YAML tag `!foo`");
    // Core-schema tags restate the type and are fine.
    let core = BASE.replace("target: chair", "target: !!str chair");
    scenario::from_str(&core, "t.yaml").expect("!!str is plain YAML");
}

#[test]
fn objects_must_stand_inside_their_rooms_walls() {
    // The chair moved 0.2 m from the east wall (x = 6, inner face 5.95): it pokes through.
    let text = BASE.replace("at: [3.5, 2.5], yaw: 0", "at: [5.8, 2.5], yaw: 0");
    names(
        &rejected(&text.replace("target: chair", "target: plant")),
        "world.objects[0]",
        "`chair` covers x 5.550..6.050, y 2.250..2.750, which pokes out of room `living room` (inside its walls: x 0.050..5.950, y 0.050..4.950)",
    );
    // Rotated 45 degrees, a 0.5 m box spans 0.707 m: 0.3 m from the wall it pokes out.
    let rotated = BASE.replace("at: [3.5, 2.5], yaw: 0", "at: [5.65, 2.5], yaw: 45");
    names(&rejected(&rotated), "world.objects[0]", "pokes out of room");
    let cylinder = BASE.replace("at: [5.5, 0.5]", "at: [5.5, 0.2]");
    names(&rejected(&cylinder), "world.objects[1]", "`plant` covers");
}

#[test]
fn the_start_must_be_clear_of_furniture() {
    let text = BASE.replace("start: {at: [1.0, 2.5]", "start: {at: [3.2, 2.5]");
    names(
        &rejected(&text),
        "agent.start.at",
        "the agent (radius 0.1 m) at [3.2, 2.5] overlaps world.objects[0] (`chair`)",
    );
}

#[test]
fn counts_and_lengths_are_bounded() {
    let long_name = format!("name: {}\n{BASE}", "n".repeat(300));
    names(
        &rejected(&long_name),
        "name",
        "is 300 characters long; at most 128 are allowed",
    );
    let control = format!("name: \"a\\u001b[2Jb\"\n{BASE}");
    names(
        &rejected(&control),
        "name",
        "must not contain control characters",
    );
    let object = "    - {category: cup, shape: box, size: [0.1, 0.1, 0.1], at: [2, 2]}\n";
    let many = BASE.replace(
        "agent:\n",
        &format!("{}agent:\n", object.repeat(bounds::OBJECTS_MAX)),
    );
    names(
        &rejected(&many),
        "world.objects",
        "has 2002 entries; at most 2000 are allowed",
    );
    let deep = format!("{BASE}seed: {}1{}\n", "[".repeat(40), "]".repeat(40));
    let errors = rejected(&deep);
    assert!(
        errors[0].1.contains("nested deeper than 32 levels"),
        "{errors:#?}"
    );
}

/// Every problem is located in one pass over the text: 9999 bad route points used to cost
/// one parse each (214 s on the fuzz machine), which is a hang to a user.
#[test]
fn thousands_of_problems_are_all_listed_and_located_at_once() {
    let points = vec!["[.nan, 1]"; 9999].join(", ");
    let text = BASE.replace(
        "  target: chair\n",
        &format!("  target: chair\n  reference_path: [{points}]\n"),
    );
    let started = Instant::now();
    let errors = rejected(&text);
    assert_eq!(errors.len(), 9999, "{:?}", &errors[..3]);
    names(
        &errors,
        "task.reference_path[9998]",
        "t.yaml:12:109998: task.reference_path[9998]: coordinates must lie in [-1000, 1000] m",
    );
    assert!(started.elapsed().as_secs() < 20, "{:?}", started.elapsed());
}

#[test]
fn document_level_problems_name_the_document_or_the_missing_field() {
    let errors = rejected("- just\n- a list\n");
    assert_eq!(errors[0].0, DOCUMENT_FIELD, "{errors:#?}");
    let errors = rejected("world: {rooms: []}\n");
    names(&errors, "agent", "missing field `agent`");
    let errors = rejected(&BASE.replace("  kind: objectnav\n", ""));
    names(&errors, "task.kind", "missing field `kind`");
    // A syntax error names the field it interrupts.
    let errors = rejected(&BASE.replace("target: chair", "target: [chair"));
    assert!(errors[0].0.starts_with("task"), "{errors:#?}");
}

#[test]
fn files_that_are_too_large_or_not_text_are_refused_without_reading_them_whole() {
    let dir = std::env::temp_dir().join(format!("harnessvln-bounds-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let big = dir.join("big.yaml");
    std::fs::write(&big, format!("{BASE}# {}\n", "x".repeat(2 << 20))).unwrap();
    let err = scenario::load(&big).expect_err("too large");
    assert!(matches!(err, ScenarioError::Parse(_)), "{err}");
    assert!(
        err.to_string()
            .ends_with(": (document): a scenario file is at most 1048576 bytes"),
        "{err}"
    );
    let binary = dir.join("binary.yaml");
    std::fs::write(&binary, b"name: a\ndescription: \xff\xfe\n").unwrap();
    let err = scenario::load(&binary).expect_err("not UTF-8");
    assert!(
        err.to_string()
            .ends_with(":2:14: (document): a scenario is UTF-8 text; this byte is not"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// The bounds table in scenarios/README.md is generated from engine/scenario/bounds.rs.
#[test]
fn readme_bounds_table_is_current() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios/README.md");
    let text = std::fs::read_to_string(&path).expect("read scenarios/README.md");
    let (start, end) = ("<!-- bounds:start -->\n", "<!-- bounds:end -->");
    let section = bounds::readme_section();
    let (Some(a), Some(b)) = (text.find(start), text.find(end)) else {
        panic!("{} lacks the {start} ... {end} markers", path.display());
    };
    let current = &text[a + start.len()..b];
    if current != section && std::env::var_os("UPDATE_BOUNDS").is_some() {
        let updated = format!("{}{section}{}", &text[..a + start.len()], &text[b..]);
        std::fs::write(&path, updated).expect("write scenarios/README.md");
        return;
    }
    assert!(
        current == section,
        "the bounds table in {} is stale; regenerate it with \
         `UPDATE_BOUNDS=1 cargo nextest run --release --test scenario_files readme_bounds_table_is_current`",
        path.display()
    );
}

/// `call_timeout_s: -5 | 0 | NaN | inf | 1e308` passed the planner check (while
/// `timeout_s: -1` was refused) and every llm episode then ended in an unlocated error.
#[test]
fn planner_call_timeout_out_of_range_is_refused_with_its_location() {
    for value in ["-5", "0", ".nan", ".inf", "1e308"] {
        let text = format!(
            "{BASE}planner: {{kind: llm, model: m, timeout_s: 10, call_timeout_s: {value}}}\n"
        );
        let errors = rejected(&text);
        names(&errors, "planner.call_timeout_s", "must lie in (0, 3600] s");
        // The same values in a --planner-config file, located there.
        let dir = std::env::temp_dir().join(format!("hvln-planner-bounds-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("p.yaml");
        std::fs::write(&file, format!("timeout_s: 10\ncall_timeout_s: {value}\n")).unwrap();
        let err = scenario::load_planner_file(&file).expect_err(value);
        let want = format!("{}:2:17: call_timeout_s: must lie in", file.display());
        assert!(err.to_string().contains(&want), "{value}: {err}");
        std::fs::remove_dir_all(&dir).ok();
    }
}

/// Every planner number (the roles' too) has a bound in bounds::PLANNER and is refused
/// past it, NaN included, located at its line.
#[test]
fn every_planner_number_is_refused_outside_its_bound() {
    for b in bounds::PLANNER {
        let key = b.field.strip_prefix("planner.").expect("planner.");
        let too_big = (b.range.max * 10.0 + 1.0).round();
        for value in [format!("{too_big}"), "-1".to_string()] {
            let text = format!("{BASE}planner: {{kind: llm, model: m, {key}: {value}}}\n");
            let errors = rejected(&text);
            assert!(
                errors.iter().any(|(f, _)| f == b.field),
                "{key} = {value}: {errors:#?}"
            );
        }
        if bounds::PLANNER_ROLE_KEYS.contains(&key) {
            let text = format!(
                "{BASE}planner: {{kind: llm, model: m, roles: {{plan: {{{key}: {too_big}}}}}}}\n"
            );
            names(
                &rejected(&text),
                &format!("planner.roles.plan.{key}"),
                "must lie in",
            );
        }
    }
    // Values inside every bound load.
    let ok = format!(
        "{BASE}planner: {{kind: llm, model: m, timeout_s: 30, call_timeout_s: 60, max_retries: 2, \
         max_consecutive_failures: 3, max_tokens: 4096, temperature: 0.5, \
         roles: {{plan: {{temperature: 0.1, max_tokens: 100}}}}}}\n"
    );
    scenario::from_str(&ok, "t.yaml").expect("in-range planner numbers load");
}
