//! report subsystem: the per-decision dashboard image (and GIF), the self-contained
//! episode viewer HTML, and the evaluation and ablation report HTML.

mod ablation_report;
mod budget;
mod dashboard;
mod dashboard_input;
mod decision_facts;
mod draw;
mod error;
mod eval_data;
mod eval_page;
mod eval_report;
mod files;
mod gif;
mod html;
mod human;
mod layout;
mod map_panel;
mod page;
mod panels;
mod planner_map;
mod provenance_view;
mod run_folder;
mod svg;
mod text;
mod viewer;

pub use ablation_report::write_ablation_report;
pub use dashboard::render_dashboard;
pub use dashboard_input::{
    CELL_FREE, CELL_OCCUPIED, CELL_UNKNOWN, CheckResult, DashboardInput, HarnessView, MapGrid,
    NavMapView, RgbView, RunStatus, StopCheckView, TaskView, TodoView,
};
pub use error::ReportError;
pub use eval_report::write_eval_report;
pub use files::{dashboard_frames, dashboard_path, save_dashboard, write_report};
pub use gif::{GIF_MAX_WIDTH, write_gif};
pub use html::{escape as escape_html, json_for_script};
pub use human::action_line;
pub use layout::{HEIGHT as DASHBOARD_HEIGHT, WIDTH as DASHBOARD_WIDTH};
pub use planner_map::{
    LabelKind, MapLabel, PlacedLabel, PlannerMap, PlannerMapInput, render_planner_map,
};
pub use viewer::write_episode_viewer;
