//! Acceptance: `harnessvln import` of R2R, RxR, ObjectNav and OVON files on the generated
//! house mesh, then `harnessvln eval` of all of them in the real pybullet world: every
//! episode runs, and the table and summary.json show the scoring protocols side by side.

use serde_json::Value;

use crate::fixtures::*;

#[test]
fn import_and_eval_every_format_on_a_mesh_scene() {
    let d = tempdir("e2e");
    build_scene(&d.join("scenes"));
    let [r2r, r2r_gt, rxr, rxr_gt, objnav, ovon] = write_all(&d);
    let scenes = d.join("scenes");
    let runs: [(&str, Vec<&str>); 4] = [
        (
            "r2r",
            vec!["vlnce", "--episodes", p(&r2r), "--gt", p(&r2r_gt)],
        ),
        (
            "rxr",
            vec![
                "vlnce",
                "--episodes",
                p(&rxr),
                "--gt",
                p(&rxr_gt),
                "--language",
                "en-US",
                "--language",
                "en-IN",
            ],
        ),
        ("objectnav", vec!["objectnav", "--episodes", p(&objnav)]),
        ("ovon", vec!["objectnav", "--episodes", p(&ovon)]),
    ];
    let mut listed = Vec::new();
    for (name, args) in &runs {
        let out = d.join(format!("suites/{name}"));
        let mut all = vec!["import"];
        all.extend(args.iter().copied());
        all.extend(["--scenes", p(&scenes), "--out", p(&out)]);
        let o = harnessvln(&all);
        assert!(
            o.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        // The generated house has base colours only, and import says how it will render.
        let stdout = String::from_utf8_lossy(&o.stdout);
        assert!(
            stdout.contains(
                "House.basis.glb renders untextured: its materials have no base-colour textures"
            ),
            "{name}: {stdout}"
        );
        let suite: serde_yaml::Value =
            serde_yaml::from_str(&std::fs::read_to_string(out.join("suite.yaml")).unwrap())
                .unwrap();
        for e in suite["episodes"].as_sequence().unwrap() {
            listed.push(format!(
                "  - {{file: {name}/{}, family: {}}}\n",
                e["file"].as_str().unwrap(),
                e["family"].as_str().unwrap()
            ));
        }
    }
    assert_eq!(
        listed.len(),
        8,
        "2 R2R, 2 of 3 RxR (languages), 2 ObjectNav, 2 OVON"
    );
    // One suite over the four imports, so one table holds every family.
    let all = d.join("suites/all.yaml");
    std::fs::write(&all, format!("episodes:\n{}", listed.concat())).unwrap();
    let out = d.join("eval");
    // A short step cap keeps the test quick; each episode still runs in the mesh world.
    let o = harnessvln(&[
        "eval",
        p(&all),
        "--out",
        p(&out),
        "--jobs",
        "2",
        "--max-steps",
        "40",
        "--quiet",
    ]);
    assert!(
        o.status.success(),
        "eval: {}\n{}",
        String::from_utf8_lossy(&o.stderr),
        String::from_utf8_lossy(&o.stdout)
    );

    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["num_episodes"], 8);
    let errors = summary["failures"]["error"].as_u64().unwrap_or(0);
    assert_eq!(errors, 0, "every episode runs: {}", summary["failures"]);
    for family in ["r2r", "rxr", "objectnav", "ovon"] {
        assert_eq!(summary["families"][family]["num_episodes"], 2, "{family}");
    }
    let protocols = &summary["protocols"];
    for (name, radius) in [
        ("vlnce", 3.0),
        ("vlnce-nostop", 3.0),
        ("objectnav-paper", 1.0),
        ("objectnav-habitat", 0.1),
    ] {
        assert_eq!(protocols[name]["rule"]["name"], name);
        assert_eq!(
            protocols[name]["rule"]["success_distance_m"], radius,
            "{name}"
        );
        assert_eq!(protocols[name]["num_episodes"], 4, "{name}");
    }
    assert_eq!(protocols["vlnce"]["rule"]["stop_required"], true);
    assert_eq!(protocols["vlnce-nostop"]["rule"]["stop_required"], false);
    assert_eq!(
        protocols["objectnav-habitat"]["rule"]["agent_radius_m"],
        0.18
    );
    assert_eq!(
        protocols["objectnav-habitat"]["rule"]["allow_sliding"],
        false
    );
    assert!(summary["families"]["ovon"]["protocols"]["objectnav-habitat"].is_object());
    assert!(
        summary["families"]["r2r"]["protocols"]
            .get("objectnav-paper")
            .is_none()
    );

    let table = std::fs::read_to_string(out.join("table.md")).unwrap();
    let header = table
        .lines()
        .find(|l| l.contains("SR objectnav-paper"))
        .unwrap_or_else(|| panic!("{table}"));
    for col in [
        "SR objectnav-habitat",
        "SPL objectnav-paper",
        "SR vlnce",
        "SR vlnce-nostop",
    ] {
        assert!(header.contains(col), "{col} in {header}");
    }
    let ovon_row = table
        .lines()
        .rfind(|l| l.starts_with("| ovon | 2 |"))
        .unwrap();
    assert_eq!(
        ovon_row.matches(" - |").count(),
        4,
        "ovon has no VLN-CE columns: {ovon_row}"
    );
    let csv = std::fs::read_to_string(out.join("table.csv")).unwrap();
    assert!(csv.lines().next().unwrap().ends_with(",sr_objectnav-habitat,spl_objectnav-habitat,sr_objectnav-paper,spl_objectnav-paper,sr_vlnce,spl_vlnce,sr_vlnce-nostop,spl_vlnce-nostop"), "{csv}");

    // Each episode's metrics.json has every protocol of its family and ran in the mesh world.
    for line in std::fs::read_to_string(out.join("results.jsonl"))
        .unwrap()
        .lines()
    {
        let r: Value = serde_json::from_str(line).unwrap();
        let m = &r["metrics"];
        assert!(m["steps"].as_u64().unwrap() > 0, "{}", r["episode_id"]);
        // Its viewer draws the poses on the map the agent built in the mesh scene (it drew
        // them on a blank canvas), and is titled with the episode id.
        let id = r["episode_id"].as_str().unwrap();
        let folder = out
            .join("episodes")
            .join(harnessvln::eval::episode_folder_name(id));
        let viewer = harnessvln::report::write_episode_viewer(&folder).unwrap();
        let html = std::fs::read_to_string(viewer).unwrap();
        assert!(
            html.contains(&format!("<title>HarnessVLN episode {id}</title>")),
            "{id}"
        );
        let open = "<script type=\"application/json\" id=\"viewer-data\">";
        let start = html.find(open).unwrap() + open.len();
        let data: Value =
            serde_json::from_str(&html[start..start + html[start..].find("</script>").unwrap()])
                .unwrap();
        assert_eq!(data["map"]["key"], "map.png", "{id}: {}", data["notes"]);
        assert!(
            data["map"]["width_m"].as_f64().unwrap() > 0.5,
            "{id}: {}",
            data["map"]
        );
        assert_eq!(data["title"], id);
        let names: Vec<&str> = m["protocols"]
            .as_object()
            .unwrap()
            .keys()
            .map(String::as_str)
            .collect();
        if r["task_kind"] == "instruction" {
            assert_eq!(names, ["vlnce", "vlnce-nostop"]);
            assert_eq!(m["protocol"], "vlnce");
        } else {
            assert_eq!(names, ["objectnav-habitat", "objectnav-paper"]);
            assert_eq!(m["protocol"], "objectnav-paper");
        }
    }
}
