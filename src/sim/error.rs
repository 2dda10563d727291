//! Typed input errors: each names the field to change and says how.

use super::constants::MAX_STEPS;
use super::format::format_number;
use super::inputs::Field;
use thiserror::Error;

/// Why a set of inputs cannot be simulated. [`InputError::field`] names the field to fix.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum InputError {
    /// A value is NaN or infinite.
    #[error("{} must be a finite number", field.label())]
    NotFinite {
        /// The offending field.
        field: Field,
    },
    /// A value is below zero.
    #[error("{} must not be negative (got {}{}); enter 0 or more", field.label(), format_number(*value), unit_suffix(*field))]
    Negative {
        /// The offending field.
        field: Field,
        /// The value entered.
        value: f64,
    },
    /// The fuel would weigh as much as the whole rocket or more.
    #[error("Fuel mass {} kg must be less than the initial mass {} kg, which includes the fuel", format_number(*fuel_kg), format_number(*initial_mass_kg))]
    FuelNotLessThanMass {
        /// Fuel mass entered, kg.
        fuel_kg: f64,
        /// Initial mass entered, kg.
        initial_mass_kg: f64,
    },
    /// Fuel that never burns would give thrust for ever.
    #[error("Burn rate must be more than 0 kg/s when there is fuel to burn")]
    ZeroBurnRate,
    /// The time step is not positive.
    #[error("Time step must be more than 0 s (got {} s)", format_number(*dt_s))]
    NonPositiveTimeStep {
        /// Time step entered, s.
        dt_s: f64,
    },
    /// The flight needs more integration steps than one simulation may take.
    #[error("Time step {} s is too small: this flight needs more than {} steps (stopped at t = {} s); use a larger time step", format_number(*dt_s), format_number(MAX_STEPS as f64), format_number(*stopped_at_s))]
    TooManySteps {
        /// Time step entered, s.
        dt_s: f64,
        /// Simulated time reached when the budget ran out, s.
        stopped_at_s: f64,
    },
    /// The adaptive integrator needs more steps than one simulation may take.
    #[error("This flight needs more than {} adaptive steps (stopped at t = {} s): it is too long or too stiff to simulate; use less drag area, more mass or a looser tolerance", format_number(MAX_STEPS as f64), format_number(*stopped_at_s))]
    TooLong {
        /// Simulated time reached when the budget ran out, s.
        stopped_at_s: f64,
    },
    /// A value the scenario checks reject (overflowing sums and the like).
    #[error("{}: {message}", field.label())]
    Invalid {
        /// The field to change.
        field: Field,
        /// What is wrong.
        message: String,
    },
    /// Any other problem (only reachable through a scenario the inputs cannot express).
    #[error("{message}")]
    Scenario {
        /// The scenario error's message.
        message: String,
    },
    /// The numbers grew without bound: the integration is unstable at this step.
    #[error("The flight diverged at t = {} s: time step {} s is too large for this rocket; use a smaller time step or a higher-order integrator", format_number(*at_s), format_number(*dt_s))]
    Diverged {
        /// Time step entered, s.
        dt_s: f64,
        /// Simulated time at which a value stopped being finite, s.
        at_s: f64,
    },
}

impl InputError {
    /// The field the user should change to fix the error.
    pub fn field(&self) -> Field {
        match self {
            InputError::NotFinite { field }
            | InputError::Negative { field, .. }
            | InputError::Invalid { field, .. } => *field,
            InputError::FuelNotLessThanMass { .. } => Field::FuelMass,
            InputError::ZeroBurnRate => Field::BurnRate,
            InputError::NonPositiveTimeStep { .. }
            | InputError::TooManySteps { .. }
            | InputError::TooLong { .. }
            | InputError::Diverged { .. }
            | InputError::Scenario { .. } => Field::TimeStep,
        }
    }
}

fn unit_suffix(field: Field) -> String {
    match field.unit() {
        "" => String::new(),
        unit => format!(" {unit}"),
    }
}

/// Why a scenario cannot be simulated. Messages name the scenario member to change.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ScenarioError {
    /// The file is of another format version.
    #[error(
        "scenario version {found} is not supported: this program reads version {}",
        super::scenario::SCENARIO_VERSION
    )]
    UnsupportedVersion {
        /// The version found.
        found: u32,
    },
    /// A member has an unusable value.
    #[error("{path}: {message}")]
    Invalid {
        /// The member, e.g. `stages[1].motor.name`.
        path: String,
        /// What is wrong and what is accepted.
        message: String,
    },
    /// The flight needs more integration steps or samples than one simulation may take.
    #[error("integrator.dt_s: time step {} s is too small: this flight needs more than {} steps (stopped at t = {} s); use a larger time step", format_number(*dt_s), format_number(MAX_STEPS as f64), format_number(*stopped_at_s))]
    TooManySteps {
        /// Time step (or output interval) given, s.
        dt_s: f64,
        /// Simulated time reached when the budget ran out, s.
        stopped_at_s: f64,
    },
    /// The adaptive integrator needs more steps than one simulation may take.
    #[error("integrator: this flight needs more than {} adaptive steps (stopped at t = {} s): it is too long or too stiff; use less drag area, more mass or a looser tolerance", format_number(MAX_STEPS as f64), format_number(*stopped_at_s))]
    TooLong {
        /// Simulated time reached when the budget ran out, s.
        stopped_at_s: f64,
    },
    /// The integration became unstable or could not meet its tolerance.
    #[error("integrator: the flight could not be integrated past t = {} s ({reason}); use a smaller time step, a higher-order method, or a looser tolerance", format_number(*at_s))]
    Diverged {
        /// Time step given, s.
        dt_s: f64,
        /// Simulated time at which integration failed, s.
        at_s: f64,
        /// What went wrong.
        reason: String,
    },
}

impl ScenarioError {
    /// An [`ScenarioError::Invalid`] for `path`.
    pub fn invalid(path: impl Into<String>, message: impl Into<String>) -> ScenarioError {
        ScenarioError::Invalid { path: path.into(), message: message.into() }
    }
}

impl From<ScenarioError> for InputError {
    /// The report-level error for a scenario built from [`Inputs`](super::Inputs) (which
    /// [`Inputs::validate`](super::Inputs::validate) has already checked).
    fn from(error: ScenarioError) -> InputError {
        match error {
            ScenarioError::TooManySteps { dt_s, stopped_at_s } => {
                InputError::TooManySteps { dt_s, stopped_at_s }
            }
            ScenarioError::TooLong { stopped_at_s } => InputError::TooLong { stopped_at_s },
            ScenarioError::Invalid { path, message } => {
                InputError::Invalid { field: field_for_path(&path), message }
            }
            ScenarioError::Diverged { dt_s, at_s, .. } => InputError::Diverged { dt_s, at_s },
            other => InputError::Scenario { message: other.to_string() },
        }
    }
}

/// The report field behind a member of a scenario built from [`Inputs`](super::Inputs).
fn field_for_path(path: &str) -> Field {
    let member = path.rsplit('.').next().unwrap_or(path);
    match member {
        "area_m2" => Field::Area,
        "drag" | "cd" => Field::DragCoefficient,
        "thrust_n" => Field::Thrust,
        "fuel_mass_kg" => Field::FuelMass,
        "burn_rate_kg_s" => Field::BurnRate,
        "dt_s" | "rtol" | "atol" => Field::TimeStep,
        _ => Field::InitialMass,
    }
}
