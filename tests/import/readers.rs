//! The readers against hand-written files: every field of each format is read, and the
//! importer turns them into scenarios in our frame with the right task, goals and protocols.

use harnessvln::bench::import::{
    ImportKind, ImportRequest, VlnFormat, import, read_gt, read_objectnav_file, read_split,
    read_vln,
};
use harnessvln::scenario::{self, MeshUp, ProtocolName, TaskKind};

use crate::fixtures::*;

#[test]
fn r2r_file_every_field() {
    let d = tempdir("read-r2r");
    let [r2r, r2r_gt, ..] = write_all(&d);
    let f = read_vln(&r2r).unwrap();
    assert_eq!(f.format, VlnFormat::R2r);
    assert_eq!(f.vocab_words, Some(10));
    let e = &f.episodes[0];
    assert_eq!(e.episode_id.to_string(), "1");
    assert_eq!(e.trajectory_id.as_ref().unwrap().to_string(), "10");
    assert_eq!(e.scene_id, SCENE_ID);
    assert_eq!(e.start_position, [1.5, FLOOR_H, -2.5]);
    assert_eq!(e.start_rotation, FACE_X);
    assert_eq!(e.info.as_ref().unwrap().geodesic_distance, Some(5.5));
    assert_eq!(e.goals[0].position, [7.0, FLOOR_H, -2.5]);
    assert_eq!(e.goals[0].radius, Some(3.0));
    assert!(e.instruction.instruction_text.starts_with("Walk straight"));
    assert_eq!(
        e.instruction.instruction_tokens.as_deref(),
        Some(&[7, 3, 1, 9][..])
    );
    assert_eq!(e.reference_path.as_ref().unwrap().len(), 3);
    let gt = read_gt(&r2r_gt).unwrap();
    assert_eq!(gt["1"].locations.len(), 3);
    assert_eq!(gt["1"].actions, vec![1, 1, 1, 0]);
    assert_eq!(gt["1"].forward_steps, Some(22));
}

#[test]
fn rxr_file_every_field() {
    let d = tempdir("read-rxr");
    let [_, _, rxr, ..] = write_all(&d);
    let f = read_vln(&rxr).unwrap();
    assert_eq!(f.format, VlnFormat::Rxr);
    assert_eq!(f.vocab_words, None);
    let i = &f.episodes[1].instruction;
    assert_eq!(i.instruction_id.as_ref().unwrap().to_string(), "i101");
    assert_eq!(i.language.as_deref(), Some("en-IN"));
    assert_eq!(i.annotator_id.as_ref().unwrap().to_string(), "a7");
    assert_eq!(i.edit_distance, Some(0.12));
    let words = i.timed_instruction.as_ref().unwrap();
    assert_eq!(words[0].word, "walk");
    assert_eq!(
        (words[0].start_time, words[0].end_time),
        (Some(0.5), Some(0.8))
    );
    assert_eq!(words[1].end_time, None);
}

#[test]
fn objectnav_and_ovon_files_every_field() {
    let d = tempdir("read-objnav");
    let [.., objnav, ovon] = write_all(&d);
    let files = read_split(&objnav).unwrap();
    assert_eq!(files.len(), 2, "the split file and content/House.json.gz");
    assert!(files[0].episodes.is_empty());
    let content = &files[1];
    let (index, e) = &content.episodes[1];
    assert_eq!(*index, 1);
    assert_eq!(e.episode_id.to_string(), "1");
    assert_eq!(e.object_category, "bed");
    assert_eq!(e.start_rotation, FACE_Y);
    let info = e.info.as_ref().unwrap();
    assert_eq!(info.geodesic_distance, Some(6.2));
    assert_eq!(info.euclidean_distance, Some(6.0));
    assert_eq!(
        info.closest_goal_object_id.as_ref().unwrap().to_string(),
        "6"
    );
    assert_eq!(e.children_object_categories, None);
    let chairs = &content.goals_by_category["House.basis.glb_chair"];
    assert_eq!(chairs[0].object_id.to_string(), "6");
    assert_eq!(chairs[0].object_category.as_deref(), Some("chair"));
    assert_eq!(chairs[0].position, [8.0, FLOOR_H + 0.45, -1.5]);
    let vp = &chairs[0].view_points[0];
    assert_eq!(vp.agent_state.position, [7.4, FLOOR_H, -1.5]);
    assert_eq!(vp.agent_state.rotation, Some(FACE_Y));
    assert_eq!(vp.iou, Some(0.4));
    assert_eq!(vp.radius, None);

    let content =
        read_objectnav_file(&ovon.parent().unwrap().join("content/House.json.gz")).unwrap();
    let (_, e) = &content.episodes[1];
    assert_eq!(
        e.children_object_categories.as_deref(),
        Some(&["chair".to_string()][..])
    );
    assert_eq!(
        content.goals_by_category["House.basis.glb_seat"][0].view_points[0].radius,
        Some(0.3)
    );
}

fn request(
    kind: ImportKind,
    episodes: &std::path::Path,
    scenes: &std::path::Path,
    out: &std::path::Path,
) -> ImportRequest {
    ImportRequest {
        kind,
        episodes: episodes.to_path_buf(),
        scenes: scenes.to_path_buf(),
        out: out.to_path_buf(),
        episodes_list: None,
        sample: None,
        seed: 0,
        up: None,
    }
}

#[test]
fn r2r_import_writes_scenarios_in_our_frame() {
    let d = tempdir("imp-r2r");
    let [r2r, r2r_gt, ..] = write_all(&d);
    touch_scene(&d.join("scenes"), SCENE_ID);
    let out = d.join("suite");
    let kind = ImportKind::Vlnce {
        gt: Some(r2r_gt),
        languages: vec![],
    };
    let report = import(&request(kind, &r2r, &d.join("scenes"), &out)).unwrap();
    assert_eq!(report.format, "R2R-CE");
    assert_eq!(
        report.written,
        vec![
            ("r2r-1".into(), "r2r".into()),
            ("r2r-2".into(), "r2r".into())
        ]
    );
    let s = scenario::load(out.join("r2r-1.yaml")).unwrap();
    assert_eq!(s.task.kind, TaskKind::Instruction);
    assert_eq!(s.agent.start.at, [1.5, 2.5]);
    assert_eq!(s.agent.start.yaw, 0.0);
    assert_eq!(s.task.goal, Some([7.0, 2.5]));
    // nDTW's reference is the ground truth's locations, not the file's reference_path.
    assert_eq!(
        s.task.reference_path,
        Some(vec![[1.5, 2.5], [4.0, 2.5], [7.0, 2.5]])
    );
    assert_eq!(
        s.protocols,
        vec![ProtocolName::Vlnce, ProtocolName::VlnceNostop]
    );
    let mesh = s.world.mesh.as_ref().unwrap();
    assert_eq!(mesh.up, MeshUp::Y, "HM3D scenes are y up");
    assert_eq!(mesh.floor, FLOOR_H);
    assert!(mesh.file.ends_with(SCENE_ID) && std::path::Path::new(&mesh.file).is_absolute());
    let s2 = scenario::load(out.join("r2r-2.yaml")).unwrap();
    assert_eq!(
        s2.agent.start.yaw, 90.0,
        "habitat's identity rotation faces our +y"
    );
    let suite = std::fs::read_to_string(out.join("suite.yaml")).unwrap();
    for needle in [
        "trajectory_id: '10'",
        "geodesic_m: 5.5",
        "gt_forward_steps: 22",
        "family: r2r",
        "generator: harnessvln-import-1",
    ] {
        assert!(suite.contains(needle), "{needle} in\n{suite}");
    }
}

#[test]
fn rxr_import_keeps_the_asked_languages() {
    let d = tempdir("imp-rxr");
    let [_, _, rxr, rxr_gt, ..] = write_all(&d);
    touch_scene(&d.join("scenes"), SCENE_ID);
    let out = d.join("suite");
    let kind = ImportKind::Vlnce {
        gt: Some(rxr_gt),
        languages: vec!["en-US".into(), "en-IN".into()],
    };
    let report = import(&request(kind, &rxr, &d.join("scenes"), &out)).unwrap();
    assert_eq!(report.format, "RxR-CE");
    let ids: Vec<&str> = report.written.iter().map(|(id, _)| id.as_str()).collect();
    assert_eq!(ids, ["rxr-100", "rxr-101"]);
    assert!(
        report
            .notes
            .iter()
            .any(|n| n.starts_with("1 episode(s) left out")),
        "{:?}",
        report.notes
    );
    let suite = std::fs::read_to_string(out.join("suite.yaml")).unwrap();
    for needle in [
        "language: en-IN",
        "instruction_id: i101",
        "annotator_id: a7",
        "edit_distance: 0.12",
        "timed_words: 2",
        "- en-US",
    ] {
        assert!(suite.contains(needle), "{needle} in\n{suite}");
    }
}

#[test]
fn language_filter_on_r2r_is_refused() {
    let d = tempdir("imp-r2r-lang");
    let [r2r, ..] = write_all(&d);
    touch_scene(&d.join("scenes"), SCENE_ID);
    let kind = ImportKind::Vlnce {
        gt: None,
        languages: vec!["en-US".into()],
    };
    let err = import(&request(kind, &r2r, &d.join("scenes"), &d.join("suite"))).unwrap_err();
    assert!(
        err.to_string().contains("--language applies to RxR files"),
        "{err}"
    );
}

#[test]
fn objectnav_import_labels_every_object_and_keeps_goal_view_points() {
    let d = tempdir("imp-objnav");
    let [.., objnav, _] = write_all(&d);
    touch_scene(&d.join("scenes"), SCENE_ID);
    let out = d.join("suite");
    let report = import(&request(
        ImportKind::Objectnav,
        &objnav,
        &d.join("scenes"),
        &out,
    ))
    .unwrap();
    assert_eq!(report.format, "ObjectNav");
    assert!(
        report
            .notes
            .iter()
            .any(|n| n
                .starts_with("1 view point(s) on another floor than their episode's start, kept")),
        "{:?}",
        report.notes
    );
    let s = scenario::load(out.join("objnav-House-0.yaml")).unwrap();
    assert_eq!(s.task.target.as_deref(), Some("chair"));
    assert_eq!(
        s.protocols,
        vec![ProtocolName::ObjectnavPaper, ProtocolName::ObjectnavHabitat]
    );
    let labels = &s.world.mesh.as_ref().unwrap().labels;
    let cats: Vec<&str> = labels.iter().map(|l| l.category.as_str()).collect();
    assert_eq!(
        cats,
        ["bed", "chair", "chair", "sofa"],
        "every object of the scene, for the detector"
    );
    let chair = labels
        .iter()
        .find(|l| l.id.as_deref() == Some("6"))
        .unwrap();
    assert_eq!(chair.at, [8.0, 1.5]);
    assert_eq!(chair.z, 0.45);
    // The view point on the floor above is kept, with its floor's height above the start's.
    assert_eq!(chair.view_points, vec![[7.4, 1.5], [8.0, 0.9], [8.0, 0.9]]);
    assert_eq!(chair.view_points_z, vec![0.0, 0.0, 2.9]);
    assert!(
        labels
            .iter()
            .filter(|l| l.category != "chair")
            .all(|l| l.view_points.is_empty())
    );
    assert_eq!(s.goal_positions(), vec![[8.0, 1.5], [8.6, 3.8]]);
    let suite = std::fs::read_to_string(out.join("suite.yaml")).unwrap();
    for needle in [
        "geodesic_m: 6.2",
        "euclidean_m: 6.0",
        "closest_goal_object_id: '6'",
        "family: objectnav",
    ] {
        assert!(suite.contains(needle), "{needle} in\n{suite}");
    }
}

#[test]
fn ovon_import_counts_children_and_merges_an_object_listed_twice() {
    let d = tempdir("imp-ovon");
    let [.., ovon] = write_all(&d);
    touch_scene(&d.join("scenes"), SCENE_ID);
    let out = d.join("suite");
    let report = import(&request(
        ImportKind::Objectnav,
        &ovon,
        &d.join("scenes"),
        &out,
    ))
    .unwrap();
    assert_eq!(report.format, "HM3D-OVON");
    let s = scenario::load(out.join("ovon-House-1.yaml")).unwrap();
    assert_eq!(s.task.target.as_deref(), Some("seat"));
    assert_eq!(s.task.aliases, vec!["chair".to_string()]);
    let labels = &s.world.mesh.as_ref().unwrap().labels;
    let sofa = labels
        .iter()
        .find(|l| l.id.as_deref() == Some("5"))
        .unwrap();
    assert_eq!(
        (sofa.category.as_str(), sofa.aliases.clone()),
        ("couch", vec!["seat".to_string()])
    );
    // Goals: the seat (the couch object) and, as a child category, both chairs.
    let mut goals = s.goal_positions();
    goals.sort_by(|a, b| a.partial_cmp(b).unwrap());
    assert_eq!(goals, vec![[2.0, 0.8], [8.0, 1.5], [8.6, 3.8]]);
    assert!(
        sofa.view_points.len() == 2
            && labels
                .iter()
                .filter(|l| l.category == "chair")
                .all(|l| !l.view_points.is_empty())
    );
    let suite = std::fs::read_to_string(out.join("suite.yaml")).unwrap();
    assert!(
        suite.contains("family: ovon") && suite.contains("children_object_categories:"),
        "{suite}"
    );
}

#[test]
fn scene_up_defaults_follow_the_dataset_and_can_be_forced() {
    let d = tempdir("imp-up");
    let mp3d = "mp3d/17DRP5sb8fy/17DRP5sb8fy.glb";
    let mut doc = r2r_episodes();
    doc["episodes"][0]["scene_id"] = mp3d.into();
    doc["episodes"].as_array_mut().unwrap().truncate(1);
    let file = d.join("val.json.gz");
    write_gz(&file, &doc);
    touch_scene(&d.join("scenes"), mp3d);
    let kind = ImportKind::Vlnce {
        gt: None,
        languages: vec![],
    };
    import(&request(
        kind.clone(),
        &file,
        &d.join("scenes"),
        &d.join("a"),
    ))
    .unwrap();
    let s = scenario::load(d.join("a/r2r-1.yaml")).unwrap();
    assert_eq!(
        s.world.mesh.unwrap().up,
        MeshUp::Z,
        "MP3D meshes are stored z up"
    );
    let mut req = request(kind, &file, &d.join("scenes"), &d.join("b"));
    req.up = Some(MeshUp::Y);
    import(&req).unwrap();
    assert_eq!(
        scenario::load(d.join("b/r2r-1.yaml"))
            .unwrap()
            .world
            .mesh
            .unwrap()
            .up,
        MeshUp::Y
    );
}
