//! The app's reactive state: one text signal per input, the integrator, the advanced model
//! choices, and the simulation derived from them.

use super::ui_error::{ErrorTarget, UiError};
use crate::controls::{ControlError, ControlSpec};
use crate::model_choices::ModelChoices;
use crate::sim::{simulate_scenario_keeping, Field, Flight, Inputs, Integrator};
use leptos::prelude::*;
use std::sync::Arc;

/// A simulated flight shared between the summary and the charts without copying. Two values
/// are equal only when they are the same simulation, so comparing is O(1).
#[derive(Clone, Debug)]
pub struct SharedFlight {
    /// The flight.
    pub flight: Arc<Flight>,
    /// How long `simulate` took in this browser, ms (shown to the benchmark).
    pub simulate_ms: f64,
}

impl PartialEq for SharedFlight {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.flight, &other.flight)
    }
}

/// Samples kept for display (between this and twice as many): several per device pixel of
/// the widest chart, far fewer than a fine time step makes (the summary still uses every step).
const DISPLAY_SAMPLES: usize = 8000;

/// Simulates `inputs` with `choices`, timing the core with `performance.now()`.
fn timed_simulation(inputs: &Inputs, choices: &ModelChoices) -> Result<SharedFlight, UiError> {
    // With a thrust-curve motor the fuel slider does not apply, so it cannot be at fault.
    let applicable = if choices.motor.uses_sliders() {
        *inputs
    } else {
        Inputs { fuel_mass_kg: 0.0, ..*inputs }
    };
    applicable.validate()?;
    let now = || web_sys::window().and_then(|w| w.performance()).map_or(0.0, |p| p.now());
    let started_ms = now();
    let scenario = choices.scenario(inputs);
    let flight = simulate_scenario_keeping(&scenario, Some(DISPLAY_SAMPLES))
        .map_err(|e| UiError::from_scenario(e, choices))?;
    Ok(SharedFlight { flight: Arc::new(flight), simulate_ms: now() - started_ms })
}

/// One input's control state: its spec and the text in its number box.
#[derive(Clone, Copy)]
pub struct FieldState {
    /// Range and scale of the control.
    pub spec: ControlSpec,
    /// The number box's text (the slider writes it too).
    pub text: RwSignal<String>,
}

impl FieldState {
    /// The typed value, or why it is not acceptable (tracks `text`).
    pub fn parsed(&self) -> Result<f64, ControlError> {
        self.spec.parse(&self.text.get())
    }

    /// Sets the value (as the slider does).
    pub fn set_value(&self, value: f64) {
        self.text.set(self.spec.format(value));
    }
}

/// Everything the components share. All members are `Copy` handles.
#[derive(Clone, Copy)]
pub struct AppState {
    /// The seven inputs, in the report's order.
    pub fields: [FieldState; 7],
    /// The integration method.
    pub integrator: RwSignal<Integrator>,
    /// The advanced model choices (the report's by default).
    pub choices: RwSignal<ModelChoices>,
    /// The simulation of the current inputs: `None` while some field does not parse.
    pub simulation: Memo<Option<Result<SharedFlight, UiError>>>,
    /// The flight on show: the current one, or the last valid one while the inputs are not.
    pub shown: Memo<Option<SharedFlight>>,
}

impl AppState {
    /// State holding `inputs`.
    pub fn new(inputs: Inputs) -> AppState {
        let fields = Field::ALL.map(|field| {
            let spec = ControlSpec::for_field(field);
            FieldState { spec, text: RwSignal::new(spec.format(inputs.get(field))) }
        });
        let integrator = RwSignal::new(inputs.integrator);
        let choices = RwSignal::new(ModelChoices::default());
        let simulation = Memo::new(move |_| {
            let inputs = current_inputs(&fields, integrator.get())?;
            Some(choices.with(|choices| timed_simulation(&inputs, choices)))
        });
        let shown =
            Memo::new(move |previous: Option<&Option<SharedFlight>>| match simulation.get() {
                Some(Ok(flight)) => Some(flight),
                _ => previous.cloned().flatten(),
            });
        AppState { fields, integrator, choices, simulation, shown }
    }

    /// Puts every input back to `inputs` and the report's models.
    pub fn reset(&self, inputs: Inputs) {
        self.apply(inputs, ModelChoices::default());
    }

    /// Sets every input and choice.
    pub fn apply(&self, inputs: Inputs, choices: ModelChoices) {
        for field in self.fields {
            field.set_value(inputs.get(field.spec.field));
        }
        self.integrator.set(inputs.integrator);
        self.choices.set(choices);
    }

    /// The scenario of the current inputs and choices, if every field parses.
    pub fn scenario(&self) -> Option<crate::sim::Scenario> {
        let inputs = current_inputs(&self.fields, self.integrator.get_untracked())?;
        Some(self.choices.with_untracked(|c| c.scenario(&inputs)))
    }

    /// The message to show beside `field`, if any (tracks the inputs).
    pub fn error_for(&self, field: Field) -> Option<String> {
        let state = self.fields.iter().find(|f| f.spec.field == field)?;
        if let Err(error) = state.parsed() {
            return Some(error.to_string());
        }
        self.error_at(ErrorTarget::Field(field))
    }

    /// The simulation's message for `target`, if any (tracks the inputs).
    pub fn error_at(&self, target: ErrorTarget) -> Option<String> {
        match self.simulation.get() {
            Some(Err(error)) if error.target == target => Some(error.message),
            _ => None,
        }
    }

    /// Whether the flight on show is not the one of the current inputs.
    pub fn showing_stale(&self) -> bool {
        !matches!(self.simulation.get(), Some(Ok(_)))
    }
}

/// The inputs if every field parses.
fn current_inputs(fields: &[FieldState; 7], integrator: Integrator) -> Option<Inputs> {
    let mut inputs = Inputs { integrator, ..Inputs::default() };
    for field in fields {
        inputs = inputs.with(field.spec.field, field.parsed().ok()?);
    }
    Some(inputs)
}
