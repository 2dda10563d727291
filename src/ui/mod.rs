//! The Leptos components (wasm32 only). Components hold signals and markup; logic lives in
//! [`crate::sim`], [`crate::controls`] and [`crate::chart`].

mod app;
mod canvas;
mod chart_canvas;
mod field_control;
mod integrator_select;
mod panic_banner;
mod state;
mod summary_panel;

pub use app::App;
pub use state::{AppState, SharedFlight, SharedPlot};

/// Starts the app in the page: installs the panic banner, removes the loading notice and
/// mounts [`App`] to `<body>`.
pub fn start() {
    panic_banner::install();
    panic_banner::remove_loading_notice();
    leptos::mount::mount_to_body(App);
}
