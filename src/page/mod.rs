//! The page's rules, pure and tested natively: what the components of `ui` decide, apart from
//! their signals and markup, so that `cargo test` runs them (`ui` builds for wasm32 only).
//!
//! - [`editing`]: what an edit clears, what replacing the rocket keeps, which typed text goes
//!   stale, and the Cd–Mach table's shape that the drag coefficient scales.
//! - [`pinned`]: the pinned flights' simulations and looks, the pin button's words and the
//!   legend's names.
//! - [`dispersion`]: the dispersion panel's settings and its message about them;
//!   [`dispersion_run`]: when a run's result still stands, its histograms.
//! - [`accuracy`]: what "Is the time step small enough?" measures and says.
//! - [`lift_advice`]: what a motor too weak for the rocket can lift, and its example rocket.
//! - [`readout`]: the charts' readout's columns, with the horizontal figures off the vertical.
//! - [`ejection`]: the parachute's opening against apogee in words, and the delay to suggest.

pub mod accuracy;
pub mod dispersion;
pub mod dispersion_run;
pub mod editing;
pub mod ejection;
pub mod lift_advice;
pub mod pinned;
pub mod readout;
pub mod stability;
