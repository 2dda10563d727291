//! The app's reactive state: one text signal per input, the integrator, and the simulation
//! derived from them.

use crate::controls::{ControlError, ControlSpec};
use crate::sim::{simulate, Field, Flight, InputError, Inputs, Integrator};
use leptos::prelude::*;
use std::sync::Arc;

/// A simulated flight shared between the summary and the charts without copying. Two values
/// are equal only when they are the same simulation, so comparing is O(1).
#[derive(Clone, Debug)]
pub struct SharedFlight(pub Arc<Flight>);

impl PartialEq for SharedFlight {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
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
    /// The simulation of the current inputs: `None` while some field does not parse.
    pub simulation: Memo<Option<Result<SharedFlight, InputError>>>,
    /// The flight on show: the current one, or the last valid one while the inputs are not.
    pub shown: Memo<Option<SharedFlight>>,
}

impl AppState {
    /// State holding `inputs`.
    pub fn new(inputs: Inputs) -> AppState {
        let fields = Field::ALL.map(|field| {
            let spec = ControlSpec::for_field(field);
            FieldState {
                spec,
                text: RwSignal::new(spec.format(inputs.get(field))),
            }
        });
        let integrator = RwSignal::new(inputs.integrator);
        let simulation = Memo::new(move |_| {
            let inputs = current_inputs(&fields, integrator.get())?;
            Some(simulate(&inputs).map(|flight| SharedFlight(Arc::new(flight))))
        });
        let shown =
            Memo::new(
                move |previous: Option<&Option<SharedFlight>>| match simulation.get() {
                    Some(Ok(flight)) => Some(flight),
                    _ => previous.cloned().flatten(),
                },
            );
        AppState {
            fields,
            integrator,
            simulation,
            shown,
        }
    }

    /// Puts every input back to `inputs`.
    pub fn reset(&self, inputs: Inputs) {
        for field in self.fields {
            field.set_value(inputs.get(field.spec.field));
        }
        self.integrator.set(inputs.integrator);
    }

    /// The message to show beside `field`, if any (tracks the inputs).
    pub fn error_for(&self, field: Field) -> Option<String> {
        let state = self.fields.iter().find(|f| f.spec.field == field)?;
        if let Err(error) = state.parsed() {
            return Some(error.to_string());
        }
        match self.simulation.get() {
            Some(Err(error)) if error.field() == field => Some(error.to_string()),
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
    let mut inputs = Inputs {
        integrator,
        ..Inputs::default()
    };
    for field in fields {
        inputs = inputs.with(field.spec.field, field.parsed().ok()?);
    }
    Some(inputs)
}
