//! The per-decision runtime dashboard (paper appendix "Runtime Dashboard and
//! Interpretation"): the renderer producing the seven-panel image from a `DashboardInput`.

use image::RgbImage;

use super::dashboard_input::DashboardInput;
use super::layout::{self, Layout};
use super::{map_panel, panels};

/// Render the seven-panel dashboard. Any input (empty, zero-size frame, huge
/// trajectories, NaN coordinates) yields an image of `layout::WIDTH x layout::HEIGHT`.
pub fn render_dashboard(input: &DashboardInput) -> RgbImage {
    let l = Layout::standard();
    let mut img = RgbImage::from_pixel(layout::WIDTH, layout::HEIGHT, layout::BACKGROUND);
    panels::run_status(&mut img, l.status, &input.status);
    panels::rgb(&mut img, l.rgb, &input.rgb);
    map_panel::map(&mut img, l.map, &input.map);
    map_panel::legend(&mut img, l.legend);
    panels::harness(&mut img, l.harness, &input.harness);
    panels::task(&mut img, l.task, &input.task);
    panels::todos(&mut img, l.todos, &input.todos);
    img
}
