//! report subsystem: the per-decision dashboard image (and GIF), the self-contained
//! episode viewer HTML and the evaluation report HTML.

mod dashboard;
mod draw;
mod error;
mod gif;
mod layout;
mod map_panel;
mod panels;
mod text;

pub use dashboard::{
    CELL_FREE, CELL_OCCUPIED, CELL_UNKNOWN, CheckResult, DashboardInput, HarnessView, MapGrid,
    NavMapView, RgbView, RunStatus, StopCheckView, TaskView, TodoView, render_dashboard,
};
pub use error::ReportError;
pub use gif::{GIF_MAX_WIDTH, write_gif};
pub use layout::{HEIGHT as DASHBOARD_HEIGHT, WIDTH as DASHBOARD_WIDTH};
