//! The dashboard renders all seven panels with content, survives degenerate
//! input, and its frames turn into a GIF.

use crate::fixtures::dashboard_fixture::{dashboard_input, two_room_grid};
use harnessvln::report::{
    DASHBOARD_HEIGHT, DASHBOARD_WIDTH, DashboardInput, MapGrid, RgbView, TodoView,
    render_dashboard, write_gif,
};
use image::RgbImage;

/// Share of distinct colours in a region, as a crude "something is drawn here" test.
fn distinct_colors(img: &RgbImage, x: u32, y: u32, w: u32, h: u32) -> usize {
    let mut seen = std::collections::HashSet::new();
    for yy in y..y + h {
        for xx in x..x + w {
            seen.insert(img.get_pixel(xx, yy).0);
        }
    }
    seen.len()
}

#[test]
fn fixture_dashboard_has_content_in_every_panel() {
    let img = render_dashboard(&dashboard_input());
    assert_eq!(img.dimensions(), (DASHBOARD_WIDTH, DASHBOARD_HEIGHT));
    let out = std::env::temp_dir().join("harnessvln-dashboard-fixture.png");
    img.save(&out).expect("save dashboard PNG");
    let reread = image::open(&out).expect("reopen PNG").to_rgb8();
    assert_eq!(reread.dimensions(), (DASHBOARD_WIDTH, DASHBOARD_HEIGHT));
    // Panel bodies (below their title bars): status, rgb, task, map, legend, harness, todos.
    let regions = [
        ("run status", 40, 12, 800, 40),
        ("rgb", 20, 110, 480, 330),
        ("task", 20, 540, 480, 100),
        ("map", 550, 110, 460, 440),
        ("legend", 550, 640, 460, 120),
        ("harness", 1050, 110, 480, 300),
        ("todos", 1050, 540, 480, 300),
    ];
    for (name, x, y, w, h) in regions {
        let n = distinct_colors(&reread, x, y, w, h);
        assert!(n > 8, "panel {name} looks empty: {n} colours");
    }
}

#[test]
fn map_panel_shows_the_grid_and_the_agent() {
    let input = dashboard_input();
    let with = render_dashboard(&input);
    let mut no_map = input.clone();
    no_map.map = Default::default();
    let without = render_dashboard(&no_map);
    let differing = (550..1010)
        .flat_map(|x| (110..550).map(move |y| (x, y)))
        .filter(|&(x, y)| with.get_pixel(x, y) != without.get_pixel(x, y))
        .count();
    assert!(
        differing > 20_000,
        "map panel barely changed: {differing} px"
    );
}

#[test]
fn degenerate_inputs_do_not_panic() {
    let empty = render_dashboard(&DashboardInput::default());
    assert_eq!(empty.dimensions(), (DASHBOARD_WIDTH, DASHBOARD_HEIGHT));

    let mut bad = dashboard_input();
    bad.rgb = RgbView {
        width: 640,
        height: 480,
        rgb: vec![0; 10],
        box_px: Some([f64::NAN, 0.0, 1e30, -5.0]),
        box_label: String::new(),
    };
    bad.map.grid = MapGrid {
        width: 10,
        height: 10,
        cell_m: 0.0,
        origin: [f64::NAN, 0.0],
        cells: vec![1; 3],
    };
    bad.map.trajectory = (0..10_000)
        .map(|k| [f64::from(k) * 0.01, (f64::from(k) * 0.1).sin()])
        .collect();
    bad.map.trajectory.push([f64::INFINITY, f64::NAN]);
    bad.map.path = vec![[1e300, -1e300], [0.0, 0.0]];
    bad.harness.decision = "x".repeat(50_000);
    bad.task.text = "word ".repeat(10_000);
    bad.todos = (0..500)
        .map(|k| TodoView {
            id: format!("todo-{k}"),
            text: "\u{1F600} emoji and\ttabs\n".repeat(20),
            status: "weird".into(),
            evidence_ids: vec!["ob-1".into(); 300],
        })
        .collect();
    let img = render_dashboard(&bad);
    assert_eq!(img.dimensions(), (DASHBOARD_WIDTH, DASHBOARD_HEIGHT));

    let mut zero = dashboard_input();
    zero.rgb = RgbView {
        width: 0,
        height: 0,
        rgb: vec![],
        box_px: Some([0.0, 0.0, 10.0, 10.0]),
        box_label: String::new(),
    };
    zero.map.grid = MapGrid::default();
    let _ = render_dashboard(&zero);
}

#[test]
fn dashboard_frames_become_a_gif() {
    let dir = std::env::temp_dir().join(format!("harnessvln-gif-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp dir");
    let mut paths = Vec::new();
    for k in 0..3u32 {
        let mut input = dashboard_input();
        input.status.step = 10 * k;
        input.map.agent = Some(harnessvln::state::Pose2::new(
            2.0 + f64::from(k),
            2.0,
            0.3 * f64::from(k),
        ));
        let p = dir.join(format!("step-{k:04}.png"));
        render_dashboard(&input).save(&p).expect("save frame");
        paths.push(p);
    }
    let out = dir.join("dashboard.gif");
    write_gif(&paths, &out).expect("gif");
    let dec = image::codecs::gif::GifDecoder::new(std::io::BufReader::new(
        std::fs::File::open(&out).expect("open gif"),
    ))
    .expect("decode gif");
    use image::AnimationDecoder;
    let frames = dec.into_frames().collect_frames().expect("frames");
    assert_eq!(frames.len(), 3);
    assert!(frames[0].buffer().width() <= harnessvln::report::GIF_MAX_WIDTH);
    assert!(write_gif(&[], &out).is_err());
    assert!(write_gif(&[dir.join("missing.png")], &out).is_err());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn long_texts_are_wrapped_and_clipped_inside_their_panels() {
    let mut input = dashboard_input();
    input.task.kind = "instruction".into();
    input.task.text = "Walk out of the bedroom, turn left and go down the hallway past the bathroom. \
        Enter the kitchen, pass the island on its right side and stop in front of the fridge next to \
        the glass door. "
        .repeat(6);
    input.harness.decision =
        "the planner re-proposed navigate_to after a rejected stop; ".repeat(12);
    input.todos = (1..=12)
        .map(|k| TodoView {
            id: format!("todo-{k}"),
            text: format!("subgoal number {k} with a fairly long description of where to go next"),
            status: ["completed", "active", "pending", "failed"][k % 4].into(),
            evidence_ids: vec![format!("ob-{k:06}"), format!("ev-{k:06}")],
        })
        .collect();
    let img = render_dashboard(&input);
    let out = std::env::temp_dir().join("harnessvln-dashboard-long.png");
    img.save(&out).expect("save");
    // The gaps between panels stay background: nothing spilled out of a panel.
    let bg = *img.get_pixel(2, 450);
    for y in 0..DASHBOARD_HEIGHT {
        assert_eq!(*img.get_pixel(2, y), bg, "left margin drawn over at y={y}");
        assert_eq!(
            *img.get_pixel(DASHBOARD_WIDTH - 3, y),
            bg,
            "right margin drawn over at y={y}"
        );
    }
    for x in 0..DASHBOARD_WIDTH {
        assert_eq!(
            *img.get_pixel(x, DASHBOARD_HEIGHT - 3),
            bg,
            "bottom margin drawn over at x={x}"
        );
    }
}

/// The map panel body in dashboard pixels (layout: middle column, under its title bar).
const MAP_BODY: (u32, u32, u32, u32) = (544, 136, 484, 484);

/// The two-room house (9 x 4 m) inside a 20 x 20 m grid that is mostly unexplored, as the
/// harness allocates it.
fn house_in_a_large_grid() -> MapGrid {
    let house = two_room_grid();
    let (w, h) = (400u32, 400u32);
    let (ox, oy) = (100u32, 160u32);
    let mut cells = vec![0u8; (w * h) as usize];
    for j in 0..house.height {
        for i in 0..house.width {
            cells[((j + oy) * w + i + ox) as usize] = house.cells[(j * house.width + i) as usize];
        }
    }
    MapGrid {
        width: w,
        height: h,
        cell_m: house.cell_m,
        origin: [-f64::from(ox) * house.cell_m, -f64::from(oy) * house.cell_m],
        cells,
    }
}

#[test]
fn map_is_fitted_to_the_explored_area_and_keeps_its_scale_bar() {
    let mut input = dashboard_input();
    input.map.grid = house_in_a_large_grid();
    let img = render_dashboard(&input);
    let (bx, by, bw, bh) = MAP_BODY;
    // Explored free space is drawn in this colour; find how much of the panel it spans.
    let free = image::Rgb([252u8, 252, 250]);
    let (mut x0, mut x1) = (u32::MAX, 0);
    for y in by..by + bh {
        for x in bx..bx + bw {
            if *img.get_pixel(x, y) == free {
                x0 = x0.min(x);
                x1 = x1.max(x);
            }
        }
    }
    assert!(x0 < x1, "no explored space drawn");
    let share = f64::from(x1 - x0) / f64::from(bw);
    // 7.5 m explored of a 9 m + margins window: about three quarters of the width (the whole
    // 20 m grid would give under 40 %).
    assert!(
        share > 0.65,
        "explored area spans only {:.0} % of the panel",
        share * 100.0
    );
    assert!(x0 > bx + 10, "no margin left of the explored area");
    // The scale bar's white label box and its dark bar, bottom left.
    assert_eq!(
        *img.get_pixel(bx + 10, by + bh - 30),
        image::Rgb([255, 255, 255])
    );
    let dark = (bx + 12..bx + 40)
        .filter(|&x| img.get_pixel(x, by + bh - 14).0.iter().all(|&c| c < 80))
        .count();
    assert!(dark > 20, "scale bar missing: {dark} dark pixels");
}

fn differing(a: &RgbImage, b: &RgbImage, ys: std::ops::Range<u32>) -> usize {
    ys.flat_map(|y| (0..DASHBOARD_WIDTH).map(move |x| (x, y)))
        .filter(|&(x, y)| a.get_pixel(x, y) != b.get_pixel(x, y))
        .count()
}

#[test]
fn long_actions_are_wrapped_not_cut() {
    // The end of the action must reach the image: changing only its last word changes pixels.
    let render = |action: &str| {
        let mut input = dashboard_input();
        input.status.action = action.to_string();
        input.task.action = action.to_string();
        render_dashboard(&input)
    };
    let medium = "navigate_to target=[7.25, 2.85], standoff_m=0.60, todo_id=todo-1, \
                  reason=the chair seen in the kitchen, place=pl-0003";
    let a = render(&format!("{medium} alpha"));
    let b = render(&format!("{medium} omega"));
    assert!(differing(&a, &b, 0..96) > 20, "status bar cut the action");
    let long = "navigate_to waypoints=[1.25, 2.50], [3.75, 2.50], [5.00, 2.25], [6.25, 2.00], \
                [7.50, 1.75], [8.75, 1.50] note=through the door into the kitchen and along the \
                counter, keeping clear of the island; then turn towards the window where the \
                chair was last grounded "
        .repeat(2);
    let a = render(&format!("{long} alpha"));
    let b = render(&format!("{long} omega"));
    // Panel 6 (task and action) sits in the left column under the RGB panel.
    assert!(
        differing(&a, &b, 480..DASHBOARD_HEIGHT) > 20,
        "panel 6 cut the action"
    );
}
