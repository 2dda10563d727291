//! Rocket flight simulator.
//!
//! Three layers, one direction: `ui → chart → sim`.
//! - [`sim`]: the pure-Rust simulation core (no web dependencies), SI units throughout.
//! - [`controls`]: the page's controls as views over the scenario, slider scales, typed numbers,
//!   and which control owns each member the core's errors name.
//! - [`edits`]: the page's edits of the scenario (motors, stages, parachute, drag model).
//! - [`presets`]: the example rockets, embedded from `scenarios/`.
//! - [`share`]: the scenario in a link and in the browser's storage.
//! - [`chart`]: plotters drawing, generic over any `DrawingBackend`.
//! - `ui` (wasm32 only): the Leptos components.

pub mod chart;
pub mod controls;
pub mod edits;
pub mod presets;
pub mod share;
pub mod sim;

#[cfg(target_arch = "wasm32")]
pub mod ui;
