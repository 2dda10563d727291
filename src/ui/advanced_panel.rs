//! The "advanced models" area: atmosphere, gravity, drag, motor, parachute, scenario files.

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
    let atmospheres =
        AtmosphereModel::ALL.map(|m| view! { <option value=m.id()>{m.label()}</option> });
    let gravities = GravityModel::ALL.map(|m| view! { <option value=m.id()>{m.label()}</option> });
    // A new parachute is sized for the liftoff mass: a little larger than needed, never less.
    let liftoff_mass_kg = Signal::derive(move || {
        state.fields[field_index(Field::InitialMass)].parsed().unwrap_or(1.0)
    });
    view! {
        <div class="advanced-controls">
            <div class="control">
                <label class="control-label" for="atmosphere">"Atmosphere"</label>
                <select
                    id="atmosphere"
                    data-testid="atmosphere"
                    prop:value=move || state.choices.with(|c| c.atmosphere.id())
                    on:change=move |ev| {
                        if let Some(model) = AtmosphereModel::from_id(&event_target_value(&ev)) {
                            state.choices.update(|c| c.atmosphere = model);
                        }
                    }
                >
                    {atmospheres}
                </select>
            </div>
            <div class="control">
                <label class="control-label" for="gravity">"Gravity"</label>
                <select
                    id="gravity"
                    data-testid="gravity"
                    prop:value=move || state.choices.with(|c| c.gravity.id())
                    on:change=move |ev| {
                        if let Some(model) = GravityModel::from_id(&event_target_value(&ev)) {
                            state.choices.update(|c| c.gravity = model);
                        }
                    }
                >
                    {gravities}
                </select>
            </div>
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
