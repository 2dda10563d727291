//! Rocket flight simulator.
//!
//! Three layers, one direction: `ui → chart → sim`.
//! - [`sim`]: the pure-Rust simulation core (no web dependencies), SI units throughout.
//! - [`controls`]: the page's controls as views over the scenario, slider scales, typed numbers,
//!   and which control owns each member the core's errors name.
//! - [`edits`]: the page's edits of the scenario (motors, stages, parachute, drag model).
//! - [`presets`]: the example rockets, embedded from `scenarios/`.
//! - [`share`]: the scenario in a link and in the browser's storage.
//! - [`compare`]: what a pinned flight changes, and the figures a comparison shows.
//! - [`page`]: the page's rules, apart from its signals and markup: what an edit clears, the
//!   pinned flights' looks, the teaching tools' settings and messages.
//! - [`units`]: SI or US customary units at the display edge.
//! - [`csv`]: a flight's time series as CSV (the command line's and the page's download).
//! - [`summary_rows`]: the flight summary's rows as the page shows them, in its units.
//! - [`analysis`]: what-if sweeps, dispersion and the integrator's accuracy.
//! - [`chart`]: plotters drawing, generic over any `DrawingBackend`.
//! - `ui` (wasm32 only): the Leptos components.

pub mod analysis;
pub mod chart;
pub mod compare;
pub mod controls;
pub mod csv;
pub mod edits;
pub mod page;
pub mod presets;
pub mod share;
pub use rocket_sim_core as sim;
pub mod summary_rows;
pub mod units;

#[cfg(target_arch = "wasm32")]
pub mod ui;
