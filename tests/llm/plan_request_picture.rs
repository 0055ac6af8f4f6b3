//! The README's picture of a plan request's images: one real LLM-planner episode (pybullet
//! world, loopback server) with the map image on every decision and a `recall` of the first
//! forward view; the request after the recall carries both, side by side in the picture.
//! `make docs-images` runs this with HARNESSVLN_DOCS_OUT=docs to write the PNG; otherwise it
//! only checks that the request carries both images.

use std::sync::{Arc, Mutex};

use crate::common::episode::{plan_reply, role_of};
use crate::common::fake_openai::Captured;

use super::map_recall::{
    Reply, decode, episode_with_map, image_after, recall_remembered, remember_first_forward,
};

#[test]
fn a_plan_request_carries_the_map_image_and_a_recalled_view() {
    let first = Arc::new(Mutex::new(String::new()));
    let remember = remember_first_forward(first.clone());
    let recall = recall_remembered(first.clone());
    let approach: Reply = Box::new(|_| plan_reply("approach target", false));
    let plans: Vec<Captured> = episode_with_map(
        "docs-picture",
        "every_decision",
        vec![remember, approach, recall],
    );
    assert!(plans.iter().all(|r| role_of(r) == "plan"));
    let after = &plans[3];
    let (_, map_url) = image_after(after, "Map of the explored area").expect("the map image");
    let (caption, view_url) = image_after(after, "Recalled").expect("the recalled view");
    let id = first.lock().unwrap().clone();
    assert!(caption.contains(&format!("[{id}]")), "{caption}");
    let map = decode(&map_url).to_rgb8();
    let view = decode(&view_url).to_rgb8();
    let h = map.height();
    let view = image::imageops::resize(
        &view,
        view.width() * h / view.height(),
        h,
        image::imageops::FilterType::Triangle,
    );
    let gap = 16;
    let mut canvas = image::RgbImage::from_pixel(
        map.width() + gap + view.width(),
        h,
        image::Rgb([255, 255, 255]),
    );
    image::imageops::overlay(&mut canvas, &map, 0, 0);
    image::imageops::overlay(&mut canvas, &view, (map.width() + gap) as i64, 0);
    if let Some(dir) = std::env::var_os("HARNESSVLN_DOCS_OUT") {
        let path = std::path::Path::new(&dir).join("plan-request-images.png");
        canvas.save(&path).expect("write the docs picture");
    }
}
