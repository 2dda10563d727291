//! The simulation core: a rocket flying under thrust, quadratic drag and weight, straight up
//! or from a tilted rail into wind.
//!
//! Pure Rust with no web dependencies: the same code runs natively (tests, benchmarks) and in
//! WebAssembly (the app). All quantities are SI and every dimensional name carries its unit.
//! The model is the one of the original student report (`shared/reference/original-report.md`)
//! with its defects fixed: drag opposes velocity, the rocket rests on the pad until thrust
//! exceeds weight, and liftoff, burnout, apogee and landing are events located in time.

pub mod angles;
pub mod atmosphere;
pub mod barrowman;
pub mod decimal;
pub mod dopri5;
pub mod drag;
pub mod ejection;
pub mod gravity;
pub mod launch;
pub mod limits;
pub mod member;
pub mod motor;
pub mod ode;
pub mod recovery;
pub mod report_algorithm;
pub mod scenario;
pub mod shape;

mod constants;
mod dynamics;
mod error;
mod events;
mod figures;
mod flight;
mod flying;
mod format;
mod inputs;
mod integrator;
mod laws;
mod motion;
mod peaks;
mod read;
mod recorder;
mod simulate;
mod spatial;
mod state;
mod stepper;
mod summary;
mod tagged;
mod turning;
mod validate;
mod vehicle;

pub use constants::{AIR_DENSITY_KG_M3, GRAVITY_M_S2, MAX_ADAPTIVE_ATTEMPTS, MAX_STEPS};
pub use error::check;
pub use error::{Carried, Divergence, Problem, ScenarioError};
pub use figures::MotorFigures;
pub use flight::{
    distinct_figures, interpolated, no_liftoff_sentence, no_liftoff_when, Compared, Event,
    EventKind, Flight, Outcome, Sample, Track,
};
pub use format::{format_duration, format_number, format_significant, format_with_unit};
pub use inputs::Inputs;
pub use integrator::Integrator;
pub use launch::{Launch, Wind, WindProfile};
pub use member::Member;
pub use ode::{OdeState, System};
pub use read::ReadError;
pub use scenario::{
    DispersionOutcome, DispersionRecord, IntegratorSettings, LandingSpread, MotorSpec, Scenario,
    Spread, Stage, Units, MAX_PINNED,
};
pub use simulate::{simulate, simulate_scenario, simulate_scenario_keeping};
pub use summary::{
    EventState, Summary, Warning, SAFE_DEPLOYMENT_SPEED_M_S, SAFE_RAIL_EXIT_SPEED_M_S,
};
