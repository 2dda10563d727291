//! Rocket flight simulator.
//!
//! Three layers, one direction: `ui → chart → sim`.
//! - [`sim`]: the pure-Rust simulation core (no web dependencies), SI units throughout.
//! - [`controls`]: the input specifications (ranges, units, slider scales) the UI presents.
//! - [`model_choices`]: the app's advanced model choices, turned into a scenario.
//! - [`chart`]: plotters drawing, generic over any `DrawingBackend`.
//! - `ui` (wasm32 only): the Leptos components.

pub mod chart;
pub mod controls;
pub mod model_choices;
pub mod sim;

#[cfg(target_arch = "wasm32")]
pub mod ui;
