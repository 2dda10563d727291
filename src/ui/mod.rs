//! The Leptos components (wasm32 only). Components hold signals and markup; logic lives in
//! [`crate::sim`], [`crate::controls`] and [`crate::chart`].

mod advanced_panel;
mod app;
mod canvas;
mod chart_canvas;
mod choice_number;
mod choice_select;
mod events_table;
mod field_control;
mod files;
mod integrator_select;
mod motor_picker;
mod panic_banner;
mod parachute_controls;
mod resize;
mod scenario_io;
mod stages_editor;
mod state;
mod summary_panel;
mod ui_error;

pub use app::App;
pub use state::{AppState, SharedFlight};
pub use ui_error::{ErrorTarget, UiError};

/// Starts the app in the page: installs the panic banner, removes the loading notice and
/// mounts [`App`] to `<body>`.
pub fn start() {
    panic_banner::install();
    panic_banner::remove_loading_notice();
    leptos::mount::mount_to_body(App);
}
