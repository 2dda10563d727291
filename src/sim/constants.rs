//! Physical constants of the report's model and the core's work bound.

/// Standard gravitational acceleration, m/s².
///
/// The report's value (`Gravitational_acceleration = 9.81`), the standard gravity
/// g₀ = 9.80665 m/s² (CGPM 1901, BIPM SI Brochure 9th ed., 2019) rounded to three figures.
pub const GRAVITY_M_S2: f64 = 9.81;

/// Air density, kg/m³, held constant with altitude.
///
/// The report's value (`Air_density = 1.225`): the sea-level density of the
/// U.S. Standard Atmosphere 1976 (NOAA/NASA/USAF, 1976, Table I), 1.2250 kg/m³.
pub const AIR_DENSITY_KG_M3: f64 = 1.225;

/// Most integration steps one simulation may take.
///
/// Bounds the work of one slider tick in the browser (about 1 000 000 RK4 steps take tens of
/// milliseconds in wasm): a time step so small that the flight needs more is rejected with
/// [`Problem::TooManySteps`](crate::Problem::TooManySteps) instead of hanging the tab.
/// The report's example at dt = 0.001 s needs about a quarter of it.
pub const MAX_STEPS: usize = 1_000_000;

/// Most step attempts (accepted or rejected) the adaptive method may make in one simulation.
///
/// Each attempt of Dormand–Prince evaluates the equations six times, a step of RK4 four: this
/// bounds the adaptive method's work by that of [`MAX_STEPS`] RK4 steps (a million attempts
/// of a stiff rocket in the standard atmosphere took 0.97 s natively, over the page's budget
/// of a second per input event).
pub const MAX_ADAPTIVE_ATTEMPTS: usize = 4 * MAX_STEPS / 6;
