//! The "advanced models" area: atmosphere, gravity, drag, motor, parachute, scenario files.

use super::choice_select::ChoiceSelect;
use super::motor_picker::MotorPicker;
use super::parachute_controls::ParachuteControls;
use super::scenario_io::ScenarioIo;
use super::stages_editor::StagesEditor;
use super::state::AppState;
use crate::sim::atmosphere::AtmosphereModel;
use crate::sim::gravity::GravityModel;
use crate::sim::Field;
use leptos::prelude::*;

/// The advanced model choices, one labelled control each.
#[component]
pub fn AdvancedPanel(
    /// The app state.
    state: AppState,
) -> impl IntoView {
    // A new parachute is sized for the liftoff mass: a little larger than needed, never less.
    let liftoff_mass_kg = Signal::derive(move || {
        state.fields[field_index(Field::InitialMass)].parsed().unwrap_or(1.0)
    });
    view! {
        <div class="advanced-controls">
            <ChoiceSelect
                state=state
                label="Atmosphere"
                options=AtmosphereModel::ALL.map(|m| (m.id(), m.label())).to_vec()
                get=|c| c.atmosphere.id()
                set=|c, id| if let Some(model) = AtmosphereModel::from_id(id) { c.atmosphere = model }
            />
            <ChoiceSelect
                state=state
                label="Gravity"
                options=GravityModel::ALL.map(|m| (m.id(), m.label())).to_vec()
                get=|c| c.gravity.id()
                set=|c, id| if let Some(model) = GravityModel::from_id(id) { c.gravity = model }
            />
            <div class="control">
                <label>
                    <input
                        type="checkbox"
                        data-testid="transonic-drag"
                        prop:checked=move || state.choices.with(|c| c.transonic_drag)
                        on:change=move |ev| {
                            let on = event_target_checked(&ev);
                            state.choices.update(|c| c.transonic_drag = on);
                        }
                    />
                    {move || {
                        if state.choices.with(|c| c.loaded_drag_table.is_some()) {
                            " Drag follows the scenario's Cd–Mach table"
                        } else {
                            " Drag rises through Mach 1 (Cd–Mach table from the drag coefficient)"
                        }
                    }}
                </label>
            </div>
            <MotorPicker state=state />
            <StagesEditor state=state />
            <ParachuteControls state=state mass_kg=liftoff_mass_kg />
            <ScenarioIo state=state />
        </div>
    }
}

/// Position of `field` in [`Field::ALL`] (and so in the state's fields).
fn field_index(field: Field) -> usize {
    Field::ALL.iter().position(|&f| f == field).unwrap_or(0)
}
