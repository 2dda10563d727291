//! Errors as the page shows them: a message and the control it belongs beside.

use crate::model_choices::ModelChoices;
use crate::sim::{format_number, Field, InputError, ScenarioError};

/// Where a message is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorTarget {
    /// Beside one of the report's seven inputs.
    Field(Field),
    /// Beside the motor choice.
    Motor,
    /// Beside the parachute settings.
    Parachute,
    /// Beside the upper stages.
    Stages,
    /// Above the summary.
    General,
}

/// A message for the page.
#[derive(Clone, Debug, PartialEq)]
pub struct UiError {
    /// Where it goes.
    pub target: ErrorTarget,
    /// What it says.
    pub message: String,
}

impl From<InputError> for UiError {
    fn from(error: InputError) -> UiError {
        UiError { target: ErrorTarget::Field(error.field()), message: error.to_string() }
    }
}

impl UiError {
    /// The message for a scenario built from the page's inputs and `choices`.
    pub fn from_scenario(error: ScenarioError, choices: &ModelChoices) -> UiError {
        let path = match &error {
            ScenarioError::Invalid { path, .. } => path.as_str(),
            _ => "integrator",
        };
        if path == "stages[0].dry_mass_kg" {
            let carried_kg =
                choices.motor.loaded_mass_kg().unwrap_or(0.0) + choices.upper_mass_kg();
            let what = if choices.upper_stages.is_empty() {
                "the motor's loaded mass"
            } else {
                "its motor and upper stages"
            };
            let message =
                format!("Initial mass must be more than {what}, {} kg", format_number(carried_kg));
            return UiError { target: ErrorTarget::Field(Field::InitialMass), message };
        }
        let target = if path.starts_with("stages[0].motor") {
            ErrorTarget::Motor
        } else if path.starts_with("stages") {
            ErrorTarget::Stages
        } else if path.starts_with("parachute") {
            ErrorTarget::Parachute
        } else if path.starts_with("integrator") {
            ErrorTarget::Field(Field::TimeStep)
        } else {
            ErrorTarget::General
        };
        UiError { target, message: InputError::from(error).to_string() }
    }
}
