//! The Leptos components (wasm32 only). Components hold signals and markup; logic lives in
//! [`crate::sim`], [`crate::controls`], [`crate::edits`], [`crate::share`] and [`crate::chart`].

mod accuracy_panel;
mod advanced_panel;
mod app;
mod canvas;
mod canvas_backend;
mod chart_canvas;
mod choice_select;
mod clock;
mod comparison;
mod dispersion_panel;
mod display_options;
mod events_table;
mod example_picker;
mod field_control;
mod files;
mod ground_views;
mod help;
mod integrator_select;
mod key_figures;
mod labeled_number;
mod launch_controls;
mod lift_advice;
pub mod link;
mod motor_picker;
mod number_box;
mod panic_banner;
mod parachute_controls;
mod persistence;
mod readout;
mod report_panel;
mod resize;
mod result_actions;
mod samples_table;
mod scenario_io;
mod settled;
mod shape_panel;
mod share_controls;
mod stages_editor;
mod state;
mod summary_panel;
mod sweep_panel;
mod tool_canvas;
mod unfolded;

pub use app::{App, Page};
pub use canvas_backend::Canvas2dBackend;
pub use persistence::Restored;
pub use state::AppState;

/// Starts the app in the page: installs the panic banner, removes the loading notice and
/// mounts [`App`] to `<body>`.
pub fn start() {
    panic_banner::install();
    // A link's rocket is inflated by the browser, asynchronously: the page mounts once it is
    // read (the loading notice stays until then).
    wasm_bindgen_futures::spawn_local(async {
        let restored = persistence::restore().await;
        panic_banner::remove_loading_notice();
        leptos::mount::mount_to_body(move || leptos::view! { <App restored=restored /> });
    });
}
